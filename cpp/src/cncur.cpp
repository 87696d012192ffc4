// CNCUR: keep each point's two shortest Delaunay edges; with delta set, drop the longer
// one when it is at least delta times the shorter (open curve ends).
#include <cmath>
#include <limits>

#include "algorithm.hpp"

namespace recurve {
namespace {

AlgorithmOutput runCncur(const DelaunayGraph& g, const Params& params) {
  const bool open = hasParam(params, "delta");
  const double delta = paramOr(params, "delta", 0);
  const std::size_t m = g.vertexCount();
  std::vector<char> kept(g.edges.size(), 0);
  for (std::uint32_t v = 0; v < m; ++v) {
    // The two smallest (squared length, neighbour id) keys; the neighbour id breaks ties
    // so the result does not depend on CGAL's storage order.
    constexpr double inf = std::numeric_limits<double>::infinity();
    double d1 = inf, d2 = inf;
    std::uint32_t n1 = 0, n2 = 0, e1 = 0, e2 = 0;
    bool has1 = false, has2 = false;
    for (std::uint32_t k = g.adjOffset[v]; k < g.adjOffset[v + 1]; ++k) {
      const std::uint32_t w = g.adj[k];
      const double d = squaredDistance(g.points[v], g.points[w]);
      if (!has1 || d < d1 || (d == d1 && w < n1)) {
        d2 = d1, n2 = n1, e2 = e1, has2 = has1;
        d1 = d, n1 = w, e1 = g.adjEdge[k], has1 = true;
      } else if (!has2 || d < d2 || (d == d2 && w < n2)) {
        d2 = d, n2 = w, e2 = g.adjEdge[k], has2 = true;
      }
    }
    if (!has1) continue;
    kept[e1] = 1;
    if (!has2) continue;
    if (open && std::sqrt(d2) >= delta * std::sqrt(d1)) continue;
    kept[e2] = 1;
  }
  AlgorithmOutput out;
  for (std::size_t id = 0; id < g.edges.size(); ++id) {
    if (kept[id]) out.edges.push_back(g.edges[id]);
  }
  return out;
}

}  // namespace

const Algorithm& cncurAlgorithm() {
  static const Algorithm algorithm{
      {"cncur",
       "CNCUR",
       "Keeps each point's two shortest Delaunay edges; delta drops the longer one at open "
       "curve ends.",
       {{"delta", "δ (open curves)",
         "Drop a point's second edge when it is at least δ times its first; unset = closed "
         "curves only.",
         1.8, 1.0, 10.0, true}}},
      false,
      runCncur};
  return algorithm;
}

}  // namespace recurve
