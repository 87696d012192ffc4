// CNCUR: keep each point's two shortest Delaunay edges; with delta set, drop the longer
// one when it is at least delta times the shorter (open curve ends).
#include <cstdint>

#include "algorithms/local_rules.hpp"
#include "core/scaled_length.hpp"

namespace recurve {
namespace {

// The per-vertex rule: the two shortest edges; with delta set, the second only when it is
// shorter than delta times the first.
class CncurRule {
 public:
  explicit CncurRule(const Params& params)
      : open_(hasParam(params, "delta")), delta_(paramOr(params, "delta", 0)) {}

  template <class ForEachNeighbour>
  local::Kept keep(const Point& v, ForEachNeighbour&& forEachNeighbour) const {
    // Lengths compared in scaled form: squares of a tiny feature's spacing beside a large
    // one would flush to zero and tie.
    ScaledSquare d1, d2;
    Point w1, w2;
    std::uint32_t payload1 = 0, payload2 = 0;
    bool has1 = false, has2 = false;
    forEachNeighbour([&](const Point& w, std::uint32_t payload) {
      const ScaledSquare d = scaledSquaredDistance(v, w);
      const int c1 = has1 ? compare(d, d1) : -1;
      if (c1 < 0 || (c1 == 0 && pointLess(w, w1))) {
        d2 = d1, w2 = w1, payload2 = payload1, has2 = has1;
        d1 = d, w1 = w, payload1 = payload, has1 = true;
      } else if (const int c2 = has2 ? compare(d, d2) : -1;
                 c2 < 0 || (c2 == 0 && pointLess(w, w2))) {
        d2 = d, w2 = w, payload2 = payload, has2 = true;
      }
    });
    local::Kept out;
    if (!has1) return out;
    out.payload[out.count++] = payload1;
    if (!has2) return out;
    if (open_ && lengthAtLeast(d2, delta_, d1)) return out;
    out.payload[out.count++] = payload2;
    return out;
  }

 private:
  bool open_;
  double delta_;
};

// The rule over every vertex; with stages, each point's two shortest edges first, and
// with delta set, what its pruning leaves.
AlgorithmOutput runCncur(const DelaunayGraph& g, const Params& params, StageRecorder* stages) {
  AlgorithmOutput out = local::runLocal(g, CncurRule(params));
  if (!stages) return out;
  Params closed = params;
  closed.erase("delta");
  stages->record("two-shortest", "Each point keeps its two shortest Delaunay edges",
                 local::runLocal(g, CncurRule(closed)).edges);
  if (hasParam(params, "delta")) {
    stages->record("delta",
                   "δ pruning: a point drops its longer edge when it is at least δ = " +
                       formatNumber(paramOr(params, "delta", 0)) +
                       " times its shorter one, which opens the curve ends",
                   out.edges);
  }
  return out;
}

}  // namespace

const Algorithm& cncurAlgorithm() {
  static const Algorithm algorithm{
      {
          "cncur",
          "CNCUR",
          "Keeps each point's two shortest Delaunay edges; delta drops the longer one at open "
          "curve ends.",
          {{"delta", "δ (open curves)",
            "Drop a point's second edge when it is at least δ times its first; unset = closed "
            "curves only.",
            1.8, 1.0, 10.0, true,
            RECURVE_ABOUT("δ lets curves end: a point drops its second edge when that edge is at "
                          "least δ times as long as its first. Off, every curve is closed; lower "
                          "δ (towards 1) opens more ends, higher δ keeps more gaps joined. 1.8 "
                          "suits the gallery’s open curves."),
            1.8}},
          RECURVE_ABOUT("Each point keeps its two shortest edges of the Delaunay triangulation, "
                        "and an edge stays when both of its points keep it. It handles closed "
                        "curves, several curves, sharp corners and some noise with no "
                        "preprocessing."),
          RECURVE_ABOUT("“CNCUR: A simple 2D Curve Reconstruction Algorithm based on constrained "
                        "neighbours”."),
          // Cost: near-linear (Delaunay plus local work): the wasm bench has it at about 0.2 s
          // for 1e5 points and 2.3-2.8 s for 1e6 on a curve (this prior: 0.24 s and 3 s);
          // n^1.1 so that extrapolating up from small drawings errs on the slow side.
          {1.1, 7.5e-4},
          {0, ""},               // no point limit
          {false, false, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      runCncur,
      local::makeRule<CncurRule>,
      0};
  return algorithm;
}

}  // namespace recurve
