#include "algorithms/stray_points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <boost/pending/disjoint_sets.hpp>

namespace recurve::stray {

std::vector<std::uint32_t> strayVertices(const DelaunayGraph& g) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  if (g.dimension < 2 || n < kMinCurveSamples + 1) return {};
  std::vector<double> squared(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Point& a = g.points[g.edges[e].first];
    const Point& b = g.points[g.edges[e].second];
    const double dx = a.x - b.x, dy = a.y - b.y;
    squared[e] = dx * dx + dy * dy;
  }
  // Each vertex's two shortest edges (by length, then edge id: the same for any input
  // order) and its spacing, squared: the second of them (the only one at degree 1).
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  auto shorter = [&](std::uint32_t e, std::uint32_t f) {
    return f == none || squared[e] < squared[f] || (squared[e] == squared[f] && e < f);
  };
  std::vector<std::array<std::uint32_t, 2>> shortest(n, {none, none});
  std::vector<double> spacing(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    auto& [first, second] = shortest[v];
    for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i) {
      const std::uint32_t e = g.adjEdge[i];
      if (shorter(e, first))
        second = first, first = e;
      else if (shorter(e, second))
        second = e;
    }
    spacing[v] = squared[second == none ? first : second];
  }
  // Consecutive samples of a curve are each among the other's two nearest neighbours;
  // stray points scattered at random seldom are, so they do not chain into a curve of
  // their own however sparse they are.
  auto nearest = [&](std::uint32_t v, std::uint32_t e) {
    return shortest[v][0] == e || shortest[v][1] == e;
  };
  std::vector<std::uint32_t> rank(n, 0), parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> pieces(rank.data(), parent.data());
  constexpr double jump = kSpacingJump * kSpacingJump;
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    const auto [a, b] = g.edges[e];
    if (nearest(a, e) && nearest(b, e)) pieces.union_set(a, b);
  }
  std::vector<std::uint32_t> root(n), size(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) ++size[root[v] = pieces.find_set(v)];
  if (*std::max_element(size.begin(), size.end()) < kMinCurveSamples) return {};
  // Each piece's spacing: the median of its samples' (an end sample's own is about twice
  // the spacing along its curve, so the smaller of the two is the reach there).
  std::vector<std::uint32_t> byPiece(n);
  std::iota(byPiece.begin(), byPiece.end(), 0u);
  std::sort(byPiece.begin(), byPiece.end(), [&](std::uint32_t u, std::uint32_t v) {
    return root[u] != root[v] ? root[u] < root[v] : spacing[u] < spacing[v];
  });
  std::vector<double> pieceSpacing(n, 0);  // by root
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && root[byPiece[j]] == root[byPiece[i]]) ++j;
    pieceSpacing[root[byPiece[i]]] = spacing[byPiece[i + (j - i) / 2]];
    i = j;
  }
  // A small piece is stray unless a curve reaches it: some sample b of a piece of at least
  // kMinCurveSamples, or of a small piece reached before, lies within kSpacingJump of b's
  // spacing. Samples that noise pushed together, or a curve's few samples between others
  // that are closer to each other than to them, form small pieces of their own; a curve
  // reaches them at its own spacing, and stray points it does not.
  std::vector<char> reached(n, 0);  // by root
  for (std::uint32_t v = 0; v < n; ++v) reached[root[v]] = size[root[v]] >= kMinCurveSamples;
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const auto [a, b] = g.edges[e];
      for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        if (!reached[root[from]] || reached[root[to]]) continue;
        const double reach = std::min(spacing[from], pieceSpacing[root[from]]);
        if (squared[e] <= jump * reach) reached[root[to]] = 1, grew = true;
      }
    }
  }
  std::vector<std::uint32_t> stray;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!reached[root[v]]) stray.push_back(v);
  return stray;
}

}  // namespace recurve::stray
