#include "algorithms/crossings.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

namespace recurve::crossing {
namespace {

// The sign of the orientation of a, b, c (+1 counter-clockwise, -1 clockwise), or 0 where
// rounding could have decided it (Shewchuk's first error bound for the determinant). A
// crossing that close to degenerate is not told apart from touching, and is left alone.
int orientation(const Point& a, const Point& b, const Point& c) {
  const double left = (b.x - a.x) * (c.y - a.y), right = (b.y - a.y) * (c.x - a.x);
  const double det = left - right;
  const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  return det > bound ? 1 : det < -bound ? -1 : 0;
}

// Whether segments ab and cd cross at a point inside both, for certain.
bool properlyCross(const Point& a, const Point& b, const Point& c, const Point& d) {
  return orientation(a, b, c) * orientation(a, b, d) == -1 &&
         orientation(c, d, a) * orientation(c, d, b) == -1;
}

// Scores (cosines) closer than this are a tie: far above the rounding of a cosine of
// coordinates of any magnitude, far below any difference of angle that means something.
constexpr double kTie = 1e-9;

// The most samples a zone may have to be rejoined. Two branches crossing at an angle theta
// run within a spacing of each other for about 2 / sin(theta) samples each, so 64 takes
// crossings down to about 4 degrees; a zone larger than that is left as it is.
constexpr std::size_t kMaxZone = 64;

// Half a step on the log scale of oneStep: the log of the square root of two.
constexpr double kHalfStep = 0.34657359027997264;

class Repair {
 public:
  Repair(const DelaunayGraph& g, const std::vector<char>& skip, Adjacency& nbr)
      : g_(g), skip_(skip), nbr_(nbr), slot_(g.vertexCount(), 0) {}

  // x's neighbours p and q join each other instead of x; see crossBetweenSamples.
  bool unthread(std::uint32_t x) {
    const std::size_t degree = nbr_[x].size();
    if (skip_[x] || (degree != 3 && degree != 4)) return false;
    const std::vector<std::uint32_t> around = nbr_[x];
    double best = kStraightCos;
    std::array<std::uint32_t, 2> chosen{kNone, kNone};
    for (std::size_t i = 0; i < degree; ++i)
      for (std::size_t j = i + 1; j < degree; ++j) {
        const std::uint32_t p = around[i], q = around[j];
        if (!inPass(p) || !inPass(q) || linked(p, q)) continue;
        const std::uint32_t pBack = other(p, x), qBack = other(q, x);
        const double atP = cos(p, pBack, q), atQ = cos(q, qBack, p);
        if (std::max(atP, atQ) > best) continue;
        // The branch's spacing beside the crossing, and how far each reading is from it.
        const double spacing = std::sqrt(length(p, pBack) * length(q, qBack));
        const double between = std::abs(std::log(length(p, q) / spacing));
        const double shared = std::max(std::abs(std::log(length(p, x) / spacing)),
                                       std::abs(std::log(length(x, q) / spacing)));
        // A sample between two samples of a curve splits one step of it (p-q under the
        // square root of two times the spacing) into parts of which one is under a spacing
        // over that root; where p-q spans more, or p-x and x-q are both steps, x is a
        // sample of their curve (at uneven steps, one of them short).
        if (between >= kHalfStep || shared <= kHalfStep) continue;
        if (degree == 4) {
          bool crosses = false;
          for (const std::uint32_t y : around)
            if (y != p && y != q) crosses |= properlyCross(at(p), at(q), at(x), at(y));
          if (!crosses) continue;
        } else if (cos(x, p, q) <= kStraightCos) {
          continue;  // x lies on p's and q's curve: a junction at a shared sample
        }
        best = std::max(atP, atQ), chosen = {p, q};
      }
    if (chosen[0] == kNone) return false;
    unlink(chosen[0], x), unlink(chosen[1], x), link(chosen[0], chosen[1]);
    return true;
  }

  // Whether v is a sample where the clean rule's curve does not run on straight: a pass
  // that turns by more than 30 degrees, or three or more edges. Without roots, as it runs
  // on every vertex.
  bool isBent(std::uint32_t v) const {
    if (skip_[v] || nbr_[v].size() < 2) return false;
    if (nbr_[v].size() > 2) return true;
    const Point &o = at(v), &p = at(nbr_[v][0]), &q = at(nbr_[v][1]);
    const double ux = p.x - o.x, uy = p.y - o.y, wx = q.x - o.x, wy = q.y - o.y;
    const double dot = ux * wx + uy * wy;
    return dot >= 0 ||
           dot * dot < kStraightCos * kStraightCos * (ux * ux + uy * uy) * (wx * wx + wy * wy);
  }

  // Rejoins the samples of one zone (see crossBetweenSamples), given in lexicographic
  // order: drops the edges between them and joins them again, straightest join first, each
  // join running straight on, one step, from the edge its ends keep; then puts back the old
  // edges whose ends are both still short of theirs (a true corner in the zone keeps its
  // edges). The zone's parts (joined by old or new edges) are judged apart: a part keeps
  // its new edges where two of its new joins cross, none of its samples is left with fewer
  // edges than it had (or two), and each sample whose edges changed runs straight through;
  // otherwise it gets its old edges back. Returns how many parts kept new edges.
  std::size_t rejoin(const std::vector<std::uint32_t>& zone,
                     const std::vector<std::uint32_t>& zoneOf, std::uint32_t id) {
    for (std::uint32_t i = 0; i < zone.size(); ++i) slot_[zone[i]] = i;
    std::vector<Edge> old;
    for (const std::uint32_t v : zone)
      for (const std::uint32_t w : nbr_[v])
        if (zoneOf[w] == id && v < w) old.emplace_back(v, w);
    std::vector<std::vector<std::uint32_t>> before;
    for (const std::uint32_t v : zone) before.push_back(sorted(nbr_[v]));
    for (const auto& [v, w] : old) unlink(v, w);
    const std::vector<Edge> made = joinStraight(zone, zoneOf, id);
    for (const auto& [v, w] : old)
      if (!linked(v, w) && nbr_[v].size() < before[slot_[v]].size() &&
          nbr_[w].size() < before[slot_[w]].size())
        link(v, w);
    // The parts, and whether each is kept.
    std::vector<std::uint32_t> part(zone.size());
    std::iota(part.begin(), part.end(), 0u);
    auto find = [&](std::uint32_t i) {
      while (part[i] != i) i = part[i] = part[part[i]];
      return i;
    };
    for (const std::vector<Edge>* edges : std::array<const std::vector<Edge>*, 2>{&old, &made})
      for (const auto& [v, w] : *edges) part[find(slot_[v])] = find(slot_[w]);
    std::vector<char> fits(zone.size(), 1), crossed(zone.size(), 0);
    for (std::uint32_t i = 0; i < zone.size(); ++i) {
      const std::uint32_t v = zone[i];
      const bool changed = sorted(nbr_[v]) != before[i];
      // A curve's end may lose a chord; otherwise no sample loses edges, and every one
      // whose edges changed runs straight through.
      const bool end = nbr_[v].size() == 1 && lostOnlyChords(v, before[i]);
      if ((nbr_[v].size() < std::min<std::size_t>(before[i].size(), 2) && !end) ||
          (changed && !end && (nbr_[v].size() != 2 || isBent(v))))
        fits[find(i)] = 0;
    }
    for (std::size_t i = 0; i < made.size(); ++i)
      for (std::size_t j = i + 1; j < made.size(); ++j)
        if (properlyCross(at(made[i].first), at(made[i].second), at(made[j].first),
                          at(made[j].second)))
          crossed[find(slot_[made[i].first])] = 1;
    std::size_t kept = 0;
    for (std::uint32_t i = 0; i < zone.size(); ++i) {
      const std::uint32_t root = find(i);
      if (fits[root] && crossed[root]) {
        kept += root == i;
        continue;
      }
      // Back to its old edges: those to the rest of its part are dropped from both ends
      // (the part is the same for both), so each vertex just takes its old list back.
      nbr_[zone[i]] = before[i];
    }
    return kept;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  const Point& at(std::uint32_t v) const { return g_.points[v]; }
  double cos(std::uint32_t v, std::uint32_t p, std::uint32_t q) const {
    return cosineAt(at(v), at(p), at(q));
  }
  double length(std::uint32_t u, std::uint32_t v) const {
    return std::sqrt(squaredDistance(at(u), at(v)));
  }
  // Whether every edge v had (`had`) and lost is longer than the square root of two times
  // each edge it keeps: not a step of its curve, but a chord the clean rule drew from a
  // curve's end across a crossing near it.
  bool lostOnlyChords(std::uint32_t v, const std::vector<std::uint32_t>& had) const {
    double kept = 0;
    for (const std::uint32_t w : nbr_[v]) kept = std::max(kept, squaredDistance(at(v), at(w)));
    if (kept == 0) return false;
    for (const std::uint32_t w : had)
      if (!linked(v, w) && squaredDistance(at(v), at(w)) <= 2 * kept) return false;
    return true;
  }
  // A sample inside a curve: two edges, outside `skip`.
  bool inPass(std::uint32_t v) const { return !skip_[v] && nbr_[v].size() == 2; }
  std::uint32_t other(std::uint32_t v, std::uint32_t w) const {
    return nbr_[v][0] == w ? nbr_[v][1] : nbr_[v][0];
  }
  bool linked(std::uint32_t u, std::uint32_t v) const {
    return std::find(nbr_[u].begin(), nbr_[u].end(), v) != nbr_[u].end();
  }
  // The greedy joins of rejoin, made in nbr_ and returned. A join is an end run on to a
  // sample with no edge (the inner samples of a long shallow crossing), to another end, or
  // through a sample with no edge to another end. Each round makes the join whose worst
  // end strays least from the direction its curve was heading (see heading), ties to the
  // lexicographically first; every pass it makes turns by 30 degrees at most.
  std::vector<Edge> joinStraight(const std::vector<std::uint32_t>& zone,
                                 const std::vector<std::uint32_t>& zoneOf, std::uint32_t id) {
    struct Join {
      double worst = kStraightCos;
      Edge first{kNone, kNone};
      Edge second{kNone, kNone};  // a threaded sample's other join
      bool deadEnd = false;       // onto a sample with no straight way on
    };
    // Scores that differ only by rounding (the straight runs of a sampled line all score
    // -1) are ties, so that the choice does not depend on where or how large the drawing is.
    // A join onto a sample with no way on comes after every other: where the branches run
    // close, the other branch's sample may lie straighter ahead than the own one does.
    auto better = [&](const Join& a, const Join& b) {
      if (b.first.first == kNone) return true;
      if (a.deadEnd != b.deadEnd) return b.deadEnd;
      if (std::abs(a.worst - b.worst) > kTie) return a.worst < b.worst;
      return lexicographicallyFirst(a.first, b.first);
    };
    auto offer = [&](Join& best, const Join& join) {
      if (join.worst <= kStraightCos && better(join, best)) best = join;
    };
    auto open = [&](std::uint32_t w) { return zoneOf[w] == id && nbr_[w].size() < 2; };
    // The Delaunay neighbours of u and theirs: a step across a crossing may have the other
    // branch's sample between its ends.
    auto around = [&](std::uint32_t u, auto&& visit) {
      for (std::uint32_t i = g_.adjOffset[u]; i < g_.adjOffset[u + 1]; ++i) {
        const std::uint32_t a = g_.adj[i];
        if (a != u) visit(a);
        for (std::uint32_t j = g_.adjOffset[a]; j < g_.adjOffset[a + 1]; ++j)
          if (g_.adj[j] != u) visit(g_.adj[j]);
      }
    };
    std::vector<Edge> made;
    for (;;) {
      Join best;
      for (const std::uint32_t u : zone) {
        if (nbr_[u].size() != 1) continue;  // only ends with a direction lead a join
        const std::uint32_t back = nbr_[u][0];
        around(u, [&](std::uint32_t w) {
          if (!open(w) || linked(u, w)) return;
          if (cos(u, back, w) > kStraightCos) return;
          const double atU = heading(u, back, w);
          const Edge uw{std::min(u, w), std::max(u, w)};
          if (nbr_[w].size() == 1) {
            const std::uint32_t wBack = nbr_[w][0];
            if (cos(w, wBack, u) <= kStraightCos && oneStep(u, back, w, wBack))
              offer(best, {std::max(atU, heading(w, wBack, u)), uw});
            return;
          }
          if (!oneStep(u, back, w, w)) return;  // w has no edge: u's alone gives the spacing
          // Scored with its straightest way on from w, to an end or a sample with no edge.
          double onward = 1;
          around(w, [&](std::uint32_t v) {
            if (v != u && open(v) && !linked(v, w) && oneStep(w, u, v, v))
              onward = std::min(onward, carried(back, u, w, v));
          });
          if (onward <= kStraightCos)
            offer(best, {std::max(atU, onward), uw});
          else
            offer(best, {atU, uw, {kNone, kNone}, true});
          around(w, [&](std::uint32_t v) {
            if (v == u || !open(v) || nbr_[v].size() != 1 || linked(v, w)) return;
            const std::uint32_t vBack = nbr_[v][0];
            if (vBack == u || cos(v, vBack, w) > kStraightCos || !oneStep(v, vBack, w, w)) return;
            offer(best, {std::max({atU, heading(v, vBack, w), cos(w, u, v)}),
                         uw,
                         {std::min(v, w), std::max(v, w)}});
          });
        });
      }
      const Join& join = best;
      if (join.first.first == kNone) return made;
      link(join.first.first, join.first.second);
      made.push_back(join.first);
      if (join.second.first != kNone) {
        link(join.second.first, join.second.second);
        made.push_back(join.second);
      }
    }
  }

  // How well a step from end u (whose edge is to back) to w keeps the curve's heading: the
  // cosine, negated, between u -> w and the direction u -> back turned around and on by
  // the turn the curve made at back (so a circle's next sample scores -1, as a line's
  // does). Where back has no pass to read a turn from, the straight direction.
  double heading(std::uint32_t u, std::uint32_t back, std::uint32_t w) const {
    if (nbr_[back].size() == 2) return carried(other(back, u), back, u, w);
    return cos(u, back, w);
  }
  // The same for a curve a -> b -> c going on to d: the negated cosine between c -> d and
  // b -> c turned by the turn the curve made at b.
  double carried(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    double dx = at(c).x - at(b).x, dy = at(c).y - at(b).y;
    const double ex = at(b).x - at(a).x, ey = at(b).y - at(a).y;
    // The turn at b, as a rotation (cosine, sine) from its incoming to its outgoing
    // direction, applied once more.
    const double norm = std::sqrt((ex * ex + ey * ey) * (dx * dx + dy * dy));
    const double co = (ex * dx + ey * dy) / norm, si = (ex * dy - ey * dx) / norm;
    const double rx = co * dx - si * dy, ry = si * dx + co * dy;
    dx = rx, dy = ry;
    const double wx = at(d).x - at(c).x, wy = at(d).y - at(c).y;
    return -(dx * wx + dy * wy) / std::sqrt((dx * dx + dy * dy) * (wx * wx + wy * wy));
  }
  static std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> list) {
    std::sort(list.begin(), list.end());
    return list;
  }
  bool lexicographicallyFirst(const Edge& e, const Edge& f) const {
    const bool eFirst = pointLess(at(e.first), at(e.second));
    const Point &e0 = at(eFirst ? e.first : e.second), &e1 = at(eFirst ? e.second : e.first);
    const bool fFirst = pointLess(at(f.first), at(f.second));
    const Point &f0 = at(fFirst ? f.first : f.second), &f1 = at(fFirst ? f.second : f.first);
    return pointLess(e0, f0) || (!pointLess(f0, e0) && pointLess(e1, f1));
  }
  void link(std::uint32_t u, std::uint32_t v) { nbr_[u].push_back(v), nbr_[v].push_back(u); }
  void unlink(std::uint32_t u, std::uint32_t v) {
    nbr_[u].erase(std::find(nbr_[u].begin(), nbr_[u].end(), v));
    nbr_[v].erase(std::find(nbr_[v].begin(), nbr_[v].end(), u));
  }
  // Whether u-v is one step along a curve whose samples before u and after v are uBack and
  // vBack (v itself when v has none): closer to one spacing there than to two (on a log scale, the
  // midpoint is the square root of two), so that it does not span a sample of its own curve.
  bool oneStep(std::uint32_t u, std::uint32_t uBack, std::uint32_t v, std::uint32_t vBack) const {
    const double step = length(u, v);
    return step * step < 2 * length(u, uBack) * (vBack == v ? length(u, uBack) : length(v, vBack));
  }

  const DelaunayGraph& g_;
  const std::vector<char>& skip_;
  Adjacency& nbr_;
  std::vector<std::uint32_t> slot_;  // a zone vertex's place in its zone
};

}  // namespace

std::size_t crossBetweenSamples(const DelaunayGraph& g, const std::vector<char>& skip,
                                Adjacency& nbr) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  Repair repair(g, skip, nbr);
  // Each repair looks only at the vertices that can take part in it, and visits them in
  // lexicographic order; finding them is one cheap pass over all vertices.
  auto inOrder = [&](std::vector<std::uint32_t>& vertices) {
    sortByPosition(g.points, vertices);
    return vertices;
  };
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!skip[v] && nbr[v].size() == 4) candidates.push_back(v);
  std::size_t made = 0;
  for (const std::uint32_t x : inOrder(candidates)) made += repair.unthread(x);
  // Zones: the bent samples and their neighbours, joined by Delaunay edges (the two bent
  // curves at a crossing need not touch).
  // Curve ends and lone samples reached from a bent sample through Delaunay edges and
  // other such ends belong to it too: at a shallow crossing the samples nearest the
  // crossing are often cut off as short pieces of their own.
  std::vector<char> inZone(n, 0);
  std::vector<std::uint32_t> reach;
  for (std::uint32_t v = 0; v < n; ++v)
    if (repair.isBent(v)) {
      inZone[v] = 1, reach.push_back(v);
      for (const std::uint32_t w : nbr[v]) inZone[w] |= !skip[w];
    }
  while (!reach.empty()) {
    const std::uint32_t v = reach.back();
    reach.pop_back();
    for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i)
      if (const std::uint32_t w = g.adj[i]; !skip[w] && nbr[w].size() < 2 && !inZone[w])
        inZone[w] = 1, reach.push_back(w);
  }
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> zoneOf(n, none);
  std::vector<std::uint32_t> zone, stack;
  candidates.clear();
  for (std::uint32_t v = 0; v < n; ++v)
    if (inZone[v]) candidates.push_back(v);
  std::uint32_t id = 0;
  for (const std::uint32_t start : inOrder(candidates)) {
    if (zoneOf[start] != none) continue;
    zone.clear(), stack.assign(1, start), zoneOf[start] = id;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back(), zone.push_back(v);
      for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i)
        if (const std::uint32_t w = g.adj[i]; inZone[w] && zoneOf[w] == none)
          zoneOf[w] = id, stack.push_back(w);
    }
    if (zone.size() >= 4 && zone.size() <= kMaxZone)
      made += repair.rejoin(inOrder(zone), zoneOf, id);
    ++id;
  }
  // Branch ends a curve was bent through, last: at a crossing between samples a sample of
  // three edges is part of a zone's V's, which the rejoining mends as a whole.
  candidates.clear();
  for (std::uint32_t v = 0; v < n; ++v)
    if (!skip[v] && nbr[v].size() == 3) candidates.push_back(v);
  for (const std::uint32_t x : inOrder(candidates)) made += repair.unthread(x);
  return made;
}

}  // namespace recurve::crossing
