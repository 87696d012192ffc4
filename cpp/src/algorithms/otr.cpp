// OTR: CGAL's Optimal_transportation_reconstruction_2 (de Goes, Cohen-Steiner, Alliez,
// Desbrun 2011). It starts from the Delaunay triangulation of the samples and collapses
// half-edges whose optimal-transport cost (samples moved onto the output edges and
// vertices) stays under the tolerance. Run without relocation, every output vertex is an
// input sample, so the output maps back to input indices exactly.
//
// What it returns: CGAL's solid output edges, a simplified polyline through a subset of
// the samples that may branch or break into pieces. Samples collapsed away, and output
// vertices whose mass stays on the vertex (isolated points), get no edges. An output edge
// ending at one of the four bounding-box corners CGAL adds is dropped with a warning.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Optimal_transportation_reconstruction_2.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>

#include "algorithms/algorithm.hpp"
#include "core/unit_frame.hpp"

namespace recurve {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Reconstruction = CGAL::Optimal_transportation_reconstruction_2<Kernel>;

// Joining two samples transports mass over about their spacing, so at a tolerance below
// about half the spacing OTR collapses nothing and returns isolated points. The former
// default 0.03 left every sparse dataset case (spacing 1/16 of the diagonal) empty.
// Measured with `recurve eval DIR --algorithms otr:tolerance=T`, T from 0.001 to 0.15:
// mean Hausdorff and RMS distance to the truth are lowest between 0.05 and 0.07, with
// 0.06 best on the noisy and variable-density cases.
constexpr double kDefaultTolerance = 0.06;

AlgorithmOutput runOtr(const DelaunayGraph& g, const Params& params, StageRecorder*) {
  AlgorithmOutput out;
  const std::size_t m = g.vertexCount();
  if (m < 2) return out;

  // OTR runs in a frame centred on the bounding box with a diagonal of 1, where the
  // tolerance (a fraction of the diagonal) applies as is. Its decimation of exactly equal
  // costs (a grid) follows memory order, and in this frame it happens not to depend on
  // the input order in the order tests; an exact power-of-two frame lost that. Centring
  // rounds a feature below about 1e-16 of the box, so OTR resolves spacings down to 1e-15
  // of it (Algorithm::resolves). Output vertices are found again by their position here;
  // should two samples round to the same position, both are that one vertex.
  const Bounds box(g.points);
  const double cx = box.xmin / 2 + box.xmax / 2, cy = box.ymin / 2 + box.ymax / 2;
  const double diagonal = std::hypot(box.xmax - box.xmin, box.ymax - box.ymin);
  const double scale = diagonal > 0 ? diagonal : 1;
  std::vector<Kernel::Point_2> samples;
  samples.reserve(m);
  std::map<std::pair<double, double>, std::uint32_t> vertexAt;
  // In lexicographic order: OTR's greedy decimation depends on the order it is given the
  // samples in, so they go in an order that depends on the point set alone. Of two samples
  // at one position the lexicographically first stands for both.
  for (const std::uint32_t v : verticesByPosition(g)) {
    const Point p{(g.points[v].x - cx) / scale, (g.points[v].y - cy) / scale};
    // Only distinct positions go to CGAL: OTR leaks the samples of duplicate points
    // (found by fuzzing under LeakSanitizer).
    if (vertexAt.emplace(std::make_pair(p.x, p.y), v).second) samples.emplace_back(p.x, p.y);
  }
  if (samples.size() < 2) return out;
  const double tolerance = paramOr(params, "tolerance", kDefaultTolerance);

  std::vector<Kernel::Segment_2> segments;
  try {
    // OTR draws from CGAL's default (per-thread) random generator, so its result depended
    // on every earlier call in the process; a fixed seed makes each call reproducible.
    CGAL::get_default_random() = CGAL::Random(0);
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
       "the points, robust to noise; it may branch, and dropped points get no edges. "
       "Slow on straight runs (crossing lines: about n^3), and exactly equal costs (grids, "
       "regular polygons) are decided in memory order, which may differ between builds.",
       {{"tolerance", "Tolerance",
         "Stop simplifying when the transport cost per point (a Wasserstein distance, as a "
         "fraction of the bounding-box diagonal) would exceed this; larger = coarser, and "
         "below about half the point spacing nothing is joined (the default joins points "
         "1/16 of the diagonal apart).",
         kDefaultTolerance, 0.0, 1.0, false},
        {"relevance", "Relevance",
         "Edges need mass times squared length over cost above this to be output; raise it "
         "to ignore outliers.",
         1.0, 0.01, 1000.0, false}}},
      false,
      runOtr,
      nullptr,
      1e-15};
  return algorithm;
}

}  // namespace recurve
