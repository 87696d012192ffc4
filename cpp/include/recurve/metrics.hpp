// How close a reconstruction is to the ground truth: edge agreement, distance between the
// curves, and topology.
#pragma once

#include <cstddef>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

struct Metrics {
  bool exact = false;  // the edge set equals the truth edge set

  std::size_t edges = 0;         // distinct reconstructed edges
  std::size_t truthEdges = 0;    // distinct truth edges
  std::size_t matchedEdges = 0;  // in both
  double precision = 0;          // matched / edges (1 when both are empty, 0 when only edges is)
  double recall = 0;             // matched / truthEdges (1 when truthEdges is 0)
  double f1 = 0;                 // harmonic mean of precision and recall (0 when both are 0)

  // Between the reconstructed edges and the truth edges taken as line segments, as a
  // fraction of the points' bounding-box diagonal. Both segment sets are sampled densely
  // (at most 1/4000 of the diagonal apart, so the values are within 1/8000 of the exact
  // ones; coarser only when the segments total over 1000 diagonals in length) and each
  // sample's exact distance to the other set is taken. Hausdorff is the
  // larger of the two directed maxima; RMS is the root of the length-weighted mean of the
  // squared distances over both sets. When exactly one set is empty both are 1.
  double hausdorff = 0;
  double rms = 0;

  // Topology. Curves are the chains of polylines.hpp (split at vertices of degree != 2);
  // open ends are vertices of degree 1.
  std::size_t curves = 0;
  std::size_t truthCurves = 0;
  std::size_t openEnds = 0;
  std::size_t truthOpenEnds = 0;
  bool manifold = true;  // every vertex of the reconstruction has degree <= 2

  // Connected pieces over all distinct points (an isolated point is a piece of its own)
  // and independent cycles (edges - points + pieces), of the reconstruction and of the
  // truth. The topology is right when both agree: what a person sees first, one circle
  // and not 23 fragments, an open curve and not a spurious loop.
  std::size_t components = 0;
  std::size_t truthComponents = 0;
  std::size_t cycles = 0;
  std::size_t truthCycles = 0;
  bool topologyCorrect = false;
  // Outliers: points the truth marks as stray (they have no truth edge). Exactness and
  // topology above are over the curve points, with the outliers and every edge at one set
  // aside; these say how the outliers themselves were treated. Recall is the share of
  // outliers left with no edge (1 when there are none); precision the share of points
  // left with no edge that are outliers (1 when no point is left without one).
  std::size_t truthOutliers = 0;
  std::size_t outliersLeftOut = 0;
  std::size_t leftOut = 0;  // distinct points with no reconstructed edge
  double outlierRecall = 1;
  double outlierPrecision = 1;
};

// Compares `edges` with `truth`, both over indices into `points`. Edges may come in any
// order and orientation; duplicates count once. A point equal to an earlier point stands
// for that earlier point in both sets, as in reconstruct()'s results. Throws InputError for
// a non-finite point (with its index), an edge index out of range or an edge from a point
// to itself.
// `outliers` are indices of points the truth marks as stray; each must have no truth edge.
Metrics evaluateReconstruction(const std::vector<Point>& points, const std::vector<Edge>& edges,
                               const std::vector<Edge>& truth,
                               const std::vector<std::uint32_t>& outliers = {});

// The outliers a truth implies: the points (first occurrences) that none of its edges
// touches, sorted; none when the truth has no edge at all. For a truth read without its
// list of outliers (a lone .gt file, the app's score).
std::vector<std::uint32_t> truthOutliers(const std::vector<Point>& points,
                                         const std::vector<Edge>& truth);

}  // namespace recurve
