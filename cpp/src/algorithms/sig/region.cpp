#include "algorithms/sig/region.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace recurve::sig {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

double distance(const Point& a, const Point& b) { return std::sqrt(squaredDistance(a, b)); }

bool leftTurn(const Point& a, const Point& b, const Point& c) {
  return CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y),
                           Kernel::Point_2(c.x, c.y)) == CGAL::LEFT_TURN;
}

}  // namespace

Region::Region(const DelaunayGraph& g, const std::vector<char>& inside)
    : points_(g.points),
      triangles_(g.triangles),
      neighbors_(g.triangleNeighbors),
      inside_(inside),
      boundaryDegree_(g.vertexCount(), 0),
      coverCount_(g.vertexCount(), 0),
      someTriangle_(g.vertexCount(), 0),
      version_(g.triangles.size(), 0) {
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (const std::uint32_t v : triangles_[t]) someTriangle_[v] = t;
    if (!inside_[t]) continue;
    ++insideCount_;
    for (int k = 0; k < 3; ++k) {
      ++coverCount_[triangles_[t][k]];
      if (edgeOnBoundary(t, k)) {
        ++boundaryDegree_[triangles_[t][next(k)]];
        ++boundaryDegree_[triangles_[t][prev(k)]];
      }
    }
  }
}

bool Region::edgeOnBoundary(std::uint32_t t, int k) const {
  const std::int32_t n = neighbors_[t][k];
  const bool across = n >= 0 && inside_[n];
  return across != (inside_[t] != 0);
}

double Region::edgeLength(std::uint32_t t, int k) const {
  return distance(points_[triangles_[t][next(k)]], points_[triangles_[t][prev(k)]]);
}

double Region::toggleCost(std::uint32_t t) const {
  // Summed in value order, not corner order: CGAL's choice of a triangle's first corner
  // follows the insertion order, and a different summation order rounds exact ties
  // (1 + 1 - sqrt 2 on a grid) apart, which made the result depend on the input order.
  std::array<double, 3> terms{};
  for (int k = 0; k < 3; ++k)
    terms[k] = edgeOnBoundary(t, k) ? -edgeLength(t, k) : edgeLength(t, k);
  std::sort(terms.begin(), terms.end());
  return (terms[0] + terms[1]) + terms[2];
}

void Region::touch(std::uint32_t t) {
  ++version_[t];
  for (const std::int32_t n : neighbors_[t]) {
    if (n >= 0) ++version_[n];
  }
}

void Region::toggle(std::uint32_t t) {
  const bool adding = !inside_[t];
  for (int k = 0; k < 3; ++k) {
    // Each side changes boundary status: it was boundary exactly when it stops being so.
    const int step = edgeOnBoundary(t, k) ? -1 : 1;
    boundaryDegree_[triangles_[t][next(k)]] += step;
    boundaryDegree_[triangles_[t][prev(k)]] += step;
    coverCount_[triangles_[t][k]] += adding ? 1 : -1;
  }
  inside_[t] = adding;
  insideCount_ += adding ? 1 : -1;
  touch(t);
}

std::vector<Edge> Region::boundary() const {
  std::vector<Edge> out;
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    if (!inside_[t]) continue;
    for (int k = 0; k < 3; ++k) {
      if (!edgeOnBoundary(t, k)) continue;
      const std::uint32_t a = triangles_[t][next(k)], b = triangles_[t][prev(k)];
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  return out;
}

std::vector<std::uint32_t> Region::around(std::uint32_t v) const {
  auto corner = [&](std::uint32_t t) {
    return triangles_[t][0] == v ? 0 : triangles_[t][1] == v ? 1 : 2;
  };
  std::vector<std::uint32_t> out;
  const std::uint32_t first = someTriangle_[v];
  std::int32_t t = static_cast<std::int32_t>(first);
  do {  // one way round; a vertex inside the hull comes back to the start
    out.push_back(static_cast<std::uint32_t>(t));
    t = neighbors_[t][next(corner(static_cast<std::uint32_t>(t)))];
  } while (t >= 0 && static_cast<std::uint32_t>(t) != first);
  if (t < 0) {  // a hull vertex: the other way from the start, to the hull again
    for (t = neighbors_[first][prev(corner(first))]; t >= 0;
         t = neighbors_[t][prev(corner(static_cast<std::uint32_t>(t)))])
      out.push_back(static_cast<std::uint32_t>(t));
  }
  return out;
}

bool Region::flip(std::uint32_t t, int k) {
  const std::int32_t un = neighbors_[t][k];
  if (un < 0 || !inside_[t] || !inside_[un]) return false;
  const auto u = static_cast<std::uint32_t>(un);
  int j = 0;
  while (neighbors_[u][j] != static_cast<std::int32_t>(t)) ++j;
  // t = (p, q, r) with the shared side qr; u = (w, r, q). The quad p q w r is CCW.
  const std::uint32_t p = triangles_[t][k], q = triangles_[t][next(k)], r = triangles_[t][prev(k)];
  const std::uint32_t w = triangles_[u][j];
  if (!leftTurn(points_[p], points_[q], points_[w]) ||
      !leftTurn(points_[w], points_[r], points_[p]))
    return false;
  const std::int32_t acrossQW = neighbors_[u][next(j)];  // u's side opposite r
  const std::int32_t acrossWR = neighbors_[u][prev(j)];  // u's side opposite q
  const std::int32_t acrossPQ = neighbors_[t][prev(k)];  // t's side opposite r
  const std::int32_t acrossRP = neighbors_[t][next(k)];  // t's side opposite q
  const auto ti = static_cast<std::int32_t>(t);
  triangles_[t] = {p, q, w};
  neighbors_[t] = {acrossQW, un, acrossPQ};
  triangles_[u] = {w, r, p};
  neighbors_[u] = {acrossRP, ti, acrossWR};
  auto repoint = [&](std::int32_t n, std::int32_t from, std::int32_t to) {
    if (n < 0) return;
    for (auto& x : neighbors_[n]) {
      if (x == from) x = to;
    }
  };
  repoint(acrossQW, un, ti);
  repoint(acrossRP, ti, un);
  someTriangle_[q] = t;
  someTriangle_[r] = u;
  someTriangle_[p] = t;
  someTriangle_[w] = u;
  ++flips_;
  touch(t);
  touch(u);
  return true;
}

}  // namespace recurve::sig
