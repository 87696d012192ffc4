// The local algorithms (cncur, nn-crust): each vertex keeps at most two of its own
// Delaunay edges, chosen from its neighbours alone, and the output is the union of what
// the vertices keep. The per-vertex rule is written once here and used by both the batch
// run over a DelaunayGraph (runLocal) and the incremental Session, which re-decides only
// the vertices whose Delaunay neighbourhood an edit changed.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <variant>

#include "algorithms/algorithm.hpp"

namespace recurve {

const Algorithm& cncurAlgorithm();
const Algorithm& nnCrustAlgorithm();

namespace local {

// What one vertex keeps: up to two neighbours, named by the payload the caller attached
// to each (an edge id in runLocal, a site in the Session).
struct Kept {
  std::uint32_t payload[2] = {0, 0};
  int count = 0;
};

// A rule's keep(v, forEachNeighbour) decides for the vertex at v. forEachNeighbour(visit)
// must call visit(const Point& w, std::uint32_t key, std::uint32_t payload) once for every
// Delaunay neighbour w of v; it may be called more than once. `key` breaks distance ties
// so the result does not depend on CGAL's storage order: in reconstruct() it is the
// caller index of the neighbour's first occurrence (its inputIndex, whatever the vertex
// numbering), and the Session passes the neighbour's smallest point id, which orders the
// same way.

// CNCUR: the two shortest edges; with delta set, the second only when it is shorter than
// delta times the first (open curve ends).
class CncurRule {
 public:
  explicit CncurRule(const Params& params)
      : open_(hasParam(params, "delta")), delta_(paramOr(params, "delta", 0)) {}

  template <class ForEachNeighbour>
  Kept keep(const Point& v, ForEachNeighbour&& forEachNeighbour) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    double d1 = inf, d2 = inf;
    std::uint32_t key1 = 0, key2 = 0, payload1 = 0, payload2 = 0;
    bool has1 = false, has2 = false;
    forEachNeighbour([&](const Point& w, std::uint32_t key, std::uint32_t payload) {
      const double d = squaredDistance(v, w);
      if (!has1 || d < d1 || (d == d1 && key < key1)) {
        d2 = d1, key2 = key1, payload2 = payload1, has2 = has1;
        d1 = d, key1 = key, payload1 = payload, has1 = true;
      } else if (!has2 || d < d2 || (d == d2 && key < key2)) {
        d2 = d, key2 = key, payload2 = payload, has2 = true;
      }
    });
    Kept out;
    if (!has1) return out;
    out.payload[out.count++] = payload1;
    if (!has2) return out;
    if (open_ && std::sqrt(d2) >= delta_ * std::sqrt(d1)) return out;
    out.payload[out.count++] = payload2;
    return out;
  }

 private:
  bool open_;
  double delta_;
};

// NN-crust: the nearest neighbour q, and the nearest neighbour r with angle qvr of at
// least 90 degrees (the "half neighbour"), when there is one.
class NnCrustRule {
 public:
  explicit NnCrustRule(const Params&) {}

  template <class ForEachNeighbour>
  Kept keep(const Point& v, ForEachNeighbour&& forEachNeighbour) const {
    Kept out;
    double nearest = 0;
    std::uint32_t nearestKey = 0, nearestPayload = 0;
    Point q;
    bool any = false;
    forEachNeighbour([&](const Point& w, std::uint32_t key, std::uint32_t payload) {
      const double d = squaredDistance(v, w);
      if (!any || d < nearest || (d == nearest && key < nearestKey)) {
        nearest = d, nearestKey = key, nearestPayload = payload, q = w, any = true;
      }
    });
    if (!any) return out;
    out.payload[out.count++] = nearestPayload;
    double half = 0;
    std::uint32_t halfKey = 0, halfPayload = 0;
    bool found = false;
    forEachNeighbour([&](const Point& r, std::uint32_t key, std::uint32_t payload) {
      if ((q.x - v.x) * (r.x - v.x) + (q.y - v.y) * (r.y - v.y) > 0) return;
      const double d = squaredDistance(v, r);
      if (!found || d < half || (d == half && key < halfKey)) {
        half = d, halfKey = key, halfPayload = payload, found = true;
      }
    });
    if (found) out.payload[out.count++] = halfPayload;
    return out;
  }
};

// The batch algorithm: every vertex decides once; an edge is kept if either end keeps it.
template <class Rule>
AlgorithmOutput runLocal(const DelaunayGraph& g, const Rule& rule) {
  std::vector<char> kept(g.edges.size(), 0);
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
    const Kept k = rule.keep(g.points[v], [&](auto&& visit) {
      for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i)
        visit(g.points[g.adj[i]], g.inputIndex[g.adj[i]], g.adjEdge[i]);
    });
    for (int i = 0; i < k.count; ++i) kept[k.payload[i]] = 1;
  }
  AlgorithmOutput out;
  for (std::size_t id = 0; id < g.edges.size(); ++id) {
    if (kept[id]) out.edges.push_back(g.edges[id]);
  }
  return out;
}

using AnyRule = std::variant<CncurRule, NnCrustRule>;

// The rule of options.algorithm, or nothing when that algorithm is not local (its output
// is not a union of per-vertex choices, so an edit may change it anywhere).
inline std::optional<AnyRule> localRule(const Options& options) {
  if (options.algorithm == cncurAlgorithm().info.id) return AnyRule(CncurRule(options.params));
  if (options.algorithm == nnCrustAlgorithm().info.id) return AnyRule(NnCrustRule(options.params));
  return std::nullopt;
}

}  // namespace local
}  // namespace recurve
