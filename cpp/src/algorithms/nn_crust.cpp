// NN-crust (Dey, Kumar 1999): each sample keeps the edge to its nearest neighbour and the
// shortest edge to a "half neighbour", a neighbour at least 90 degrees away from the
// first edge. Both are Delaunay edges, so only Delaunay neighbours are searched. Made for
// closed curves: at an open curve's end the half neighbour is some sample across the gap.
#include <cstdint>

#include "algorithms/local_rules.hpp"
#include "core/scaled_length.hpp"

namespace recurve {
namespace {

// The per-vertex rule: the nearest neighbour q, and the nearest neighbour r with angle qvr
// of at least 90 degrees (the "half neighbour"), when there is one.
class NnCrustRule {
 public:
  explicit NnCrustRule(const Params&) {}

  template <class ForEachNeighbour>
  local::Kept keep(const Point& v, ForEachNeighbour&& forEachNeighbour) const {
    // Lengths and the angle test in scaled form, so that a tiny feature's spacing beside a
    // large one neither flushes to zero nor ties.
    local::Kept out;
    ScaledSquare nearest;
    std::uint32_t nearestPayload = 0;
    Point q;
    bool any = false;
    forEachNeighbour([&](const Point& w, std::uint32_t payload) {
      const ScaledSquare d = scaledSquaredDistance(v, w);
      const int c = any ? compare(d, nearest) : -1;
      if (c < 0 || (c == 0 && pointLess(w, q))) {
        nearest = d, nearestPayload = payload, q = w, any = true;
      }
    });
    if (!any) return out;
    out.payload[out.count++] = nearestPayload;
    ScaledSquare half;
    std::uint32_t halfPayload = 0;
    Point h;
    bool found = false;
    forEachNeighbour([&](const Point& r, std::uint32_t payload) {
      if (dotSign(v, q, r) > 0) return;
      const ScaledSquare d = scaledSquaredDistance(v, r);
      const int c = found ? compare(d, half) : -1;
      if (c < 0 || (c == 0 && pointLess(r, h))) {
        half = d, h = r, halfPayload = payload, found = true;
      }
    });
    if (found) out.payload[out.count++] = halfPayload;
    return out;
  }
};

}  // namespace

const Algorithm& nnCrustAlgorithm() {
  static const Algorithm algorithm{
      {
          "nn-crust",
          "NN-crust",
          "Dey-Kumar NN-crust: each point's nearest neighbour plus its nearest neighbour on the "
          "other side; for closed, densely sampled curves.",
          {},
          RECURVE_ABOUT("Joins each point to its nearest neighbour, then to the nearest neighbour "
                        "on the other side (across the first edge’s direction). It is fast and "
                        "provably correct for dense samples of smooth closed curves, and fails at "
                        "sharp corners and open ends."),
          RECURVE_ABOUT("Dey and Kumar, “A simple provable algorithm for curve reconstruction”, "
                        "1999."),
          // Cost: near-linear (Delaunay plus local work): the wasm bench has it at about 0.2 s
          // for 1e5 points and 2.3-2.8 s for 1e6 on a curve (this prior: 0.24 s and 3 s);
          // n^1.1 so that extrapolating up from small drawings errs on the slow side.
          {1.1, 7.5e-4},
          {0, ""},               // no point limit
          {false, false, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      local::runRule<NnCrustRule>,
      local::makeRule<NnCrustRule>,
      0};
  return algorithm;
}

}  // namespace recurve
