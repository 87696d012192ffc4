#include "algorithms/stray_points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

#include <boost/pending/disjoint_sets.hpp>

namespace recurve::stray {

std::vector<std::uint32_t> strayVertices(const DelaunayGraph& g, bool* wholeDrawing) {
  if (wholeDrawing) *wholeDrawing = false;
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  if (g.dimension < 2 || n < kMinCurveSamples + 1) return {};
  std::vector<double> squared(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Point& a = g.points[g.edges[e].first];
    const Point& b = g.points[g.edges[e].second];
    const double dx = a.x - b.x, dy = a.y - b.y;
    squared[e] = dx * dx + dy * dy;
  }
  // Each vertex's two shortest edges (by length, then by their far ends' coordinates, as
  // edge ids follow the vertex numbering, which CGAL's storage order sets) and its
  // spacing, squared: the second of them (the only one at degree 1). On integer grids and
  // collinear runs many edges tie.
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  auto shorter = [&](std::uint32_t e, std::uint32_t f) {
    if (f == none || squared[e] < squared[f]) return true;
    if (squared[e] > squared[f]) return false;
    const auto [ea, eb] = g.edges[e];
    const auto [fa, fb] = g.edges[f];
    // Both edges meet at the vertex being ranked: compare the other ends.
    const std::uint32_t eo = ea == fa || ea == fb ? eb : ea;
    const std::uint32_t fo = fa == ea || fa == eb ? fb : fa;
    return pointLess(g.points[eo], g.points[fo]);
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
  if (2 * onCurves < n) {
    if (wholeDrawing) *wholeDrawing = true;
    return {};
  }
  // Every sample on such a piece: nothing is left for any to reach, so all are curves.
  if (onCurves == n) return {};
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
  // Curves hold more samples than they reach: what a curve reaches, through pieces that
  // are no curve, is its own samples that noise pushed off it. Points scattered over an
  // area chain up by chance into pieces that look like curves, but together they reach
  // more of the scatter around them than they hold. So candidates whose reach meets are
  // taken together (the search from one stops where another's has been, and joins them),
  // and are curves when they hold more samples than what they reach.
  auto other = [&](std::uint32_t e, std::uint32_t v) {
    return g.edges[e].first == v ? g.edges[e].second : g.edges[e].first;
  };
  auto reachOf = [&](std::uint32_t v) { return std::min(spacing[v], pieceSpacing[root[v]]); };
  // Pushes piece r's samples onto a search frontier.
  auto pushSamples = [&](std::vector<std::uint32_t>& frontier, std::uint32_t r) {
    frontier.insert(frontier.end(), byPiece.begin() + firstOfPiece[r],
                    byPiece.begin() + firstOfPiece[r] + size[r]);
  };
  {
    std::vector<std::uint32_t> owner(n, none), found(n, 0);  // by root
    std::vector<std::uint32_t> groupRank(n, 0), groupParent(n);
    std::iota(groupParent.begin(), groupParent.end(), 0u);
    boost::disjoint_sets<std::uint32_t*, std::uint32_t*> groups(groupRank.data(),
                                                                groupParent.data());
    // Finest spacing first, so that noise about a curve is the curve's before a coarser
    // scatter's search comes by; ties go by the piece's lowest point, so the order, and
    // with it the outcome, does not depend on the order of the input.
    std::vector<std::uint32_t> candidates;
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<Point> lowest(n, Point{inf, inf});  // by root
    for (std::uint32_t v = 0; v < n; ++v) {
      const std::uint32_t r = root[v];
      const Point& p = g.points[v];
      if (!reached[r]) continue;
      if (r == v) candidates.push_back(r);
      if (p.y < lowest[r].y || (p.y == lowest[r].y && p.x < lowest[r].x)) lowest[r] = p;
    }
    std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
      if (pieceSpacing[a] != pieceSpacing[b]) return pieceSpacing[a] < pieceSpacing[b];
      if (lowest[a].y != lowest[b].y) return lowest[a].y < lowest[b].y;
      return lowest[a].x < lowest[b].x;
    });
    std::vector<std::uint32_t> frontier;
    for (const std::uint32_t c : candidates) {
      frontier.clear();
      pushSamples(frontier, c);
      while (!frontier.empty()) {
        const std::uint32_t from = frontier.back();
        frontier.pop_back();
        for (std::uint32_t i = g.adjOffset[from]; i < g.adjOffset[from + 1]; ++i) {
          const std::uint32_t e = g.adjEdge[i], to = other(e, from), r = root[to];
          if (squared[e] > jump * reachOf(from)) continue;
          if (reached[r] || owner[r] != none) {
            // Another candidate, or a piece another search took first: the two are one
            // group where the edge is within reach of both ends (a wide scatter's search
            // that meets a curve or its noise at the curve's finer spacing does not take
            // the curve in).
            if (squared[e] <= jump * reachOf(to)) groups.union_set(c, reached[r] ? r : owner[r]);
            continue;
          }
          owner[r] = c, found[c] += size[r];
          pushSamples(frontier, r);
        }
      }
    }
    std::vector<std::uint32_t> held(n, 0), met(n, 0);  // by group
    for (std::uint32_t c = 0; c < n; ++c)
      if (root[c] == c && reached[c]) {
        const std::uint32_t group = groups.find_set(c);
        held[group] += size[c], met[group] += found[c];
      }
    // A group that reaches more than it holds is still a curve's when a curve reaches it
    // within kStrayDistance of its spacing, at a sample whose own spacing is within
    // kSpacingJump of the curve's: a scan's clumps along a noisy stretch. Points scattered
    // over an area lie further from the curves, and at their own, coarser, spacing.
    std::vector<char> curve(n, 0);  // by group
    for (std::uint32_t c = 0; c < n; ++c)
      if (root[c] == c && reached[c]) {
        const std::uint32_t group = groups.find_set(c);
        curve[group] = met[group] < held[group];
      }
    auto groupOf = [&](std::uint32_t r) {
      return reached[r] ? groups.find_set(r) : owner[r] == none ? none : groups.find_set(owner[r]);
    };
    constexpr double far = kStrayDistance * kStrayDistance;
    bool anyRejected = false;
    for (const std::uint32_t c : candidates)
      anyRejected = anyRejected || !curve[groups.find_set(c)];
    std::vector<std::uint32_t> groupAt(anyRejected ? n : 0);  // by sample
    for (std::uint32_t v = 0; v < groupAt.size(); ++v) groupAt[v] = groupOf(root[v]);
    for (bool grew = anyRejected; grew;) {
      grew = false;
      for (std::uint32_t e = 0; e < g.edges.size(); ++e)
        for (const auto& [a, b] : {g.edges[e], std::pair{g.edges[e].second, g.edges[e].first}}) {
          const std::uint32_t from = groupAt[a], to = groupAt[b];
          if (from == none || to == none || !curve[from] || curve[to] ||
              squared[e] > far * reachOf(a) || reachOf(b) > jump * reachOf(a))
            continue;
          curve[to] = 1, grew = true;
        }
    }
    bool anyCurve = false;
    for (std::uint32_t c = 0; c < n; ++c)
      if (root[c] == c && reached[c]) {
        reached[c] = curve[groups.find_set(c)];
        anyCurve = anyCurve || reached[c];
      }
    if (!anyCurve) return {};
  }
  // Any other piece is stray unless a curve reaches it: some sample b of a curve, or of a
  // piece reached before, lies within kSpacingJump of b's reach. Samples that noise pushed
  // together, or a curve's few samples between others that are closer to each other than
  // to them, form pieces of their own; a curve reaches them at its own spacing, and stray
  // points it does not. A reached piece reaches on at its own reach, but at most
  // kSpacingJump times the reach it was reached with (as a curve's spacing changes from
  // one sample to the next): a stray point that a curve's noise reaches does not carry the
  // search on through a scatter at the scatter's far larger spacing. Searched widest reach
  // first, so that each piece is entered once, with the largest reach any path gives it;
  // what is reached does not depend on the order of the samples.
  std::vector<double> carried(n, 0);  // by sample: the reach it passes on
  std::priority_queue<std::pair<double, std::uint32_t>> widest;
  for (std::uint32_t v = 0; v < n; ++v)
    if (reached[root[v]]) {
      carried[v] = reachOf(v);
      // Only a sample with a neighbour outside the curves can reach anything.
      for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i)
        if (!reached[root[g.adj[i]]]) {
          widest.emplace(carried[v], v);
          break;
        }
    }
  while (!widest.empty()) {
    const auto [reach, from] = widest.top();
    widest.pop();
    if (reach < carried[from]) continue;
    for (std::uint32_t i = g.adjOffset[from]; i < g.adjOffset[from + 1]; ++i) {
      const std::uint32_t e = g.adjEdge[i], r = root[other(e, from)];
      if (reached[r] || squared[e] > jump * reach) continue;
      reached[r] = 1;
      for (std::uint32_t k = firstOfPiece[r]; k < firstOfPiece[r] + size[r]; ++k) {
        const std::uint32_t v = byPiece[k];
        widest.emplace(carried[v] = std::min(jump * reach, reachOf(v)), v);
      }
    }
  }
  std::vector<std::uint32_t> stray;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!reached[root[v]]) stray.push_back(v);
  return stray;
}

}  // namespace recurve::stray
