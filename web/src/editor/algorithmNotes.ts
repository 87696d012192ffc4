// What the "About this algorithm" panel says: what each algorithm does, what its
// parameters mean and when to change them, and the paper it comes from. The core's
// registry gives the one-line description and each parameter's own text; these notes
// are the longer account a person reads before choosing.

export interface AlgorithmNote {
  /** Two or three sentences on the method. */
  summary: string;
  /** Per parameter name: what it means and when to change it. */
  params: Record<string, string>;
  /** Where the method comes from. */
  source: string;
}

export const algorithmNotes: Record<string, AlgorithmNote> = {
  auto: {
    summary:
      'Picks a rule from the points themselves: on clean samples it follows the spheres-of-influence graph on the Delaunay triangulation and keeps an end open where the edge that would close it is longer than the local spacing, so corners, junctions, open curves and several curves come out right. Where a piece ends in a zigzag, the samples are taken as noisy and ordered along a coarse, denoised proxy of the curve instead (the N layer shows it).',
    params: {
      denoise:
        'Whether noisy stretches are ordered along the proxy: 0 never (only the clean rule), 1 where the clean rule ends in a zigzag (the default; leave it there), 2 everywhere (for samples you know are noisy throughout).',
      outliers:
        'Whether stray points are left out: 1, the default, leaves out every point that no curve at the local spacing passes through (more than three of a curve’s spacings from it, or four where it does not continue the curve, and on no piece of four or more samples that runs smoothly); they get no edge, are drawn as hollow grey rings, and the status counts them. Where noise is as large as the spacing, no point is left out. 0 takes every point to lie on a curve.',
    },
    source:
      'This project’s own combination (docs/auto.md), built on the SIG rule of “SIG-based Curve Reconstruction” and on CNCUR’s idea of comparing an edge with the spacing around it.',
  },
  cncur: {
    summary:
      'Each point keeps its two shortest edges of the Delaunay triangulation, and an edge stays when both of its points keep it. It handles closed curves, several curves, sharp corners and some noise with no preprocessing.',
    params: {
      delta:
        'δ lets curves end: a point drops its second edge when that edge is at least δ times as long as its first. Off, every curve is closed; lower δ (towards 1) opens more ends, higher δ keeps more gaps joined. 1.8 suits the gallery’s open curves.',
    },
    source: '“CNCUR: A simple 2D Curve Reconstruction Algorithm based on constrained neighbours”.',
  },
  sigdt: {
    summary:
      'Keeps the Delaunay edges whose two points’ spheres of influence (discs as wide as each point’s nearest-neighbour distance) overlap, then joins every leaf to a neighbour by its shortest Delaunay edge and cuts points of degree above two back to two. It reconstructs open curves and several curves, and keeps sharp corners.',
    params: {
      rho: 'ρ decides which leaves are joined: only by an edge within ρ times the sum of both points’ nearest-neighbour distances. Lower ρ leaves more curves open; raise it when gaps in sparse or noisy samples stay open that should close.',
    },
    source:
      '“SIG-based Curve Reconstruction” (the spheres-of-influence graph is from Toussaint’s “A graph-theoretical primal sketch”, 1988).',
  },
  'sig-connect2d': {
    summary:
      'Starts from the same SIG-on-Delaunay graph, connects it into one component, closes holes at its boundary, then inflates and sculpts the triangle region until its boundary is one simple closed polygon through every point. It has no parameters and always returns a single closed curve, so it suits one closed shape, not open or several curves.',
    params: {},
    source:
      '“SIG-based Curve Reconstruction”, after Ohrhallinger and Mudur’s Connect2D (“An Efficient Algorithm for Determining an Aesthetic Shape Connecting Unorganized 2D Points”, 2013).',
  },
  crust: {
    summary:
      'Adds the Voronoi vertices of the samples to their Delaunay triangulation and keeps the edges between two samples that survive. With dense enough sampling of a smooth closed curve it is provably correct; sharp corners, open ends and sparse stretches break it.',
    params: {},
    source:
      'Amenta, Bern and Eppstein, “The crust and the β-skeleton: combinatorial curve reconstruction”, 1998.',
  },
  'nn-crust': {
    summary:
      'Joins each point to its nearest neighbour, then to the nearest neighbour on the other side (across the first edge’s direction). It is fast and provably correct for dense samples of smooth closed curves, and fails at sharp corners and open ends.',
    params: {},
    source: 'Dey and Kumar, “A simple provable algorithm for curve reconstruction”, 1999.',
  },
  otr: {
    summary:
      'Simplifies a triangulation of the points by edge collapses chosen to keep the optimal-transport cost between the points and the edges low, which makes it robust to noise and outliers. Its output is a simplified polyline through a subset of the points: points it drops get no edges, and it may branch.',
    params: {
      tolerance:
        'When simplification stops: the transport cost per point, as a fraction of the bounding-box diagonal. Larger gives coarser curves; below about half the point spacing nothing is joined.',
      relevance:
        'How much an edge must carry to be output (mass times squared length over cost). Leave it at 1; raise it to drop edges to outliers.',
    },
    source:
      'de Goes, Cohen-Steiner, Alliez and Desbrun, “An optimal transport approach to robust reconstruction and simplification of 2D shapes”, 2011 (CGAL’s Optimal Transportation Curve Reconstruction).',
  },
  alpha: {
    summary:
      'Takes the boundary of the alpha shape: the union of the Delaunay triangles that a disc of radius α cannot pass between, whose outline is returned. It outlines a region rather than threading the samples, so it suits filled clusters more than curves.',
    params: {
      alpha:
        'α radius, as a fraction of the bounding-box diagonal. Smaller carves deeper into the shape (and splits it), larger gives a blobbier outline. Off, CGAL’s optimal alpha: the smallest that keeps one solid component.',
    },
    source:
      'Edelsbrunner, Kirkpatrick and Seidel, “On the shape of a set of points in the plane”, 1983 (CGAL’s Alpha_shape_2).',
  },
};
