// SIG-Connect2D: the SIG initial graph made into one component, closed into a region of
// Delaunay triangles, then inflated and sculpted into one simple polygon through every
// point.
#include <algorithm>
#include <boost/pending/disjoint_sets.hpp>
#include <cmath>
#include <queue>
#include <string>
#include <unordered_set>

#include "algorithms/algorithm.hpp"
#include "algorithms/sig/sig_graph.hpp"

namespace recurve {
namespace sig {

namespace {

double distance(const Point& a, const Point& b) { return std::sqrt(squaredDistance(a, b)); }

// Triangles in a canonical order (sorted corner points), to break exact cost ties the
// same way whatever the input order.
bool triangleLess(const std::vector<Point>& pts, const std::array<std::uint32_t, 3>& a,
                  const std::array<std::uint32_t, 3>& b) {
  auto sorted = [&](const std::array<std::uint32_t, 3>& t) {
    std::array<const Point*, 3> c{&pts[t[0]], &pts[t[1]], &pts[t[2]]};
    std::sort(c.begin(), c.end(), [](const Point* p, const Point* q) { return pointLess(*p, *q); });
    return c;
  };
  const auto ca = sorted(a), cb = sorted(b);
  for (int k = 0; k < 3; ++k) {
    if (pointLess(*ca[k], *cb[k])) return true;
    if (pointLess(*cb[k], *ca[k])) return false;
  }
  return false;
}

// A min-queue of triangles by toggle cost with lazy invalidation: an entry is stale when
// the triangle's version has moved on since it was pushed.
class CostQueue {
 public:
  explicit CostQueue(const Region& region) : region_(region), heap_(Later{&region}) {}
  void push(std::uint32_t t) { heap_.push({region_.toggleCost(t), t, region_.version(t)}); }
  // The cheapest entry that is still current, or false when none is left.
  bool pop(std::uint32_t& t) {
    while (!heap_.empty()) {
      const Entry e = heap_.top();
      heap_.pop();
      if (e.version == region_.version(e.triangle)) {
        t = e.triangle;
        return true;
      }
    }
    return false;
  }

 private:
  struct Entry {
    double cost;
    std::uint32_t triangle, version;
  };
  struct Later {
    const Region* region;
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.cost != b.cost) return a.cost > b.cost;
      const auto& tris = region->triangles();
      return triangleLess(region->points(), tris[b.triangle], tris[a.triangle]);
    }
  };
  const Region& region_;
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
};

// With stages, snapshots of the region's boundary at a few evenly spaced changes of a
// loop (inflate, sculpt), whose length was measured on a copy of the region first.
class RegionSnapshots {
 public:
  RegionSnapshots(StageRecorder* stages, std::string id,
                  std::string (*caption)(std::size_t, std::size_t), std::size_t total)
      : stages_(stages), id_(std::move(id)), caption_(caption), loop_(total) {}
  // After each change of the region.
  void changed(const Region& region) {
    if (!stages_ || !loop_.step()) return;
    stages_->record(id_ + "-" + std::to_string(++taken_), caption_(loop_.done(), loop_.total()),
                    region.boundary());
  }

 private:
  StageRecorder* stages_;
  std::string id_;
  std::string (*caption_)(std::size_t done, std::size_t total);
  LoopSnapshots loop_;
  std::size_t taken_ = 0;
};

}  // namespace

std::vector<std::uint32_t> connectComponents(const DelaunayGraph& g, const Lengths& lengths,
                                             EdgeSet& graph) {
  const std::size_t m = g.vertexCount();
  std::vector<std::uint32_t> rank(m), parent(m);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> sets(rank.data(), parent.data());
  for (std::uint32_t v = 0; v < m; ++v) sets.make_set(v);
  std::size_t components = m;
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    if (!graph.contains[e]) continue;
    const auto a = sets.find_set(g.edges[e].first), b = sets.find_set(g.edges[e].second);
    if (a != b) sets.link(a, b), --components;
  }
  std::vector<std::uint32_t> added;
  if (components <= 1) return added;
  // Only edges between different components can be Kruskal edges; sorting just those
  // keeps a nearly connected graph cheap.
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    if (!graph.contains[e] && sets.find_set(g.edges[e].first) != sets.find_set(g.edges[e].second))
      candidates.push_back(e);
  }
  std::sort(candidates.begin(), candidates.end(), EdgeOrder(g, lengths));
  for (const std::uint32_t e : candidates) {
    const auto a = sets.find_set(g.edges[e].first), b = sets.find_set(g.edges[e].second);
    if (a == b) continue;
    sets.link(a, b);
    graph.add(g, e);
    added.push_back(e);
    if (--components == 1) break;
  }
  return added;
}

namespace {

// The graph's own adjacency, for testing triangle sides: up to three neighbours stored
// with the vertex (one memory access; degrees are mostly 2), the rest in a sorted list.
class GraphAdjacency {
 public:
  GraphAdjacency(const DelaunayGraph& g, const EdgeSet& graph) : slots_(g.vertexCount()) {
    auto put = [&](std::uint32_t a, std::uint32_t b) {
      Slot& slot = slots_[a];
      if (slot.count < slot.next.size())
        slot.next[slot.count] = b;
      else
        overflow_.emplace_back(a, b);
      ++slot.count;
    };
    for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
      if (!graph.contains[e]) continue;
      put(g.edges[e].first, g.edges[e].second);
      put(g.edges[e].second, g.edges[e].first);
    }
    std::sort(overflow_.begin(), overflow_.end());
  }
  bool linked(std::uint32_t a, std::uint32_t b) const {
    const Slot& slot = slots_[a];
    const std::uint32_t inline_ = std::min<std::uint32_t>(slot.count, slot.next.size());
    for (std::uint32_t k = 0; k < inline_; ++k) {
      if (slot.next[k] == b) return true;
    }
    return slot.count > slot.next.size() &&
           std::binary_search(overflow_.begin(), overflow_.end(), std::make_pair(a, b));
  }

 private:
  struct Slot {
    std::array<std::uint32_t, 3> next{};
    std::uint32_t count = 0;
  };
  std::vector<Slot> slots_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> overflow_;
};

// Whether side k of Delaunay triangle t is a graph edge.
bool sideInGraph(const DelaunayGraph& g, const GraphAdjacency& adjacency, std::uint32_t t, int k) {
  return adjacency.linked(g.triangles[t][next(k)], g.triangles[t][prev(k)]);
}

std::uint32_t edgeId(const DelaunayGraph& g, std::uint32_t a, std::uint32_t b) {
  for (std::uint32_t k = g.adjOffset[a]; k < g.adjOffset[a + 1]; ++k) {
    if (g.adj[k] == b) return g.adjEdge[k];
  }
  return static_cast<std::uint32_t>(-1);  // not reached: triangle sides are Delaunay edges
}

// Sides (triangle, k) of outside triangles that are graph edges.
using Sides = std::vector<std::pair<std::uint32_t, int>>;

// Floods the outside from the hull across non-graph sides; returns the inside flags and,
// if asked, the graph sides the flood ran into.
std::vector<char> enclosedTriangles(const DelaunayGraph& g, const GraphAdjacency& adjacency,
                                    Sides* blocked) {
  const std::size_t count = g.triangles.size();
  std::vector<char> outside(count, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t t = 0; t < count; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (g.triangleNeighbors[t][k] >= 0) continue;
      if (sideInGraph(g, adjacency, t, k)) {
        if (blocked) blocked->emplace_back(t, k);
      } else if (!outside[t]) {
        outside[t] = 1, stack.push_back(t);
      }
    }
  }
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const std::int32_t n = g.triangleNeighbors[t][k];
      if (n < 0) continue;
      if (sideInGraph(g, adjacency, t, k)) {
        if (blocked) blocked->emplace_back(t, k);
      } else if (!outside[n]) {
        outside[n] = 1, stack.push_back(static_cast<std::uint32_t>(n));
      }
    }
  }
  for (auto& o : outside) o = !o;
  return outside;
}

}  // namespace

std::vector<char> enclosedTriangles(const DelaunayGraph& g, const EdgeSet& graph) {
  return enclosedTriangles(g, GraphAdjacency(g, graph), nullptr);
}

// The heuristic is described with its declaration in sig_graph.hpp.
std::vector<std::uint32_t> closeBoundaries(const DelaunayGraph& g, EdgeSet& graph,
                                           std::vector<char>& inside) {
  Sides blocked;
  inside = enclosedTriangles(g, GraphAdjacency(g, graph), &blocked);
  // Graph edges with no inside triangle on either side, each once with its triangles: the
  // flood meets a graph side between two outside triangles from both, so only the record
  // from the lower triangle id is kept.
  struct Dangling {
    Edge ends;
    double squaredLength;
    std::array<std::int32_t, 2> triangles;
  };
  std::vector<Dangling> dangling;
  for (const auto& [t, k] : blocked) {
    const std::int32_t n = g.triangleNeighbors[t][k];
    if (inside[t] || (n >= 0 && inside[n])) continue;
    if (n >= 0 && static_cast<std::uint32_t>(n) < t) continue;
    const std::uint32_t a = g.triangles[t][next(k)], b = g.triangles[t][prev(k)];
    dangling.push_back({{std::min(a, b), std::max(a, b)},
                        squaredDistance(g.points[a], g.points[b]),
                        {static_cast<std::int32_t>(t), n}});
  }
  // Shortest first; equal lengths by the end points, as in EdgeOrder.
  auto canonical = [&](const Edge& e) {
    const Point *p = &g.points[e.first], *q = &g.points[e.second];
    if (pointLess(*q, *p)) std::swap(p, q);
    return std::make_pair(p, q);
  };
  std::sort(dangling.begin(), dangling.end(), [&](const Dangling& x, const Dangling& y) {
    if (x.squaredLength != y.squaredLength) return x.squaredLength < y.squaredLength;
    const auto cx = canonical(x.ends), cy = canonical(y.ends);
    if (pointLess(*cx.first, *cy.first)) return true;
    if (pointLess(*cy.first, *cx.first)) return false;
    return pointLess(*cx.second, *cy.second);
  });

  std::vector<std::uint32_t> added;
  for (const Dangling& d : dangling) {
    const auto [a, b] = d.ends;
    std::int32_t best = -1;
    double bestDetour = 0;
    const Point* bestApex = nullptr;
    bool alreadyClosed = false;
    for (const std::int32_t t : d.triangles) {
      if (t < 0) continue;
      if (inside[t]) alreadyClosed = true;
      const auto& tri = g.triangles[t];
      const std::uint32_t c = tri[0] != a && tri[0] != b   ? tri[0]
                              : tri[1] != a && tri[1] != b ? tri[1]
                                                           : tri[2];
      const Point& apex = g.points[c];
      const double detour = distance(g.points[a], apex) + distance(g.points[b], apex);
      if (best < 0 || detour < bestDetour || (detour == bestDetour && pointLess(apex, *bestApex)))
        best = t, bestDetour = detour, bestApex = &apex;
    }
    if (alreadyClosed) continue;
    inside[best] = 1;
    added.push_back(static_cast<std::uint32_t>(best));
    const auto& tri = g.triangles[best];
    for (int k = 0; k < 3; ++k) graph.add(g, edgeId(g, tri[next(k)], tri[prev(k)]));
  }
  return added;
}

std::size_t inflate(const DelaunayGraph& g, Region& region, StageRecorder* stages) {
  const std::size_t m = g.vertexCount();
  std::size_t total = 0;
  if (stages) {
    Region probe = region;
    total = inflate(g, probe);
  }
  RegionSnapshots snapshots(
      stages, "inflate",
      [](std::size_t done, std::size_t all) {
        return "Inflate: " + std::to_string(done) + " of " + std::to_string(all) +
               " triangles added where a point's boundary is not one simple curve";
      },
      total);
  auto nonConforming = [&](std::uint32_t v) { return region.boundaryDegree(v) > 2; };
  auto candidate = [&](std::uint32_t t) {
    if (region.inside(t)) return false;
    for (const std::uint32_t v : region.triangles()[t]) {
      if (nonConforming(v)) return true;
    }
    return false;
  };
  CostQueue queue(region);
  auto pushAround = [&](std::uint32_t v) {
    for (const std::uint32_t t : region.around(v)) {
      if (!region.inside(t)) queue.push(t);
    }
  };
  for (std::uint32_t v = 0; v < m; ++v) {
    if (nonConforming(v)) pushAround(v);
  }
  std::size_t added = 0;
  for (std::uint32_t t; queue.pop(t);) {
    if (!candidate(t)) continue;
    const auto tri = region.triangles()[t];
    std::array<bool, 3> was{};
    for (int k = 0; k < 3; ++k) was[k] = nonConforming(tri[k]);
    region.toggle(t);
    ++added;
    snapshots.changed(region);
    // New non-conforming vertices bring their exterior triangles; neighbours of t have a
    // new cost (their version moved), so they are queued again if still candidates.
    for (int k = 0; k < 3; ++k) {
      if (!was[k] && nonConforming(tri[k])) pushAround(tri[k]);
    }
    for (int k = 0; k < 3; ++k) {
      const std::int32_t n = region.neighbor(t, k);
      if (n >= 0 && candidate(static_cast<std::uint32_t>(n)))
        queue.push(static_cast<std::uint32_t>(n));
    }
  }
  return added;
}

std::size_t fillHoles(Region& region) {
  const std::size_t count = region.triangles().size();
  std::vector<char> reached(count, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t t = 0; t < count; ++t) {
    if (region.inside(t)) continue;
    for (int k = 0; k < 3; ++k) {
      if (region.neighbor(t, k) < 0 && !reached[t]) reached[t] = 1, stack.push_back(t);
    }
  }
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const std::int32_t n = region.neighbor(t, k);
      if (n >= 0 && !region.inside(n) && !reached[n]) reached[n] = 1, stack.push_back(n);
    }
  }
  std::size_t filled = 0;
  for (std::uint32_t t = 0; t < count; ++t) {
    if (!region.inside(t) && !reached[t]) region.toggle(t), ++filled;
  }
  return filled;
}

namespace {

// The side of t that sculpting would open (its only boundary side, with the opposite
// vertex interior), or -1 when t is not removable.
int sculptSide(const Region& region, std::uint32_t t) {
  if (!region.inside(t)) return -1;
  int side = -1;
  for (int k = 0; k < 3; ++k) {
    if (!region.edgeOnBoundary(t, k)) continue;
    if (side >= 0) return -1;  // two boundary sides: removing t would drop a point
    side = k;
  }
  if (side < 0 || !region.interior(region.triangles()[t][side])) return -1;  // or pinch
  return side;
}

// The corner of t at x (t is known to contain x).
int cornerAt(const Region& region, std::uint32_t t, std::uint32_t x) {
  const auto& tri = region.triangles()[t];
  return tri[0] == x ? 0 : tri[1] == x ? 1 : 2;
}

// The triangle path (not including v's own triangles) from v's star to the nearest inside
// triangle with a boundary side, breadth first over inside triangles. Among the nearest
// such triangles the first in canonical order is taken, skipping `excluded` ones. Empty
// when there is none within the search limit.
std::vector<std::uint32_t> pathToBoundary(const Region& region, std::uint32_t v,
                                          const std::vector<std::uint32_t>& excluded) {
  constexpr std::size_t kSearchLimit = 4096;  // keeps a pathological search bounded
  std::vector<std::uint32_t> order;           // breadth-first order
  std::vector<std::int32_t> from;             // parent index in `order`, -1 next to v
  std::vector<std::uint32_t> depth;
  std::unordered_set<std::uint32_t> seen;
  {
    const std::uint32_t first = region.someTriangle(v);
    std::uint32_t t = first;
    do {
      seen.insert(t);
      const int k = cornerAt(region, t, v);
      const std::int32_t turn = region.neighbor(t, next(k));  // rotate around v
      if (turn < 0) return {};                                // v is not interior
      t = static_cast<std::uint32_t>(turn);
    } while (t != first && seen.size() < kSearchLimit);
    do {
      const std::int32_t n = region.neighbor(t, cornerAt(region, t, v));
      if (n >= 0 && region.inside(n) && seen.insert(static_cast<std::uint32_t>(n)).second) {
        order.push_back(static_cast<std::uint32_t>(n));
        from.push_back(-1);
        depth.push_back(0);
      }
      t = static_cast<std::uint32_t>(region.neighbor(t, next(cornerAt(region, t, v))));
    } while (t != first);
  }
  auto isTarget = [&](std::uint32_t t) {
    if (std::find(excluded.begin(), excluded.end(), t) != excluded.end()) return false;
    for (int k = 0; k < 3; ++k) {
      if (region.edgeOnBoundary(t, k)) return true;
    }
    return false;
  };
  std::int32_t best = -1;
  for (std::size_t i = 0; i < order.size() && order.size() < kSearchLimit; ++i) {
    const std::uint32_t t = order[i];
    if (best >= 0 && depth[i] > depth[best]) break;  // the nearest layer is done
    if (isTarget(t)) {
      const auto& tris = region.triangles();
      if (best < 0 || triangleLess(region.points(), tris[t], tris[order[best]]))
        best = static_cast<std::int32_t>(i);
      continue;  // no path goes on through a target
    }
    for (int k = 0; k < 3; ++k) {
      const std::int32_t n = region.neighbor(t, k);
      if (n < 0 || !region.inside(n) || !seen.insert(static_cast<std::uint32_t>(n)).second)
        continue;
      order.push_back(static_cast<std::uint32_t>(n));
      from.push_back(static_cast<std::int32_t>(i));
      depth.push_back(depth[i] + 1);
    }
  }
  std::vector<std::uint32_t> path;
  for (std::int32_t i = best; i >= 0; i = from[i]) path.push_back(order[i]);
  std::reverse(path.begin(), path.end());
  return path;
}

// Fallback when no removable triangle is left but v is still interior: re-triangulate
// inside the region, flipping the sides opposite v along a triangle path to the boundary,
// so that v gets a triangle on a boundary side. Each flip needs a strictly convex pair;
// when one is not, another target is tried. The region as a set never changes.
bool flipTowardsBoundary(Region& region, std::uint32_t v) {
  constexpr int kAttempts = 8;
  std::vector<std::uint32_t> failed;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::vector<std::uint32_t> path = pathToBoundary(region, v, failed);
    if (path.empty()) return false;
    bool flipped = true;
    // Each step flips the side between v's triangle and the next path triangle, so v's
    // star swallows that triangle's area and borders the one after it.
    for (const std::uint32_t step : path) {
      const std::uint32_t first = region.someTriangle(v);
      std::uint32_t t = first;
      int side = -1;
      do {
        const int k = cornerAt(region, t, v);
        if (region.neighbor(t, k) == static_cast<std::int32_t>(step)) {
          side = k;
          break;
        }
        t = static_cast<std::uint32_t>(region.neighbor(t, next(k)));
      } while (t != first);
      if (side < 0 || !region.flip(t, side)) {
        flipped = false;
        break;
      }
    }
    if (flipped) return true;
    failed.push_back(path.back());
  }
  return false;
}

}  // namespace

std::size_t sculpt(Region& region, StageRecorder* stages) {
  const auto& tris = region.triangles();
  std::size_t total = 0;
  if (stages) {
    Region probe = region;
    sculpt(probe);
    total = region.insideCount() - probe.insideCount();
  }
  RegionSnapshots snapshots(
      stages, "sculpt",
      [](std::size_t done, std::size_t all) {
        return "Sculpt: " + std::to_string(done) + " of " + std::to_string(all) +
               " triangles removed to bring inner points onto the boundary";
      },
      total);
  const std::size_t m = region.points().size();
  bool anyInterior = false;
  for (std::uint32_t v = 0; v < m && !anyInterior; ++v) anyInterior = region.interior(v);
  if (!anyInterior) return 0;  // a clean curve: no need to scan the triangles
  CostQueue queue(region);
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    if (sculptSide(region, t) >= 0) queue.push(t);
  }
  auto drain = [&] {
    for (std::uint32_t t; queue.pop(t);) {
      if (sculptSide(region, t) < 0) continue;
      region.toggle(t);
      snapshots.changed(region);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t n = region.neighbor(t, k);
        if (n >= 0 && sculptSide(region, static_cast<std::uint32_t>(n)) >= 0)
          queue.push(static_cast<std::uint32_t>(n));
      }
    }
  };
  drain();
  // Stuck (if anything is left): every triangle on the boundary has its third corner on
  // the boundary too. Sculpting never makes a vertex interior, so the list only shrinks.
  std::vector<std::uint32_t> interior;
  for (std::uint32_t v = 0; v < m; ++v) {
    if (region.interior(v)) interior.push_back(v);
  }
  sortByPosition(region.points(), interior);
  for (;;) {
    interior.erase(std::remove_if(interior.begin(), interior.end(),
                                  [&](std::uint32_t v) { return !region.interior(v); }),
                   interior.end());
    if (interior.empty()) return 0;
    bool progress = false;
    for (const std::uint32_t v : interior) {
      if (!flipTowardsBoundary(region, v)) continue;
      // v's star now reaches the boundary: its triangles there are removable.
      std::uint32_t t = region.someTriangle(v);
      const std::uint32_t first = t;
      do {
        if (sculptSide(region, t) >= 0) queue.push(t), progress = true;
        const std::int32_t turn = region.neighbor(t, next(cornerAt(region, t, v)));
        if (turn < 0) break;
        t = static_cast<std::uint32_t>(turn);
      } while (t != first);
      if (progress) break;
    }
    if (!progress) return interior.size();
    drain();
  }
}

}  // namespace sig

namespace {

// Whether the edges form one cycle through all m vertices.
bool isOneCycle(std::size_t m, const std::vector<Edge>& edges) {
  if (edges.size() != m || m < 3) return false;
  std::vector<std::array<std::uint32_t, 2>> links(m);
  std::vector<std::uint32_t> degree(m, 0);
  for (const auto& [a, b] : edges) {
    if (degree[a] >= 2 || degree[b] >= 2) return false;
    links[a][degree[a]++] = b;
    links[b][degree[b]++] = a;
  }
  std::uint32_t previous = 0, at = links[0][0];
  std::size_t steps = 1;
  while (at != 0 && steps <= m) {
    const std::uint32_t step = links[at][0] == previous ? links[at][1] : links[at][0];
    previous = at, at = step, ++steps;
  }
  return at == 0 && steps == m;
}

AlgorithmOutput runSigConnect2d(const DelaunayGraph& g, const Params&, StageRecorder* stages) {
  AlgorithmOutput out;
  if (g.dimension < 2) {
    // No triangle exists: the Delaunay edges are the path along the line (or nothing).
    out.edges = g.edges;
    if (g.vertexCount() > 0)
      out.warnings.push_back(g.vertexCount() < 3
                                 ? "fewer than 3 distinct points: returned an open path"
                                 : "input is collinear: returned an open path");
    return out;
  }
  // Why the result is one simple polygon through every point: after closing, every
  // vertex lies on a region triangle and the region is connected through vertices.
  // Inflation only adds triangles, and stops when every vertex has boundary degree <= 2,
  // i.e. its triangles form a single fan, so two parts can no longer meet at just a vertex:
  // the region is edge-connected. With its holes filled it is a disk, whose boundary is
  // one cycle of non-crossing Delaunay edges. Sculpting removes only triangles with one
  // boundary side and an interior third corner, which keeps a disk and puts that corner
  // on the boundary, until no vertex is interior. The warnings below report the cases
  // this does not reach (sculpting stuck even after flips), met by no test or stress input.
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet graph = sig::initialGraph(g, lengths, sig::kCloseAllEnds, stages);
  const std::size_t bridges = sig::connectComponents(g, lengths, graph).size();
  if (stages) {
    stages->record("connect",
                   "Connect: the shortest Delaunay edges between different pieces join them "
                   "into one (" +
                       std::to_string(bridges) + " added)",
                   graph.edges(g));
  }
  std::vector<char> inside;
  const std::size_t closed = sig::closeBoundaries(g, graph, inside).size();
  // The paper's initial graph (connected and closed), which the region is built from.
  out.graphEdges = graph.edges(g);
  if (stages) {
    stages->record("close",
                   "Boundary closing: each edge with no enclosed triangle beside it takes the "
                   "adjacent triangle of shorter detour (" +
                       std::to_string(closed) + " triangles)",
                   out.graphEdges);
  }
  sig::Region region(g, inside);
  // The enclosed set alone has no holes; closing and inflating can make some.
  if (closed > 0) sig::fillHoles(region);
  if (stages) {
    stages->record("region",
                   "Region: the boundary of the triangles the graph encloses, holes filled",
                   region.boundary());
  }
  if (sig::inflate(g, region, stages) > 0) sig::fillHoles(region);
  if (stages) {
    stages->record("inflate",
                   "Inflated: every point's triangles form one fan, so the region is a disk",
                   region.boundary());
  }
  const std::size_t stranded = sig::sculpt(region, stages);
  out.edges = region.boundary();
  if (stages) {
    stages->record("sculpt",
                   "Sculpted: triangles removed until every point is on the boundary, one "
                   "polygon through all of them",
                   out.edges);
  }
  if (stranded > 0) {
    out.warnings.push_back(std::to_string(stranded) +
                           " points could not be brought onto the boundary");
  } else if (!isOneCycle(g.vertexCount(), out.edges)) {
    out.warnings.push_back("the boundary is not a single polygon through every point");
  }
  return out;
}

}  // namespace

const Algorithm& sigConnect2dAlgorithm() {
  static const Algorithm algorithm{
      {
          "sig-connect2d",
          "SIG-Connect2D",
          "The SIG initial graph joined into one component, then inflated and sculpted into one "
          "closed polygon through every point.",
          {},
          RECURVE_ABOUT("Starts from the same SIG-on-Delaunay graph, connects it into one "
                        "component, closes holes at its boundary, then inflates and sculpts the "
                        "triangle region until its boundary is one simple closed polygon through "
                        "every point. It has no parameters and always returns a single closed "
                        "curve, so it suits one closed shape, not open or several curves."),
          RECURVE_ABOUT("“SIG-based Curve Reconstruction”, after Ohrhallinger and Mudur’s "
                        "Connect2D (“An Efficient Algorithm for Determining an Aesthetic Shape "
                        "Connecting Unorganized 2D Points”, 2013)."),
          // Cost: near-linear (Delaunay plus local work): the wasm bench has it at about 0.2 s
          // for 1e5 points and 2.3-2.8 s for 1e6 on a curve (this prior: 0.24 s and 3 s);
          // n^1.1 so that extrapolating up from small drawings errs on the slow side.
          {1.1, 7.5e-4},
          {0, ""},              // no point limit
          {false, true, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      true,
      runSigConnect2d};
  return algorithm;
}

}  // namespace recurve
