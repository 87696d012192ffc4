// The steps of the SIG-based reconstructions (sigdt and sig-connect2d), each a separate
// function so tests can check them one at a time and the app can show them in turn.
//
//   sigdt:         sigDelaunayEdges -> eliminateLeaves -> reduceDegrees -> openCappedEnds
//   sig-connect2d: the same initial graph (paper rules) -> connectComponents ->
//                  enclosedTriangles -> closeBoundaries -> fillHoles -> inflate ->
//                  fillHoles -> sculpt
//
// Everything works on vertex and edge ids of one DelaunayGraph. Steps 1 to 3b, which
// sigdt, auto and auto's noisy ordering share, are defined in sig_graph.cpp; the
// sig-connect2d steps after them in sig_connect2d.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "algorithms/sig/region.hpp"
#include "algorithms/stages.hpp"
#include "core/delaunay.hpp"

namespace recurve::sig {

// The rho that turns the open-end rules off: the paper's rules, every end closed.
constexpr double kCloseAllEnds = std::numeric_limits<double>::infinity();

// Relative slack of the SIG test. Spheres within one part in 1e9 of tangency count as
// touching, so evenly spaced samples (exactly tangent on paper) are in the SIG whichever
// way their coordinates happened to round.
constexpr double kTouchTolerance = 1e-9;

// Squared Delaunay edge lengths and nearest-neighbour distances, computed once.
struct Lengths {
  std::vector<double> squared;  // by Delaunay edge id
  std::vector<double> nearest;  // by vertex id: r_v, the length of v's shortest Delaunay edge
};
Lengths measure(const DelaunayGraph& g);

// A strict total order on Delaunay edge ids: shorter first, equal lengths by the
// endpoints' coordinates, so every step is deterministic and independent of input order.
class EdgeOrder {
 public:
  EdgeOrder(const DelaunayGraph& g, const Lengths& lengths) : g_(g), lengths_(lengths) {}
  bool operator()(std::uint32_t a, std::uint32_t b) const;

 private:
  const DelaunayGraph& g_;
  const Lengths& lengths_;
};

// A subgraph of the Delaunay graph: membership by edge id plus vertex degrees.
struct EdgeSet {
  std::vector<char> contains;         // by Delaunay edge id
  std::vector<std::uint32_t> degree;  // by vertex id

  explicit EdgeSet(const DelaunayGraph& g)
      : contains(g.edges.size(), 0), degree(g.vertexCount(), 0) {}
  void add(const DelaunayGraph& g, std::uint32_t edge);
  void remove(const DelaunayGraph& g, std::uint32_t edge);
  std::vector<Edge> edges(const DelaunayGraph& g) const;  // in edge id order
};

// Step 1: the Delaunay edges pq with |pq| <= r_p + r_q (closed spheres of influence touch).
EdgeSet sigDelaunayEdges(const DelaunayGraph& g, const Lengths& lengths);

// Step 2: while a vertex has degree < 2, add its shortest Delaunay edge not in the graph.
// Done as one scan of the candidate edges in EdgeOrder, which gives each leaf its shortest
// edge without depending on the order the leaves are visited.
//
// Open ends (finite rho). The paper's rule gives every leaf an edge, so the two ends of an
// open curve always get joined to something: on 27 open test arcs (circular arcs, sine,
// parabola, spiral, jittered, 10-300 points, 3 shuffles each) the paper's rules
// reconstructed none exactly. So with a finite rho a leaf v skips unused edges that fold
// back onto its one edge (angle under 90 degrees, the chord to a neighbour's neighbour at
// a curve end), and takes its shortest other edge vw only if |vw| <= rho * (r_v + r_w),
// i.e. when the spheres of influence scaled by rho still touch; otherwise v stays an end.
// Measured together with openCappedEnds (open arcs exact / unevenly sampled and polygonal
// closed curves exact, of 27 / 34): rho = 10: 22 / 34, rho = 4: 24 / 34, rho = 3: 24 / 32,
// rho = 2.5: 25 / 28; the paper's rules: 0 / 34. On `recurve dataset` (clean / noisy cases
// exact, of 108 / 48): rho = 10: 88 / 24, 4: 96 / 24, 3: 97 / 24, 2: 100 / 24, 1 (no leaf
// elimination): 105 / 15; the paper's rules: 61 / 17. sigdt's default is 4. Its failures
// on the arcs are ends within 8 spacings of each other (a 3/4 circle of 10 or 20 points)
// and a coarse spiral whose turns are 1.8 spacings apart, which are ambiguous; smaller
// rho opens those but also opens randomly spaced closed curves at their widest gaps.
// kCloseAllEnds gives the paper's rule exactly; sig-connect2d uses it.
void eliminateLeaves(const DelaunayGraph& g, const Lengths& lengths, double rho, EdgeSet& graph);

// Step 3: remove edges longest first (reverse EdgeOrder) while both ends have degree > 2,
// so no removal creates a new leaf.
void reduceDegrees(const DelaunayGraph& g, const Lengths& lengths, EdgeSet& graph);

// Step 3b, open ends only: near the end of an evenly sampled open curve the SIG keeps the
// chord p0p2 as well as p0p1 and p1p2, and degree reduction may not cut it (p0 would become
// a leaf). Such a cap is a graph triangle v, u, w where u and w have no other edges and v
// has one more: its longer side at v is removed, leaving the path v, u, w. Returns the
// removed edges.
std::vector<std::uint32_t> openCappedEnds(const DelaunayGraph& g, const Lengths& lengths,
                                          EdgeSet& graph);

// Steps 1-3 (and 3b when rho is finite). With `stages`, records the spheres of influence
// and the graph after each step.
EdgeSet initialGraph(const DelaunayGraph& g, const Lengths& lengths, double rho,
                     StageRecorder* stages = nullptr);

// Step 4a: Kruskal over the Delaunay edges joining different components, shortest first,
// with a disjoint set, until the graph is one component. Returns the edges added.
std::vector<std::uint32_t> connectComponents(const DelaunayGraph& g, const Lengths& lengths,
                                             EdgeSet& graph);

// Step 5 (also used before 4b): triangles inside the graph, i.e. not reachable from
// outside the convex hull without crossing a graph edge. By triangle id (needs triangles).
std::vector<char> enclosedTriangles(const DelaunayGraph& g, const EdgeSet& graph);

// Step 4b, boundary closing. Fills `inside` with the triangles the graph encloses
// afterwards (before fillHoles).
// The region is everything the graph fences off from the outside, so closed loops (nested
// ones included) already bound triangles and cannot leave holes. What is left are
// dangling edges: graph edges with no inside triangle on either side (paths and trees in
// the outside face: open curve pieces, spurs, the Kruskal bridges). Shortest first, each
// gets the adjacent triangle with the shorter detour |ac| + |bc| (ties: the lesser apex
// point), unless a triangle beside it was closed already; that triangle goes inside and
// its sides join the graph. Then every vertex touches the region and, the graph being
// connected, the region is connected through shared vertices, which inflation turns into
// shared sides. Every graph edge now has an inside triangle on one side, so the pockets
// the new sides fence off are exactly the region's holes (fillHoles adds them). Returns
// the triangles it closed.
std::vector<std::uint32_t> closeBoundaries(const DelaunayGraph& g, EdgeSet& graph,
                                           std::vector<char>& inside);

// Step 6: add exterior triangles at vertices of boundary degree > 2, cheapest boundary
// growth first, until every vertex conforms. Returns the number of triangles added. With
// `stages`, records a few snapshots of the region's boundary on the way (LoopSnapshots).
std::size_t inflate(const DelaunayGraph& g, Region& region, StageRecorder* stages = nullptr);

// Adds exterior pockets not connected to the outside of the hull. Returns triangles added.
std::size_t fillHoles(Region& region);

// Step 7: remove triangles that expose interior vertices, cheapest boundary growth first,
// never pinching the boundary or dropping a point: a candidate has exactly one boundary
// side and an interior third corner. When none is left but interior vertices are (every
// boundary triangle is an ear or a separator), the region is re-triangulated by edge
// flips along a triangle path from such a vertex to the boundary, which makes a candidate;
// the output edges may then include non-Delaunay diagonals. Returns interior vertices
// left over (0 unless no flip path could be found). With `stages`, records a few snapshots
// of the boundary on the way, as inflate does.
std::size_t sculpt(Region& region, StageRecorder* stages = nullptr);

}  // namespace recurve::sig
