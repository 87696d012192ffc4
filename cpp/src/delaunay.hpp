// The Delaunay triangulation as plain arrays, so algorithms need no CGAL types and CGAL
// is instantiated in this one translation unit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

struct DelaunayGraph {
  // Vertex ids are the distinct points, numbered in order of first occurrence.
  std::vector<Point> points;              // by vertex id
  std::vector<std::uint32_t> inputIndex;  // vertex id -> caller index of its first occurrence
  std::vector<std::uint32_t> vertexOf;    // caller index -> vertex id
  std::size_t duplicates = 0;             // caller points merged into an earlier one
  int dimension = -1;                     // -1 empty, 0 one point, 1 collinear, 2 proper

  std::vector<Edge> edges;  // Delaunay edges over vertex ids, first < second
  // Adjacency in compressed rows: neighbours of v are adj[adjOffset[v] .. adjOffset[v+1]),
  // and adjEdge gives the index into `edges` of each entry.
  std::vector<std::uint32_t> adjOffset;
  std::vector<std::uint32_t> adj;
  std::vector<std::uint32_t> adjEdge;

  // Only filled when requested: finite triangles, counter-clockwise, and for each the
  // triangle across the edge opposite vertex k (-1 outside the convex hull).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<std::int32_t, 3>> triangleNeighbors;

  std::size_t vertexCount() const { return points.size(); }
  std::uint32_t degree(std::uint32_t v) const { return adjOffset[v + 1] - adjOffset[v]; }
};

// Points must already be validated (finite). Exact duplicates are merged.
DelaunayGraph triangulate(const std::vector<Point>& points, bool withTriangles);

// CGAL's Delaunay_triangulation_2 insertion alone, for the benchmark's cost floor.
// Returns the number of vertices so the work cannot be optimised away.
std::size_t delaunayOnly(const std::vector<Point>& points);

double squaredDistance(const Point& a, const Point& b);

}  // namespace recurve
