// OTR: CGAL's Optimal_transportation_reconstruction_2 (de Goes et al. 2011, Digne et al.
// 2014). It simplifies the Delaunay triangulation of the samples by half-edge collapses
// that keep the optimal-transport cost between the samples and the output edges low, and
// stops when the cost reaches the tolerance. Run without relocation, every output vertex
// is one of the input samples, so the output maps back to input indices exactly; samples
// it collapses away get no edges.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Optimal_transportation_reconstruction_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>

#include "algorithm.hpp"

namespace recurve {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Reconstruction = CGAL::Optimal_transportation_reconstruction_2<Kernel>;

double boundingBoxDiagonal(const std::vector<Point>& points) {
  double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
  for (const Point& p : points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  return std::hypot(xmax - xmin, ymax - ymin);
}

AlgorithmOutput runOtr(const DelaunayGraph& g, const Params& params) {
  AlgorithmOutput out;
  const std::size_t m = g.vertexCount();
  if (m < 2) return out;

  std::vector<Kernel::Point_2> samples;
  samples.reserve(m);
  std::map<std::pair<double, double>, std::uint32_t> vertexAt;
  for (std::uint32_t v = 0; v < m; ++v) {
    samples.emplace_back(g.points[v].x, g.points[v].y);
    vertexAt.emplace(std::make_pair(g.points[v].x, g.points[v].y), v);
  }
  const double tolerance = paramOr(params, "tolerance", 0.03) * boundingBoxDiagonal(g.points);

  std::vector<Kernel::Segment_2> segments;
  try {
    Reconstruction otr(samples);
    otr.set_relocation(0);
    otr.set_relevance(paramOr(params, "relevance", 1));
    otr.run_under_wasserstein_tolerance(tolerance);
    std::vector<Kernel::Point_2> isolated;
    otr.list_output(std::back_inserter(isolated), std::back_inserter(segments));
  } catch (const CGAL::Failure_exception& e) {
    throw Error(std::string("otr: CGAL failed: ") + e.what());
  }

  std::size_t unmatched = 0;
  for (const auto& s : segments) {
    const auto a = vertexAt.find({s.source().x(), s.source().y()});
    const auto b = vertexAt.find({s.target().x(), s.target().y()});
    // Only the four bounding-box corners CGAL adds are not samples.
    if (a == vertexAt.end() || b == vertexAt.end()) {
      ++unmatched;
      continue;
    }
    out.edges.emplace_back(std::min(a->second, b->second), std::max(a->second, b->second));
  }
  if (unmatched > 0) {
    out.warnings.push_back(std::to_string(unmatched) +
                           " OTR edges ending at its bounding-box corners were dropped");
  }
  return out;
}

}  // namespace

const Algorithm& otrAlgorithm() {
  static const Algorithm algorithm{
      {"otr",
       "OTR",
       "CGAL's optimal-transport reconstruction: a simplified polyline through a subset of "
       "the points, robust to noise; dropped points get no edges.",
       {{"tolerance", "Tolerance",
         "Stop simplifying when the transport cost per point (a Wasserstein distance, as a "
         "fraction of the bounding-box diagonal) would exceed this; larger = coarser.",
         0.03, 0.0, 1.0, false},
        {"relevance", "Relevance",
         "Edges need mass times squared length over cost above this to be output; raise it "
         "to ignore outliers.",
         1.0, 0.01, 1000.0, false}}},
      false,
      runOtr};
  return algorithm;
}

}  // namespace recurve
