// The local algorithms (cncur, nn-crust, ...): each vertex keeps at most two of its own
// Delaunay edges, chosen from its neighbours alone, and the output is the union of what
// the vertices keep. An algorithm writes its per-vertex rule once, in its own file; the
// batch run over a DelaunayGraph (runLocal) and the incremental Session, which re-decides
// only the vertices whose Delaunay neighbourhood an edit changed, both use it. The
// registry entry carries the rule (Algorithm::localRule), so nothing here names an
// algorithm.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/algorithm.hpp"

namespace recurve {
namespace local {

// What one vertex keeps: up to two neighbours, named by the payload the caller attached
// to each (an edge id in runLocal, a site in the Session).
struct Kept {
  std::uint32_t payload[2] = {0, 0};
  int count = 0;
};

// A rule class R has a constructor R(const Params&) and a member
//   template <class ForEachNeighbour> Kept keep(const Point& v, ForEachNeighbour&&) const
// that decides for the vertex at v. forEachNeighbour(visit) must call
// visit(const Point& w, std::uint32_t payload) once for every Delaunay neighbour w of v;
// it may be called more than once. Distance ties between neighbours are broken by
// pointLess on their coordinates, never by an index, so the result depends neither on the
// caller's order nor on CGAL's storage order.

// One Delaunay neighbour as the Session gathers it.
struct Neighbour {
  Point point;
  std::uint32_t payload;
};

// A rule behind one virtual call, for the Session: it gathers a vertex's neighbours once
// and hands them over, so the rule's own code stays a template inlined in the batch run.
class Rule {
 public:
  virtual ~Rule() = default;
  virtual Kept keep(const Point& v, const std::vector<Neighbour>& neighbours) const = 0;
};

template <class R>
class RuleOf final : public Rule {
 public:
  explicit RuleOf(const Params& params) : rule_(params) {}
  Kept keep(const Point& v, const std::vector<Neighbour>& neighbours) const override {
    return rule_.keep(v, [&](auto&& visit) {
      for (const Neighbour& n : neighbours) visit(n.point, n.payload);
    });
  }

 private:
  R rule_;
};

// The factory a local algorithm puts in its registry entry (Algorithm::localRule).
template <class R>
std::unique_ptr<const Rule> makeRule(const Params& params) {
  return std::make_unique<RuleOf<R>>(params);
}

// The batch algorithm: every vertex decides once; an edge is kept if either end keeps it.
template <class R>
AlgorithmOutput runLocal(const DelaunayGraph& g, const R& rule) {
  std::vector<char> kept(g.edges.size(), 0);
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
    const Kept k = rule.keep(g.points[v], [&](auto&& visit) {
      for (std::uint32_t i = g.adjOffset[v]; i < g.adjOffset[v + 1]; ++i)
        visit(g.points[g.adj[i]], g.adjEdge[i]);
    });
    for (int i = 0; i < k.count; ++i) kept[k.payload[i]] = 1;
  }
  AlgorithmOutput out;
  for (std::size_t id = 0; id < g.edges.size(); ++id) {
    if (kept[id]) out.edges.push_back(g.edges[id]);
  }
  return out;
}

// The batch run function of a local algorithm, for its registry entry (no stages of its
// own: the registry shows the Delaunay edges and the result).
template <class R>
AlgorithmOutput runRule(const DelaunayGraph& g, const Params& params, StageRecorder*) {
  return runLocal(g, R(params));
}

// The rule of options.algorithm, or null when that algorithm is not local (its output is
// not a union of per-vertex choices, so an edit may change it anywhere). Throws as
// checkedAlgorithm does.
inline std::unique_ptr<const Rule> localRule(const Options& options) {
  const Algorithm& algorithm = checkedAlgorithm(options);
  return algorithm.localRule ? algorithm.localRule(options.params) : nullptr;
}

}  // namespace local
}  // namespace recurve
