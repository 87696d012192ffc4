// The Delaunay triangulation as plain arrays, so algorithms need no CGAL types and CGAL
// is instantiated in this one translation unit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// How triangulate() numbers the vertices (the distinct points).
enum class VertexOrder {
  // By first occurrence in the caller's points: vertex id order is caller index order.
  input,
  // In CGAL's storage order, which follows its spatial sort of the insertion (a Hilbert
  // curve per round of its biased randomised insertion order), so Delaunay neighbours are
  // mostly close in memory. Per-vertex passes over a million points then mostly hit the
  // cache, where the caller's (often shuffled) order misses on nearly every neighbour.
  // Only inputIndex relates these ids to the caller's order.
  spatial,
};

struct DelaunayGraph {
  // Vertex ids are the distinct points, numbered as VertexOrder says.
  std::vector<Point> points;              // by vertex id
  std::vector<std::uint32_t> inputIndex;  // vertex id -> caller index of its first occurrence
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

// Points must already be validated (finite). Exact duplicates are merged. The order only
// renames vertices: edge ids, triangle ids and each vertex's neighbour order are the same
// either way.
DelaunayGraph triangulate(const std::vector<Point>& points, bool withTriangles,
                          VertexOrder order = VertexOrder::input);

// `g` with the vertices for which keep[v] is not set, and their edges, taken out: a
// subgraph of the kept points' Delaunay triangulation, renumbered in g's id order
// (inputIndex gives each vertex's rank among the kept ones).
DelaunayGraph withoutVertices(const DelaunayGraph& g, const std::vector<char>& keep);

// The graph of `edges` (first < second, each once) over `points` (distinct, not all on a
// line), numbered as given: a subgraph of some Delaunay triangulation, such as the part of
// a Session's triangulation around an edit. inputIndex is the identity.
DelaunayGraph graphOfEdges(std::vector<Point> points, std::vector<Edge> edges);

// The vertex ids sorted by inputIndex (the identity for VertexOrder::input), for steps
// whose result depends on the order they visit vertices in.
std::vector<std::uint32_t> verticesByInputIndex(const DelaunayGraph& g);

// The vertex ids in lexicographic order of their points (pointLess): the sequence to hand
// a CGAL method whose result depends on the order it is given the points in, so that the
// result depends on the point set alone.
std::vector<std::uint32_t> verticesByPosition(const DelaunayGraph& g);

// Sorts `ids`, indices into `points`, into the lexicographic order of their points
// (pointLess): the order in which rules visit vertices, so that results do not depend on
// the order of the input. (One instance of the sort for the whole library, as it is used
// in many places.)
void sortByPosition(const std::vector<Point>& points, std::vector<std::uint32_t>& ids);

// For each index, the index of the first occurrence of its point (exact duplicates).
std::vector<std::uint32_t> firstOccurrences(const std::vector<Point>& points);

// CGAL's Delaunay_triangulation_2 insertion alone, for the benchmark's cost floor.
// Returns the number of vertices so the work cannot be optimised away.
std::size_t delaunayOnly(const std::vector<Point>& points);

// Lexicographic order on coordinates: the tie-break every algorithm uses where lengths
// are equal, so results depend neither on the caller's order nor on CGAL's storage order.
inline bool pointLess(const Point& a, const Point& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// Inline: the per-neighbour passes call it in their innermost loops.
inline double squaredDistance(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

}  // namespace recurve
