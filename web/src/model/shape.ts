// The counts of a result's shape, defined once for the status bar, the score panel, the
// results table and the compare captions (format.ts words and explains them):
//  - a curve is one of the result's polylines: a chain of edges through points with two
//    edges each, ending where a point has one edge (an end) or three or more (a
//    junction). It is closed when it comes back to its first point, else open.
//  - a piece is a connected component of the edge graph: points joined by edges. A point
//    with no edge is a piece of its own (a lone point), as the core's score counts it;
//    points set aside (outliers left out, merged duplicates) are none.
//  - loops are the independent cycles: edges - points + pieces (the cycle rank).
// A piece with no junction is one curve: a path (an open curve) or a cycle (a closed one).
// A piece with a junction is neither; it "branches" into several curves, so that curves,
// pieces and loops differ, and the labels say so.
// No DOM.

export interface CurveCounts {
  curves: number;
  closed: number;
  open: number;
}

export interface ShapeCounts extends CurveCounts {
  pieces: number;
  loops: number;
  /** Pieces that are one open curve (a simple path of two or more points). */
  paths: number;
  /** Pieces that are one closed curve (a simple cycle). */
  cycles: number;
  /** Pieces with a junction (a point of three or more edges): several curves meeting. */
  branching: number;
  /** Points with no edge that are not set aside: pieces of a single point. */
  lonePoints: number;
}

/** What the counts read of a result (a Reconstruction has it). */
export interface ShapeSource {
  /** Flat pairs of point indices, each pair once. */
  readonly edges: Uint32Array;
  readonly polylines: readonly { readonly closed: boolean }[];
  readonly stats: { readonly points: number; readonly duplicatesMerged: number };
  /** Points left out as stray: set aside, not lone points. */
  readonly outliers?: Uint32Array;
}

/** Where a curve stops: an open curve's first and last points (each an end or a
 * junction); a closed curve has none. */
export function curveEnds(line: {
  readonly indices: ArrayLike<number>;
  readonly closed: boolean;
}): number[] {
  const n = line.indices.length;
  return line.closed || n === 0 ? [] : [line.indices[0], line.indices[n - 1]];
}

export function curveCounts(polylines: readonly { readonly closed: boolean }[]): CurveCounts {
  let closed = 0;
  for (const line of polylines) if (line.closed) ++closed;
  return { curves: polylines.length, closed, open: polylines.length - closed };
}

/** The counts of a result. The points it left out as outliers and its merged duplicates
 * (which have no edge of their own) are no pieces. With no outliers, or with the truth's
 * outliers left out, these are the score's pieces and loops (the core's metrics.cpp). */
export function shapeOf(r: ShapeSource): ShapeCounts {
  const edges = r.edges;
  let n = r.stats.points;
  for (const v of edges) if (v >= n) n = v + 1;
  const aside = new Uint8Array(n);
  let asideCount = 0;
  for (const v of r.outliers ?? []) {
    if (v < n && !aside[v]) {
      aside[v] = 1;
      ++asideCount;
    }
  }
  // Union-find over the edges kept, with path halving; -1: no edge yet.
  const parent = new Int32Array(n).fill(-1);
  const degree = new Uint8Array(n);
  const find = (v: number): number => {
    while (parent[v] !== v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  let kept = 0;
  let merges = 0;
  let touched = 0;
  for (let k = 0; k + 1 < edges.length; k += 2) {
    const a = edges[k];
    const b = edges[k + 1];
    if (a === b || aside[a] || aside[b]) continue; // outliers have no edge: a safeguard
    ++kept;
    if (parent[a] < 0) {
      parent[a] = a;
      ++touched;
    }
    if (parent[b] < 0) {
      parent[b] = b;
      ++touched;
    }
    if (degree[a] < 3) ++degree[a];
    if (degree[b] < 3) ++degree[b];
    const ra = find(a);
    const rb = find(b);
    if (ra !== rb) {
      parent[ra] = rb;
      ++merges;
    }
  }
  // Per piece root: 1 = has a junction, 2 = has an end.
  const kind = new Uint8Array(n);
  for (let v = 0; v < n; ++v) {
    if (parent[v] < 0) continue;
    const root = find(v);
    if (degree[v] >= 3) kind[root] |= 1;
    else if (degree[v] === 1) kind[root] |= 2;
  }
  let paths = 0;
  let cycles = 0;
  let branching = 0;
  for (let v = 0; v < n; ++v) {
    if (parent[v] !== v) continue;
    if (kind[v] & 1) ++branching;
    else if (kind[v] & 2) ++paths;
    else ++cycles;
  }
  // Points with no edge, less the set-aside ones and the merged copies.
  const lonePoints = Math.max(0, n - touched - asideCount - r.stats.duplicatesMerged);
  return {
    ...curveCounts(r.polylines),
    pieces: touched - merges + lonePoints,
    loops: kept - merges,
    paths,
    cycles,
    branching,
    lonePoints,
  };
}
