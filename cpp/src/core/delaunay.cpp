#include "core/delaunay.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "core/cgal_delaunay.hpp"

namespace recurve {
namespace {

using cgal::Kernel;
using cgal::Triangulation;

std::vector<std::pair<Kernel::Point_2, std::uint32_t>> cgalPoints(
    const std::vector<Point>& points) {
  std::vector<std::pair<Kernel::Point_2, std::uint32_t>> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.emplace_back(Kernel::Point_2(points[i].x, points[i].y), static_cast<std::uint32_t>(i));
  }
  return out;
}

// Vertex ids by first occurrence; vertex infos become those ids.
void numberByInput(const std::vector<Point>& points, Triangulation& dt, DelaunayGraph& g) {
  const std::size_t n = points.size();
  if (dt.number_of_vertices() == n) {
    g.points = points;
    g.inputIndex.resize(n);
    std::iota(g.inputIndex.begin(), g.inputIndex.end(), 0u);
    return;
  }
  const std::vector<std::uint32_t> first = firstOccurrences(points);
  std::vector<std::uint32_t> vertexOf(n, 0);
  g.inputIndex.clear();
  g.points.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (first[i] == i) {
      vertexOf[i] = static_cast<std::uint32_t>(g.inputIndex.size());
      g.inputIndex.push_back(i);
      g.points.push_back(points[i]);
    } else {
      vertexOf[i] = vertexOf[first[i]];
    }
  }
  // The surviving vertex of a duplicate group may carry any member's index.
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    v->info() = vertexOf[v->info()];
  }
}

// Vertex ids in CGAL's storage order; vertex infos become those ids. Reads only the
// vertices themselves (and, with duplicates, the first-occurrence table).
void numberSpatially(const std::vector<Point>& points, Triangulation& dt, DelaunayGraph& g) {
  const std::size_t m = dt.number_of_vertices();
  // The surviving vertex of a duplicate group may carry any member's index.
  const std::vector<std::uint32_t> first =
      m == points.size() ? std::vector<std::uint32_t>() : firstOccurrences(points);
  g.points.resize(m);
  g.inputIndex.resize(m);
  std::uint32_t id = 0;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v, ++id) {
    g.points[id] = {v->point().x(), v->point().y()};
    g.inputIndex[id] = first.empty() ? v->info() : first[v->info()];
    v->info() = id;
  }
}

}  // namespace

// triangulate() calls it only when the triangulation has fewer vertices than input
// points, so the common duplicate-free case pays no sort.
std::vector<std::uint32_t> firstOccurrences(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Point &p = points[a], &q = points[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  std::vector<std::uint32_t> first(n);
  for (std::size_t k = 0; k < n;) {
    std::size_t end = k + 1;
    while (end < n && points[order[end]].x == points[order[k]].x &&
           points[order[end]].y == points[order[k]].y) {
      ++end;
    }
    for (std::size_t j = k; j < end; ++j) first[order[j]] = order[k];
    k = end;
  }
  return first;
}

std::size_t delaunayOnly(const std::vector<Point>& points) {
  auto input = cgalPoints(points);
  Triangulation dt;
  dt.insert(input.begin(), input.end());
  return dt.number_of_vertices();
}

DelaunayGraph triangulate(const std::vector<Point>& points, bool withTriangles, VertexOrder order) {
  DelaunayGraph g;
  Triangulation dt;
  {
    auto input = cgalPoints(points);
    dt.insert(input.begin(), input.end());
  }
  if (order == VertexOrder::spatial) {
    numberSpatially(points, dt, g);
  } else {
    numberByInput(points, dt, g);
  }
  g.duplicates = points.size() - g.points.size();
  g.dimension = dt.dimension();
  const std::size_t m = g.points.size();

  g.edges.reserve(3 * m);
  std::vector<std::uint32_t> degree(m + 1, 0);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::uint32_t a = e->first->vertex(Triangulation::cw(e->second))->info();
    std::uint32_t b = e->first->vertex(Triangulation::ccw(e->second))->info();
    if (a > b) std::swap(a, b);
    g.edges.emplace_back(a, b);
    ++degree[a];
    ++degree[b];
  }
  g.adjOffset.assign(m + 1, 0);
  for (std::size_t v = 0; v < m; ++v) g.adjOffset[v + 1] = g.adjOffset[v] + degree[v];
  g.adj.resize(g.adjOffset[m]);
  g.adjEdge.resize(g.adjOffset[m]);
  std::vector<std::uint32_t> fill(g.adjOffset.begin(), g.adjOffset.end() - 1);
  for (std::uint32_t id = 0; id < g.edges.size(); ++id) {
    const auto [a, b] = g.edges[id];
    g.adj[fill[a]] = b;
    g.adjEdge[fill[a]++] = id;
    g.adj[fill[b]] = a;
    g.adjEdge[fill[b]++] = id;
  }

  if (withTriangles && g.dimension == 2) {
    std::int32_t next = 0;
    for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) {
      f->info() = dt.is_infinite(f) ? -1 : next++;
    }
    g.triangles.reserve(next);
    g.triangleNeighbors.reserve(next);
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      g.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
      g.triangleNeighbors.push_back(
          {f->neighbor(0)->info(), f->neighbor(1)->info(), f->neighbor(2)->info()});
    }
  }
  return g;
}

std::vector<std::uint32_t> verticesByInputIndex(const DelaunayGraph& g) {
  // inputIndex is injective into [0, vertices + duplicates): scatter, then compact.
  constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);
  std::vector<std::uint32_t> at(g.vertexCount() + g.duplicates, kNone);
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) at[g.inputIndex[v]] = v;
  at.erase(std::remove(at.begin(), at.end(), kNone), at.end());
  return at;
}

}  // namespace recurve
