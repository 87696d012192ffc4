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
  // Those mutual edges give each sample at most two (a path or a cycle through it).
  std::vector<std::array<std::uint32_t, 2>> chain(n, {none, none});
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    const auto [a, b] = g.edges[e];
    if (!nearest(a, e) || !nearest(b, e)) continue;
    for (const std::uint32_t v : {a, b}) (chain[v][0] == none ? chain[v][0] : chain[v][1]) = e;
  }
  // A chain edge kStrayDistance times as long as a chain edge beside it reaches past what
  // is still the curve: an open curve's end sample and the stray point that is its second
  // nearest, say.
  constexpr double jump = kSpacingJump * kSpacingJump;
  constexpr double cut = kStrayDistance * kStrayDistance;
  auto steady = [&](std::uint32_t e) {
    for (const std::uint32_t v : {g.edges[e].first, g.edges[e].second})
      for (const std::uint32_t f : chain[v])
        if (f != none && f != e && squared[e] > cut * squared[f]) return false;
    return true;
  };
  std::vector<char> kept(g.edges.size(), 0);
  std::vector<std::uint32_t> rank(n, 0), parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> pieces(rank.data(), parent.data());
  for (std::uint32_t v = 0; v < n; ++v)
    for (const std::uint32_t e : chain[v])
      if (e != none && g.edges[e].first == v && steady(e))
        kept[e] = 1, pieces.union_set(g.edges[e].first, g.edges[e].second);
  // A sample runs smoothly when it has two kept edges that turn by at most kMaxTurn.
  const double minusCosTurn = -std::cos(kMaxTurnDegrees * std::acos(-1.0) / 180);
  std::vector<char> smooth(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    const auto [e, f] = chain[v];
    if (e == none || f == none || !kept[e] || !kept[f]) continue;
    const Point& p = g.points[v];
    const Point& a = g.points[g.edges[e].first == v ? g.edges[e].second : g.edges[e].first];
    const Point& b = g.points[g.edges[f].first == v ? g.edges[f].second : g.edges[f].first];
    const double ax = a.x - p.x, ay = a.y - p.y, bx = b.x - p.x, by = b.y - p.y;
    // The angle a-p-b is at least 180 degrees minus kMaxTurn.
    smooth[v] = ax * bx + ay * by <= minusCosTurn * std::sqrt(squared[e] * squared[f]);
  }
  std::vector<std::uint32_t> root(n), size(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) ++size[root[v] = pieces.find_set(v)];
  // A piece is a curve when it has kMinCurveSamples samples and runs smoothly at most of
  // the samples between its ends: points that chain up by chance zigzag at most of theirs.
  std::vector<std::uint32_t> inner(n, 0), smoothInner(n, 0);  // by root
  for (std::uint32_t v = 0; v < n; ++v)
    if (chain[v][1] != none && kept[chain[v][0]] && kept[chain[v][1]])
      ++inner[root[v]], smoothInner[root[v]] += smooth[v];
  std::vector<char> reached(n, 0);  // by root
  std::uint32_t onCurves = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (size[root[v]] >= kMinCurveSamples && 2 * smoothInner[root[v]] > inner[root[v]])
      reached[root[v]] = 1, ++onCurves;
  // Where most samples are on no such piece, the noise is as large as the spacing: the
  // curves are not resolved at their spacing, and a stray point is not told from noise.
  if (2 * onCurves < n) return {};
  // Each piece's spacing: the median of its samples' (an end sample's own is about twice
  // the spacing along its curve, so the smaller of the two is the reach there).
  std::vector<std::uint32_t> byPiece(n);
  std::iota(byPiece.begin(), byPiece.end(), 0u);
  std::sort(byPiece.begin(), byPiece.end(), [&](std::uint32_t u, std::uint32_t v) {
    return root[u] != root[v] ? root[u] < root[v] : spacing[u] < spacing[v];
  });
  std::vector<double> pieceSpacing(n, 0);         // by root
  std::vector<std::uint32_t> firstOfPiece(n, 0);  // by root: where its samples start
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && root[byPiece[j]] == root[byPiece[i]]) ++j;
    pieceSpacing[root[byPiece[i]]] = spacing[byPiece[i + (j - i) / 2]];
    firstOfPiece[root[byPiece[i]]] = static_cast<std::uint32_t>(i);
    i = j;
  }
  // Any other piece is stray unless a curve reaches it: some sample b of a curve, or of a
  // piece reached before, lies within kSpacingJump of b's spacing. Samples that noise
  // pushed together, or a curve's few samples between others that are closer to each
  // other than to them, form pieces of their own; a curve reaches them at its own
  // spacing, and stray points it does not.
  // (What is reached does not depend on the order the search takes: each sample's reach
  // is fixed beforehand.)
  std::vector<std::uint32_t> frontier;
  for (std::uint32_t v = 0; v < n; ++v)
    if (reached[root[v]]) frontier.push_back(v);
  while (!frontier.empty()) {
    const std::uint32_t from = frontier.back();
    frontier.pop_back();
    const double reach = std::min(spacing[from], pieceSpacing[root[from]]);
    for (std::uint32_t i = g.adjOffset[from]; i < g.adjOffset[from + 1]; ++i) {
      const std::uint32_t e = g.adjEdge[i];
      const std::uint32_t to = g.edges[e].first == from ? g.edges[e].second : g.edges[e].first;
      const std::uint32_t r = root[to];
      if (reached[r] || squared[e] > jump * reach) continue;
      reached[r] = 1;
      for (std::uint32_t k = firstOfPiece[r]; k < n && root[byPiece[k]] == r; ++k)
        frontier.push_back(byPiece[k]);
    }
  }
  std::vector<std::uint32_t> stray;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!reached[root[v]]) stray.push_back(v);
  return stray;
}

}  // namespace recurve::stray
