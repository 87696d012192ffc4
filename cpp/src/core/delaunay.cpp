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

// Fills the compressed adjacency rows from g.edges.
void buildAdjacency(DelaunayGraph& g) {
  const std::size_t m = g.points.size();
  std::vector<std::uint32_t> degree(m + 1, 0);
  for (const auto& [a, b] : g.edges) ++degree[a], ++degree[b];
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
}

// Whether all points lie on one line (fewer than three distinct points included), by
// CGAL's exact orientation test. CGAL inserts collinear points by scanning the line for
// the edge to split, which is quadratic, so this case is built directly. Stops at the
// first point off the line: proper input pays for a few points.
bool allCollinear(const std::vector<Point>& points) {
  if (points.empty()) return true;
  const Kernel::Point_2 p(points[0].x, points[0].y);
  std::size_t k = 1;
  while (k < points.size() && points[k].x == points[0].x && points[k].y == points[0].y) ++k;
  if (k == points.size()) return true;
  const Kernel::Point_2 q(points[k].x, points[k].y);
  const auto orientation = Kernel().orientation_2_object();
  for (++k; k < points.size(); ++k) {
    if (orientation(p, q, Kernel::Point_2(points[k].x, points[k].y)) != CGAL::COLLINEAR)
      return false;
  }
  return true;
}

// The Delaunay graph of collinear points: the path through them in order along the line,
// which is their lexicographic order. The same graph as CGAL's dimension-1 triangulation.
DelaunayGraph collinearGraph(const std::vector<Point>& points, VertexOrder order) {
  DelaunayGraph g;
  const std::size_t n = points.size();
  std::vector<std::uint32_t> sorted(n);
  std::iota(sorted.begin(), sorted.end(), 0u);
  std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Point &p = points[a], &q = points[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  // Distinct points along the line, each named by its first occurrence.
  std::vector<std::uint32_t> line;
  line.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point& p = points[sorted[k]];
    if (k > 0 && p.x == points[sorted[k - 1]].x && p.y == points[sorted[k - 1]].y) continue;
    line.push_back(sorted[k]);
  }
  const std::size_t m = line.size();
  std::vector<std::uint32_t> vertexAt(m);  // position along the line -> vertex id
  if (order == VertexOrder::spatial) {
    std::iota(vertexAt.begin(), vertexAt.end(), 0u);
  } else {
    std::vector<std::uint32_t> byInput(m);
    std::iota(byInput.begin(), byInput.end(), 0u);
    std::sort(byInput.begin(), byInput.end(),
              [&](std::uint32_t a, std::uint32_t b) { return line[a] < line[b]; });
    for (std::uint32_t id = 0; id < m; ++id) vertexAt[byInput[id]] = id;
  }
  g.points.resize(m);
  g.inputIndex.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    g.points[vertexAt[k]] = points[line[k]];
    g.inputIndex[vertexAt[k]] = line[k];
  }
  g.duplicates = n - m;
  g.dimension = m == 0 ? -1 : m == 1 ? 0 : 1;
  g.edges.reserve(m);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    g.edges.emplace_back(std::min(vertexAt[k], vertexAt[k + 1]),
                         std::max(vertexAt[k], vertexAt[k + 1]));
  }
  buildAdjacency(g);
  return g;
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
  if (allCollinear(points)) return collinearGraph(points, VertexOrder::spatial).vertexCount();
  auto input = cgalPoints(points);
  Triangulation dt;
  dt.insert(input.begin(), input.end());
  return dt.number_of_vertices();
}

namespace {

// Edges, adjacency and (when asked) triangles of a numbered triangulation.
void readTriangulation(Triangulation& dt, bool withTriangles, DelaunayGraph& g) {
  g.dimension = dt.dimension();
  const std::size_t m = g.points.size();

  g.edges.reserve(3 * m);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::uint32_t a = e->first->vertex(Triangulation::cw(e->second))->info();
    std::uint32_t b = e->first->vertex(Triangulation::ccw(e->second))->info();
    if (a > b) std::swap(a, b);
    g.edges.emplace_back(a, b);
  }
  buildAdjacency(g);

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
}

}  // namespace

DelaunayGraph triangulate(const std::vector<Point>& points, bool withTriangles, VertexOrder order) {
  if (allCollinear(points)) return collinearGraph(points, order);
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
  readTriangulation(dt, withTriangles, g);
  return g;
}

DelaunayGraph withoutVertices(const DelaunayGraph& whole, const std::vector<char>& keep) {
  constexpr std::uint32_t kGone = static_cast<std::uint32_t>(-1);
  std::vector<std::uint32_t> id(whole.vertexCount(), kGone);
  std::vector<Point> points;
  for (std::uint32_t v = 0; v < whole.vertexCount(); ++v)
    if (keep[v])
      id[v] = static_cast<std::uint32_t>(points.size()), points.push_back(whole.points[v]);
  if (whole.dimension < 2 || allCollinear(points))
    return collinearGraph(points, VertexOrder::spatial);
  DelaunayGraph g;
  g.points = std::move(points);
  g.inputIndex.resize(g.points.size());
  std::iota(g.inputIndex.begin(), g.inputIndex.end(), 0u);
  g.dimension = 2;
  for (const auto& [a, b] : whole.edges)
    if (id[a] != kGone && id[b] != kGone) g.edges.emplace_back(id[a], id[b]);
  buildAdjacency(g);
  return g;
}

DelaunayGraph graphOfEdges(std::vector<Point> points, std::vector<Edge> edges) {
  DelaunayGraph g;
  g.points = std::move(points);
  g.inputIndex.resize(g.points.size());
  std::iota(g.inputIndex.begin(), g.inputIndex.end(), 0u);
  g.dimension = 2;
  g.edges = std::move(edges);
  buildAdjacency(g);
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

std::vector<std::uint32_t> verticesByPosition(const DelaunayGraph& g) {
  std::vector<std::uint32_t> order(g.vertexCount());
  std::iota(order.begin(), order.end(), 0u);
  sortByPosition(g.points, order);
  return order;
}

void sortByPosition(const std::vector<Point>& points, std::vector<std::uint32_t>& ids) {
  std::sort(ids.begin(), ids.end(),
            [&](std::uint32_t u, std::uint32_t v) { return pointLess(points[u], points[v]); });
}

}  // namespace recurve
