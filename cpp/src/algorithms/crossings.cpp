#include "algorithms/crossings.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

namespace recurve::crossing {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Whether segments ab and cd cross at a point inside both (CGAL's exact orientation test).
bool properlyCross(const Point& a, const Point& b, const Point& c, const Point& d) {
  const auto orientation = Kernel().orientation_2_object();
  const Kernel::Point_2 pa(a.x, a.y), pb(b.x, b.y), pc(c.x, c.y), pd(d.x, d.y);
  const auto c1 = orientation(pa, pb, pc), d1 = orientation(pa, pb, pd);
  const auto a2 = orientation(pc, pd, pa), b2 = orientation(pc, pd, pb);
  return c1 != CGAL::COLLINEAR && d1 != CGAL::COLLINEAR && c1 != d1 && a2 != CGAL::COLLINEAR &&
         b2 != CGAL::COLLINEAR && a2 != b2;
}

class Repair {
 public:
  Repair(const DelaunayGraph& g, const std::vector<char>& skip, Adjacency& nbr)
      : g_(g), skip_(skip), nbr_(nbr) {}

  // x's neighbours p and q join each other instead of x; see crossBetweenSamples.
  bool unthread(std::uint32_t x) {
    if (skip_[x] || nbr_[x].size() != 4) return false;
    const std::vector<std::uint32_t> around = nbr_[x];
    double best = kStraightCos;
    std::array<std::uint32_t, 2> chosen{kNone, kNone};
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j) {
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
        if (between >= shared) continue;
        bool crosses = false;
        for (const std::uint32_t y : around)
          if (y != p && y != q) crosses |= properlyCross(at(p), at(q), at(x), at(y));
        if (!crosses) continue;
        best = std::max(atP, atQ), chosen = {p, q};
      }
    if (chosen[0] == kNone) return false;
    unlink(chosen[0], x), unlink(chosen[1], x), link(chosen[0], chosen[1]);
    return true;
  }

  // Edge p-q and another r-s become p-r and q-s; see crossBetweenSamples.
  bool swapAt(std::uint32_t p) {
    if (!inPass(p)) return false;
    double best = kStraightCos;
    std::array<std::uint32_t, 4> chosen{kNone, kNone, kNone, kNone};
    for (const std::uint32_t q : nbr_[p]) {
      if (!inPass(q)) continue;
      const std::uint32_t pBack = other(p, q), qBack = other(q, p);
      const double oldP = cos(p, pBack, q), oldQ = cos(q, qBack, p);
      for (const std::uint32_t near : {p, q})
        for (std::uint32_t i = g_.adjOffset[near]; i < g_.adjOffset[near + 1]; ++i) {
          const std::uint32_t r = g_.adj[i];
          if (r == p || r == q || r == pBack || !inPass(r) || linked(p, r)) continue;
          for (const std::uint32_t s : nbr_[r]) {
            if (s == p || s == q || s == qBack || !inPass(s) || linked(q, s)) continue;
            const std::uint32_t rBack = other(r, s), sBack = other(s, r);
            if (rBack == p || sBack == q) continue;
            const double newP = cos(p, pBack, r), newR = cos(r, rBack, p);
            const double newQ = cos(q, qBack, s), newS = cos(s, sBack, q);
            const double worst = std::max({newP, newR, newQ, newS});
            if (worst > best || newP >= oldP || newQ >= oldQ || newR >= cos(r, rBack, s) ||
                newS >= cos(s, sBack, r))
              continue;
            if (!oneStep(p, pBack, r, rBack) || !oneStep(q, qBack, s, sBack)) continue;
            if (!properlyCross(at(p), at(r), at(q), at(s))) continue;
            best = worst, chosen = {p, q, r, s};
          }
        }
    }
    if (chosen[0] == kNone) return false;
    const auto [a, b, c, d] = chosen;
    unlink(a, b), unlink(c, d), link(a, c), link(b, d);
    return true;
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
  // A sample inside a curve: two edges, outside `skip`.
  bool inPass(std::uint32_t v) const { return !skip_[v] && nbr_[v].size() == 2; }
  std::uint32_t other(std::uint32_t v, std::uint32_t w) const {
    return nbr_[v][0] == w ? nbr_[v][1] : nbr_[v][0];
  }
  bool linked(std::uint32_t u, std::uint32_t v) const {
    return std::find(nbr_[u].begin(), nbr_[u].end(), v) != nbr_[u].end();
  }
  void link(std::uint32_t u, std::uint32_t v) { nbr_[u].push_back(v), nbr_[v].push_back(u); }
  void unlink(std::uint32_t u, std::uint32_t v) {
    nbr_[u].erase(std::find(nbr_[u].begin(), nbr_[u].end(), v));
    nbr_[v].erase(std::find(nbr_[v].begin(), nbr_[v].end(), u));
  }
  // Whether u-v is one step along a curve whose samples before u and after v are uBack and
  // vBack: closer to one spacing there than to two (on a log scale, the midpoint is the
  // square root of two), so that it does not span a sample of its own curve.
  bool oneStep(std::uint32_t u, std::uint32_t uBack, std::uint32_t v, std::uint32_t vBack) const {
    const double step = length(u, v);
    return step * step < 2 * length(u, uBack) * length(v, vBack);
  }

  const DelaunayGraph& g_;
  const std::vector<char>& skip_;
  Adjacency& nbr_;
};

}  // namespace

std::size_t crossBetweenSamples(const DelaunayGraph& g, const std::vector<char>& skip,
                                Adjacency& nbr) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return pointLess(g.points[a], g.points[b]); });
  Repair repair(g, skip, nbr);
  std::size_t made = 0;
  for (const std::uint32_t x : order) made += repair.unthread(x);
  for (const std::uint32_t p : order) made += repair.swapAt(p);
  return made;
}

}  // namespace recurve::crossing
