// The SIG steps that sigdt, auto and its noisy ordering share: the spheres-of-influence
// graph on the Delaunay triangulation, leaf elimination, degree reduction and open caps
// (sig_graph.hpp). They live apart from any one algorithm, so that each algorithm's file
// can leave the registry without taking them along.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "algorithms/sig/sig_graph.hpp"
#include "core/delaunay.hpp"

namespace recurve {
namespace sig {

namespace {

// The endpoints of an edge, lexicographically smaller point first.
std::pair<const Point*, const Point*> canonicalEnds(const DelaunayGraph& g, std::uint32_t e) {
  const Point* p = &g.points[g.edges[e].first];
  const Point* q = &g.points[g.edges[e].second];
  if (pointLess(*q, *p)) std::swap(p, q);
  return {p, q};
}

// Whether edge vw runs back along v's only graph edge vu (an angle under 90 degrees at
// v), as the chord to a neighbour's neighbour does at the end of an open curve.
bool foldsBack(const DelaunayGraph& g, const EdgeSet& graph, std::uint32_t v, std::uint32_t w) {
  for (std::uint32_t k = g.adjOffset[v]; k < g.adjOffset[v + 1]; ++k) {
    if (!graph.contains[g.adjEdge[k]]) continue;
    const Point &p = g.points[v], &u = g.points[g.adj[k]], &q = g.points[w];
    return (u.x - p.x) * (q.x - p.x) + (u.y - p.y) * (q.y - p.y) > 0;
  }
  return false;  // v has no edge yet
}

bool linked(const DelaunayGraph& g, const EdgeSet& graph, std::uint32_t a, std::uint32_t b) {
  for (std::uint32_t k = g.adjOffset[a]; k < g.adjOffset[a + 1]; ++k) {
    if (g.adj[k] == b) return graph.contains[g.adjEdge[k]] != 0;
  }
  return false;
}

}  // namespace

Lengths measure(const DelaunayGraph& g) {
  Lengths out;
  out.squared.resize(g.edges.size());
  std::vector<double> nearestSquared(g.vertexCount(), std::numeric_limits<double>::infinity());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto [a, b] = g.edges[e];
    const double d = squaredDistance(g.points[a], g.points[b]);
    out.squared[e] = d;
    nearestSquared[a] = std::min(nearestSquared[a], d);
    nearestSquared[b] = std::min(nearestSquared[b], d);
  }
  out.nearest.resize(g.vertexCount());
  for (std::size_t v = 0; v < g.vertexCount(); ++v)
    out.nearest[v] = std::isinf(nearestSquared[v]) ? 0 : std::sqrt(nearestSquared[v]);
  return out;
}

bool EdgeOrder::operator()(std::uint32_t a, std::uint32_t b) const {
  const double la = lengths_.squared[a], lb = lengths_.squared[b];
  if (la != lb) return la < lb;
  const auto ea = canonicalEnds(g_, a), eb = canonicalEnds(g_, b);
  if (pointLess(*ea.first, *eb.first)) return true;
  if (pointLess(*eb.first, *ea.first)) return false;
  return pointLess(*ea.second, *eb.second);
}

void EdgeSet::add(const DelaunayGraph& g, std::uint32_t edge) {
  if (contains[edge]) return;
  contains[edge] = 1;
  ++degree[g.edges[edge].first];
  ++degree[g.edges[edge].second];
}

void EdgeSet::remove(const DelaunayGraph& g, std::uint32_t edge) {
  if (!contains[edge]) return;
  contains[edge] = 0;
  --degree[g.edges[edge].first];
  --degree[g.edges[edge].second];
}

std::vector<Edge> EdgeSet::edges(const DelaunayGraph& g) const {
  std::vector<Edge> out;
  for (std::size_t e = 0; e < contains.size(); ++e) {
    if (contains[e]) out.push_back(g.edges[e]);
  }
  return out;
}

EdgeSet sigDelaunayEdges(const DelaunayGraph& g, const Lengths& lengths) {
  EdgeSet graph(g);
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    const auto [p, q] = g.edges[e];
    // Squared comparison, no square root of |pq|; the sum of radii is symmetric in p, q.
    const double reach = (lengths.nearest[p] + lengths.nearest[q]) * (1 + kTouchTolerance);
    if (lengths.squared[e] <= reach * reach) graph.add(g, e);
  }
  return graph;
}

void eliminateLeaves(const DelaunayGraph& g, const Lengths& lengths, double rho, EdgeSet& graph) {
  // Degrees only grow here, so a vertex that is not a leaf now never becomes one: the
  // candidates are the unused edges at current leaves. Scanned shortest first, an edge
  // reached while one of its ends is still a leaf is that leaf's shortest unused edge.
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    if (graph.contains[e]) continue;
    if (graph.degree[g.edges[e].first] < 2 || graph.degree[g.edges[e].second] < 2)
      candidates.push_back(e);
  }
  std::sort(candidates.begin(), candidates.end(), EdgeOrder(g, lengths));
  const bool openEnds = !std::isinf(rho);
  std::vector<char> openEnd(openEnds ? g.vertexCount() : 0, 0);
  // Whether leaf v takes edge e = vw.
  auto takes = [&](std::uint32_t v, std::uint32_t w, std::uint32_t e) {
    if (graph.degree[v] >= 2) return false;
    if (!openEnds) return true;
    if (openEnd[v] || foldsBack(g, graph, v, w)) return false;
    const double reach = rho * (lengths.nearest[v] + lengths.nearest[w]);
    if (lengths.squared[e] <= reach * reach) return true;
    openEnd[v] = 1;  // its nearest way on is too far: v ends a curve
    return false;
  };
  for (const std::uint32_t e : candidates) {
    const auto [a, b] = g.edges[e];
    const bool forA = takes(a, b, e), forB = takes(b, a, e);
    if (forA || forB) graph.add(g, e);
  }
}

void reduceDegrees(const DelaunayGraph& g, const Lengths& lengths, EdgeSet& graph) {
  // Degrees only shrink here, so the candidates are the edges with both ends above 2 now.
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    if (graph.contains[e] && graph.degree[g.edges[e].first] > 2 &&
        graph.degree[g.edges[e].second] > 2)
      candidates.push_back(e);
  }
  const EdgeOrder shorter(g, lengths);
  std::sort(candidates.begin(), candidates.end(),
            [&](std::uint32_t a, std::uint32_t b) { return shorter(b, a); });
  for (const std::uint32_t e : candidates) {
    if (graph.degree[g.edges[e].first] > 2 && graph.degree[g.edges[e].second] > 2)
      graph.remove(g, e);
  }
}

std::vector<std::uint32_t> openCappedEnds(const DelaunayGraph& g, const Lengths& lengths,
                                          EdgeSet& graph) {
  const EdgeOrder shorter(g, lengths);
  // A removal makes one vertex of degree 3 and one of degree 2 lower, so the result
  // depends on the order the vertices are visited in: by coordinates (lexicographic), which
  // neither the caller's order nor the vertex numbering changes. Degrees only drop and only from 3
  // and 2, so the vertices of degree 3 now are the only ones that can be visited with degree 3.
  std::vector<std::uint32_t> threes;
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
    if (graph.degree[v] == 3) threes.push_back(v);
  }
  sortByPosition(g.points, threes);
  std::vector<std::uint32_t> removed;
  for (const std::uint32_t v : threes) {
    if (graph.degree[v] != 3) continue;
    std::array<std::uint32_t, 3> next{}, via{};  // graph neighbours of v and the edges to them
    int count = 0;
    for (std::uint32_t k = g.adjOffset[v]; k < g.adjOffset[v + 1]; ++k) {
      if (graph.contains[g.adjEdge[k]]) next[count] = g.adj[k], via[count++] = g.adjEdge[k];
    }
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const std::uint32_t u = next[i], w = next[j];
      if (graph.degree[u] != 2 || graph.degree[w] != 2 || !linked(g, graph, u, w)) continue;
      const std::uint32_t cut = shorter(via[i], via[j]) ? via[j] : via[i];
      graph.remove(g, cut);
      removed.push_back(cut);
      break;  // v has degree 2 now
    }
  }
  // A piece of three samples, each of degree 2, is a triangle: three corners, or three
  // consecutive samples of a curve (what is left of a curve drawn with a few clicks) with
  // the chord between the outer two. Where the angle at one sample is 120 degrees or more
  // (the path through it turns by at most 60, as a curve sampled at epsilon < 1/2 does),
  // its opposite side is that chord, and it goes. A triangle has at most one such angle,
  // so the order of the visits does not matter.
  for (std::uint32_t u = 0; u < g.vertexCount(); ++u) {
    if (graph.degree[u] != 2) continue;
    std::array<std::uint32_t, 2> side{}, via{};
    int count = 0;
    for (std::uint32_t k = g.adjOffset[u]; k < g.adjOffset[u + 1] && count < 2; ++k) {
      if (graph.contains[g.adjEdge[k]]) side[count] = g.adj[k], via[count++] = g.adjEdge[k];
    }
    const std::uint32_t v = side[0], w = side[1];
    if (graph.degree[v] != 2 || graph.degree[w] != 2 || !linked(g, graph, v, w)) continue;
    const Point &o = g.points[u], &p = g.points[v], &q = g.points[w];
    const double ax = p.x - o.x, ay = p.y - o.y, bx = q.x - o.x, by = q.y - o.y;
    const double dot = ax * bx + ay * by;
    if (dot >= 0 || dot * dot < 0.25 * (ax * ax + ay * ay) * (bx * bx + by * by)) continue;
    for (std::uint32_t k = g.adjOffset[v]; k < g.adjOffset[v + 1]; ++k) {
      if (g.adj[k] == w && graph.contains[g.adjEdge[k]]) {
        graph.remove(g, g.adjEdge[k]);
        removed.push_back(g.adjEdge[k]);
        break;
      }
    }
  }
  return removed;
}

EdgeSet initialGraph(const DelaunayGraph& g, const Lengths& lengths, double rho,
                     StageRecorder* stages) {
  if (stages) {
    std::vector<Circle> spheres(g.vertexCount());
    for (std::uint32_t v = 0; v < g.vertexCount(); ++v)
      spheres[v] = {g.points[v], lengths.nearest[v]};
    stages->record("spheres",
                   "Spheres of influence: around each point, the circle through its nearest "
                   "neighbour",
                   {}, std::move(spheres));
  }
  EdgeSet graph = sigDelaunayEdges(g, lengths);
  if (stages) {
    stages->record("sig", "SIG ∩ Delaunay: the Delaunay edges whose two spheres of influence touch",
                   graph.edges(g));
  }
  eliminateLeaves(g, lengths, rho, graph);
  if (stages) {
    stages->record("leaves",
                   std::isinf(rho)
                       ? "Leaf elimination: a point with fewer than two edges takes its shortest "
                         "missing Delaunay edge"
                       : "Leaf elimination: a curve end takes its shortest Delaunay edge only "
                         "where the spheres scaled by ρ = " +
                             formatNumber(rho) + " still touch; the others stay open ends",
                   graph.edges(g));
  }
  reduceDegrees(g, lengths, graph);
  if (stages) {
    stages->record("degrees",
                   "Degree reduction: the longest edges go while both their points have more "
                   "than two",
                   graph.edges(g));
  }
  if (!std::isinf(rho)) {
    openCappedEnds(g, lengths, graph);
    if (stages) {
      stages->record("caps", "Open ends: the chord that cuts off a curve's last point is removed",
                     graph.edges(g));
    }
  }
  return graph;
}

}  // namespace sig

}  // namespace recurve
