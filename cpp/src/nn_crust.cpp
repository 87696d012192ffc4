// NN-crust (Dey, Kumar 1999): each sample keeps the edge to its nearest neighbour and the
// shortest edge to a "half neighbour", a neighbour at least 90 degrees away from the
// first edge. Both are Delaunay edges, so only Delaunay neighbours are searched. Made for
// closed curves: at an open curve's end the half neighbour is some sample across the gap.
#include <limits>

#include "algorithm.hpp"

namespace recurve {
namespace {

AlgorithmOutput runNnCrust(const DelaunayGraph& g, const Params&) {
  const std::size_t m = g.vertexCount();
  std::vector<char> kept(g.edges.size(), 0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::uint32_t v = 0; v < m; ++v) {
    const std::uint32_t begin = g.adjOffset[v], end = g.adjOffset[v + 1];
    if (begin == end) continue;
    // Ties go to the smaller neighbour id so the result does not depend on CGAL's order.
    double nearest = inf;
    std::uint32_t nearestAt = begin;
    for (std::uint32_t k = begin; k < end; ++k) {
      const double d = squaredDistance(g.points[v], g.points[g.adj[k]]);
      if (d < nearest || (d == nearest && g.adj[k] < g.adj[nearestAt])) {
        nearest = d;
        nearestAt = k;
      }
    }
    kept[g.adjEdge[nearestAt]] = 1;
    const Point& p = g.points[v];
    const Point& q = g.points[g.adj[nearestAt]];
    double half = inf;
    std::uint32_t halfAt = end;
    for (std::uint32_t k = begin; k < end; ++k) {
      const Point& r = g.points[g.adj[k]];
      // Angle qpr of at least 90 degrees.
      if ((q.x - p.x) * (r.x - p.x) + (q.y - p.y) * (r.y - p.y) > 0) continue;
      const double d = squaredDistance(p, r);
      if (d < half || (d == half && halfAt != end && g.adj[k] < g.adj[halfAt])) {
        half = d;
        halfAt = k;
      }
    }
    if (halfAt != end) kept[g.adjEdge[halfAt]] = 1;
  }
  AlgorithmOutput out;
  for (std::size_t id = 0; id < g.edges.size(); ++id) {
    if (kept[id]) out.edges.push_back(g.edges[id]);
  }
  return out;
}

}  // namespace

const Algorithm& nnCrustAlgorithm() {
  static const Algorithm algorithm{
      {"nn-crust",
       "NN-crust",
       "Dey-Kumar NN-crust: each point's nearest neighbour plus its nearest neighbour on the "
       "other side; for closed, densely sampled curves.",
       {}},
      false,
      runNnCrust};
  return algorithm;
}

}  // namespace recurve
