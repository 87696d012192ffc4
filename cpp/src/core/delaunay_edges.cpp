#include "recurve/delaunay_edges.hpp"

#include <algorithm>

#include "core/delaunay.hpp"
#include "core/validation.hpp"

namespace recurve {

std::vector<Edge> delaunayEdges(const std::vector<Point>& points) {
  validatePoints(points);
  const DelaunayGraph graph = triangulate(points, false, VertexOrder::spatial);
  std::vector<Edge> edges;
  edges.reserve(graph.edges.size());
  for (const auto& [a, b] : graph.edges) {
    const std::uint32_t i = graph.inputIndex[a];
    const std::uint32_t j = graph.inputIndex[b];
    edges.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

}  // namespace recurve
