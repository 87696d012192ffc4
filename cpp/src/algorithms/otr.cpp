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
#include <cstdio>
#include <iterator>
#include <map>
#include <utility>

#include "algorithms/algorithm.hpp"
#include "core/unit_frame.hpp"

namespace recurve {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Reconstruction = CGAL::Optimal_transportation_reconstruction_2<Kernel>;

// Why OTR can take hours: each half-edge collapse re-simulates the collapse of the edges
// around it, and a simulation copies the source's star and re-assigns its samples to the
// copy's edges by brute force. On a curve the stars stay small. Along a straight run
// every collapse is free, so OTR decimates to the end, and the vertices left on one line
// fan out to most of the samples of another line crossing it: stars of O(n) edges
// re-simulated at each of n collapses, about n^3 (two crossing lines: 402 points 3.9 s,
// 802 points over a minute). The work is measured as it goes, as the sum over collapses
// of the degrees of the collapsed vertex's neighbours (the stars re-simulated), pinned
// corners excepted, and the run is refused once it passes a budget linear in the count
// with a floor (kWorkPerSample, kWorkFloor). Measured: 27 units per sample on circles,
// 79 and 88 on 45 x 45 and 70 x 70 grids, at most 72 on the benchmark cases, 290 on two
// crossing lines of 402 points and growing with n there; 1e-5 to 5e-5 s a unit natively,
// so the floor is a few seconds and a refused run stops within about 40 s at 5,000 points.
constexpr double kWorkPerSample = 150;
constexpr double kWorkFloor = 100'000;

class BoundedReconstruction : public Reconstruction {
 public:
  using Reconstruction::Reconstruction;

  // run_under_wasserstein_tolerance with a work budget: the same collapses in the same
  // order, and false (with the work so far) when the budget runs out.
  bool runUnderTolerance(double tolerance, double budget, double& work) {
    m_tolerance = tolerance;
    work = 0;
    for (;;) {
      // decimate() takes the cheapest edge of this queue, filled the same way when empty.
      if (m_mindex.empty()) populate_pqueue();
      if (m_mindex.empty()) return true;
      const auto source = m_mindex.get<1>().begin()->source();
      auto c = m_dt.incident_vertices(source);
      const auto end = c;
      if (c != nullptr) {
        do {
          if (!m_dt.is_infinite(c) && !c->pinned()) work += static_cast<double>(m_dt.degree(c));
        } while (++c != end);
      }
      if (work > budget) return false;
      if (!decimate()) return true;
    }
  }
};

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
    BoundedReconstruction otr(samples);
    otr.set_relocation(0);
    otr.set_relevance(paramOr(params, "relevance", 1));
    const double budget =
        std::max(kWorkFloor, kWorkPerSample * static_cast<double>(samples.size()));
    double work = 0;
    if (!otr.runUnderTolerance(tolerance, budget, work)) {
      char message[300];
      std::snprintf(message, sizeof message,
                    "otr: stopped, this input would take OTR too long: its simplification "
                    "passed a work budget of %.4g for %zu points (long straight runs, such as "
                    "crossing lines, cost it about n^3); use auto, sigdt or crust",
                    budget, samples.size());
      throw Error(message);
    }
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
      {
          "otr",
          "OTR",
          "CGAL's optimal-transport reconstruction: a simplified polyline through a subset of the "
          "points, robust to noise; it may branch, and dropped points get no edges. Refused when "
          "its work passes a budget (long straight runs such as crossing lines cost it about n^3). "
          "Not reproducible across builds: CGAL decides some steps in memory order, so native and "
          "wasm (and runs after other work) can differ.",
          {{"tolerance", "Tolerance",
            "Stop simplifying when the transport cost per point (a Wasserstein distance, as a "
            "fraction of the bounding-box diagonal) would exceed this; larger = coarser, and below "
            "about half the point spacing nothing is joined (the default joins points 1/16 of the "
            "diagonal apart).",
            kDefaultTolerance, 0.0, 1.0, false,
            RECURVE_ABOUT("When simplification stops: the transport cost per point, as a fraction "
                          "of the bounding-box diagonal. Larger gives coarser curves; below about "
                          "half the point spacing nothing is joined."),
            std::nullopt},
           {"relevance", "Relevance",
            "Edges need mass times squared length over cost above this to be output; raise it to "
            "ignore outliers.",
            1.0, 0.01, 1000.0, false,
            RECURVE_ABOUT("How much an edge must carry to be output (mass times squared length "
                          "over cost). Leave it at 1; raise it to drop edges to outliers."),
            std::nullopt}},
          RECURVE_ABOUT("Simplifies a triangulation of the points by edge collapses chosen to "
                        "keep the optimal-transport cost between the points and the edges low, "
                        "which makes it robust to noise and outliers. Its output is a simplified "
                        "polyline through a subset of the points: points it drops get no edges, "
                        "and it may branch."),
          RECURVE_ABOUT("de Goes, Cohen-Steiner, Alliez and Desbrun, “An optimal transport "
                        "approach to robust reconstruction and simplification of 2D shapes”, 2011 "
                        "(CGAL’s Optimal Transportation Curve Reconstruction)."),
          // Cost: super-linear and slow (0.44 s at 1e3 points, 11 s at 1e4 on a curve, 9 s
          // for a 45 x 45 grid natively); n^2 fitted to the grid's figure, which overestimates
          // curves, as a prior should. Past 5,000 points (a 100 x 100 grid takes 145 s) the
          // command line refuses it.
          {2, 2.2e-3},
          {5000, "auto, sigdt or crust"},
          {true, false, true}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      runOtr,
      nullptr,
      1e-15};
  return algorithm;
}

}  // namespace recurve
