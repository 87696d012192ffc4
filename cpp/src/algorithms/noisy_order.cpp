#include "algorithms/noisy_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <boost/pending/disjoint_sets.hpp>

#include "algorithms/sig/sig_graph.hpp"
#include "recurve/polylines.hpp"

namespace recurve::noisy {
namespace {

// Turns smaller than this (about 6 degrees) bend neither way: straight runs have turns of
// rounding size whose signs mean nothing. Compared through its tangent, with products and
// sums only, so the native and the wasm build decide every turn alike (their atan2 differ
// in the last bit).
constexpr double kTanVisibleTurn = 0.10033467208545055;  // tan(0.1)
// Turns looked at behind a leaf.
constexpr std::size_t kChainWindow = 8;
// The smallest loop of clusters a coarse curve may have.
constexpr std::size_t kMinCoarseLoop = 6;
// 2-opt reversals span at most this many samples along the ordering.
constexpr std::size_t kReversalWindow = 8;

// The turn at b on the way a -> b -> c: +1 left, -1 right, 0 when it bends less than
// kTanVisibleTurn's angle.
int visibleTurn(const Point& a, const Point& b, const Point& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  const double cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
  if (dot > 0 && std::abs(cross) <= kTanVisibleTurn * dot) return 0;
  if (cross == 0) return 0;  // straight back: no side to bend to
  return cross > 0 ? 1 : -1;
}

double distance(const Point& a, const Point& b) { return std::sqrt(squaredDistance(a, b)); }

// Greedy clusters of the given radius: seeds in lexicographic order (so the clusters do
// not depend on input order), each taking the unassigned samples within the radius that
// a walk over Delaunay edges reaches. Returns each vertex's cluster and the centroids.
std::pair<std::vector<std::uint32_t>, std::vector<Point>> cluster(const DelaunayGraph& g,
                                                                  double radius) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t v = 0; v < n; ++v) order[v] = v;
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return pointLess(g.points[a], g.points[b]); });
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> of(n, none), stack;
  std::vector<Point> centroids;
  const double reach = radius * radius;
  std::vector<Point> members;
  for (const std::uint32_t seed : order) {
    if (of[seed] != none) continue;
    const auto c = static_cast<std::uint32_t>(centroids.size());
    members.clear();
    stack.assign(1, seed);
    of[seed] = c;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      members.push_back(g.points[v]);
      for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i) {
        const std::uint32_t w = g.adj[i];
        if (of[w] == none && squaredDistance(g.points[w], g.points[seed]) <= reach) {
          of[w] = c;
          stack.push_back(w);
        }
      }
    }
    // Summed in a fixed order, so the centroid is the same to the last bit whatever the
    // vertex numbering (which follows the input order).
    std::sort(members.begin(), members.end(), pointLess);
    double sx = 0, sy = 0;
    for (const Point& p : members) sx += p.x, sy += p.y;
    const double count = static_cast<double>(members.size());
    centroids.push_back({sx / count, sy / count});
  }
  return {std::move(of), std::move(centroids)};
}

// Where along `line` (arc length from its first centroid) the sample p projects, taking
// the nearer of the two segments beside centroid i.
double positionAlong(const Polyline& line, const std::vector<double>& arc,
                     const std::vector<Point>& centroids, std::size_t i, const Point& p) {
  const std::size_t m = line.indices.size();
  double best = std::numeric_limits<double>::infinity(), position = arc[i];
  for (const std::size_t j : {i + m - 1, i}) {  // the segment ending at i, then starting
    const std::size_t from = j % m;
    if (!line.closed && (j == i + m - 1 ? i == 0 : i + 1 == m)) continue;
    const Point &a = centroids[line.indices[from]], &b = centroids[line.indices[(from + 1) % m]];
    const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
    const double s =
        length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0;
    const double d = squaredDistance({a.x + s * dx, a.y + s * dy}, p);
    if (d < best) best = d, position = arc[from] + s * (arc[from + 1] - arc[from]);
  }
  return position;
}

// Shortens the path through `order` by reversing stretches of at most kReversalWindow
// samples (2-opt), which undoes most of the swaps that tangential noise makes in an
// ordering by projection.
void untangle(const DelaunayGraph& g, std::vector<std::uint32_t>& order) {
  const std::size_t m = order.size();
  auto d = [&](std::size_t i, std::size_t j) {
    return distance(g.points[order[i]], g.points[order[j]]);
  };
  for (int pass = 0; pass < 50; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 2 < m; ++i) {
      for (std::size_t j = i + 2; j + 1 < m && j < i + kReversalWindow; ++j) {
        const double before = d(i, i + 1) + d(j, j + 1);
        if (d(i, j) + d(i + 1, j + 1) < before * (1 - 1e-12)) {
          std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i + 1),
                       order.begin() + static_cast<std::ptrdiff_t>(j + 1));
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
}

// The clean rule joins a coarse end on only where the centroids' spheres of influence
// touch, but a centroid stands for a cluster of radius r: the greedy clusters leave
// slivers beside full ones, whose centroids are close to a neighbour and so get a small
// sphere, while the next cluster along the curve starts where the last one ends, at most
// 2r on. So two coarse ends within 2r of each other, joined by a Delaunay edge that does
// not fold back on either end's edge (an angle over 90 degrees at both), are consecutive
// clusters, and are joined, shortest first: ends of different pieces, or the two ends of
// one piece long enough to be a loop (kMinCoarseLoop), which closes it.
void joinAdjacentClusters(const DelaunayGraph& coarse, double radius, std::vector<Edge>& curve) {
  const auto n = static_cast<std::uint32_t>(coarse.vertexCount());
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> degree(n, 0), other(n, none), rank(n), parent(n);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> pieces(rank.data(), parent.data());
  for (std::uint32_t v = 0; v < n; ++v) pieces.make_set(v);
  auto find = [&](std::uint32_t v) { return pieces.find_set(v); };
  std::vector<std::uint32_t> size(n, 1);  // by root
  auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    pieces.link(a, b);
    size[find(a)] = size[a] + size[b];
  };
  for (const auto& [a, b] : curve) {
    ++degree[a], ++degree[b];
    other[a] = b, other[b] = a;  // kept for ends, whose only edge it is
    unite(a, b);
  }
  auto joinable = [&](std::uint32_t a, std::uint32_t b) {
    return degree[a] == 1 && degree[b] == 1 &&
           (find(a) != find(b) || size[find(a)] >= kMinCoarseLoop);
  };
  auto foldsBack = [&](std::uint32_t v, std::uint32_t w) {
    const Point &p = coarse.points[v], &q = coarse.points[other[v]], &r = coarse.points[w];
    return (q.x - p.x) * (r.x - p.x) + (q.y - p.y) * (r.y - p.y) >= 0;
  };
  std::vector<std::pair<double, Edge>> candidates;
  const double reach = 4 * radius * radius;
  for (const auto& [a, b] : coarse.edges) {
    if (!joinable(a, b)) continue;
    const double d = squaredDistance(coarse.points[a], coarse.points[b]);
    if (d <= reach && !foldsBack(a, b) && !foldsBack(b, a)) candidates.push_back({d, {a, b}});
  }
  // Shortest first, equal lengths by their ends' ids (centroid ids follow the clusters'
  // lexicographic seeds, not the input order).
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [d, e] : candidates) {
    const auto [a, b] = e;
    if (!joinable(a, b)) continue;
    ++degree[a], ++degree[b];
    unite(a, b);
    curve.push_back(e);
  }
}

}  // namespace

std::vector<double> zigzagAtLeaves(const DelaunayGraph& g, const std::vector<Edge>& edges) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> out(g.vertexCount(), 0);
  std::vector<std::uint32_t> degree(g.vertexCount(), 0);
  for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v)
    if (degree[v] == 0) out[v] = inf;
  std::vector<int> turns;
  for (const Polyline& line : extractPolylines(g.vertexCount(), edges)) {
    if (line.closed) continue;
    const auto& ids = line.indices;
    for (const bool fromFront : {true, false}) {
      const std::uint32_t leaf = fromFront ? ids.front() : ids.back();
      if (degree[leaf] != 1) continue;
      const std::size_t m = std::min(ids.size(), kChainWindow);
      if (m < 4) {
        out[leaf] = inf;
        continue;
      }
      auto at = [&](std::size_t k) { return g.points[ids[fromFront ? k : ids.size() - 1 - k]]; };
      turns.clear();
      for (std::size_t k = 1; k + 1 < m; ++k)
        turns.push_back(visibleTurn(at(k - 1), at(k), at(k + 1)));
      std::size_t flips = 0;
      for (std::size_t k = 1; k < turns.size(); ++k)
        if (turns[k] != 0 && turns[k - 1] != 0 && turns[k] != turns[k - 1]) ++flips;
      out[leaf] = static_cast<double>(flips) / static_cast<double>(turns.size() - 1);
    }
  }
  return out;
}

std::optional<CoarseCurve> orderAlongCoarseCurve(const DelaunayGraph& g, double radius) {
  auto [clusterOf, centroids] = cluster(g, radius);
  if (centroids.size() < 3) return std::nullopt;
  const DelaunayGraph coarse = triangulate(centroids, false, VertexOrder::input);
  if (coarse.vertexCount() != centroids.size() || coarse.dimension < 2) return std::nullopt;
  // The centroids average the noise out, so the clean rule applies: SIG edges, degree
  // reduction, and no joining of ends beyond touching spheres of influence, except where
  // the clusters themselves are adjacent.
  std::vector<Edge> curve = sig::initialGraph(coarse, sig::measure(coarse), 1.0).edges(coarse);
  joinAdjacentClusters(coarse, radius, curve);
  // Sorted, the coarse polylines start and run the same way whatever order CGAL stored the
  // triangulation in (which differs between standard libraries): the samples' positions,
  // and so their order, are measured from those starts.
  std::sort(curve.begin(), curve.end());
  std::vector<std::uint32_t> degree(coarse.vertexCount(), 0);
  for (const auto& [a, b] : curve) ++degree[a], ++degree[b];
  if (std::any_of(degree.begin(), degree.end(), [](std::uint32_t d) { return d != 1 && d != 2; }))
    return std::nullopt;
  const std::vector<double> zigzag = zigzagAtLeaves(coarse, curve);
  for (std::uint32_t v = 0; v < coarse.vertexCount(); ++v)
    if (degree[v] == 1 && zigzag[v] > kZigzag) return std::nullopt;
  const std::vector<Polyline> lines = extractPolylines(coarse.vertexCount(), curve);
  for (const Polyline& line : lines)
    if (line.closed && line.indices.size() < kMinCoarseLoop) return std::nullopt;

  // Arc length along each coarse polyline, and where each centroid sits on which.
  std::vector<std::uint32_t> lineOf(coarse.vertexCount()), at(coarse.vertexCount());
  std::vector<std::vector<double>> arc(lines.size());
  for (std::uint32_t l = 0; l < lines.size(); ++l) {
    const auto& ids = lines[l].indices;
    arc[l].assign(ids.size() + 1, 0);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      lineOf[ids[i]] = l, at[ids[i]] = static_cast<std::uint32_t>(i);
      arc[l][i + 1] = arc[l][i] + distance(centroids[ids[i]], centroids[ids[(i + 1) % ids.size()]]);
    }
  }
  std::vector<std::vector<std::pair<double, std::uint32_t>>> along(lines.size());
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
    const std::uint32_t c = clusterOf[v], l = lineOf[c];
    along[l].emplace_back(positionAlong(lines[l], arc[l], centroids, at[c], g.points[v]), v);
  }

  CoarseCurve out;
  out.radius = radius;
  std::vector<std::uint32_t> order;
  for (std::uint32_t l = 0; l < lines.size(); ++l) {
    auto& samples = along[l];
    std::sort(samples.begin(), samples.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      return pointLess(g.points[a.second], g.points[b.second]);
    });
    order.clear();
    for (const auto& sample : samples) order.push_back(sample.second);
    untangle(g, order);
    auto join = [&](std::uint32_t a, std::uint32_t b) {
      out.edges.emplace_back(std::min(a, b), std::max(a, b));
    };
    for (std::size_t i = 0; i + 1 < order.size(); ++i) join(order[i], order[i + 1]);
    if (lines[l].closed && order.size() > 2) join(order.front(), order.back());
  }
  out.centroids = std::move(centroids);
  out.curve = curve;
  return out;
}

std::optional<CoarseCurve> orderNoisySamples(const DelaunayGraph& g) {
  if (g.vertexCount() < 3 || g.dimension < 2) return std::nullopt;
  const sig::Lengths lengths = sig::measure(g);
  std::vector<double> nearest = lengths.nearest;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  const double spacing = nearest[nearest.size() / 2];
  if (!(spacing > 0)) return std::nullopt;
  for (double factor = 1.5; factor <= 64; factor *= 1.5) {
    if (auto found = orderAlongCoarseCurve(g, factor * spacing)) return found;
  }
  return std::nullopt;
}

}  // namespace recurve::noisy
