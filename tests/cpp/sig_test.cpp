// sigdt and sig-connect2d: each step on a tiny hand-made input with its expected output
// written out, then the whole algorithms on curves with ground truth, on inputs that
// exercise the boundary closing, inflation and sculpting, and on the real point sets.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>

#include "algorithms/sig/sig_graph.hpp"
#include "core/delaunay.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::chainEdges;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Result run(const std::string& algorithm, const std::vector<Point>& points, Params params = {}) {
  Options o;
  o.algorithm = algorithm;
  o.params = std::move(params);
  return reconstruct(points, o);
}

// The edges of a step's graph over input indices (no duplicates in these inputs).
std::set<Edge> edgeSet(const DelaunayGraph& g, const sig::EdgeSet& graph) {
  const auto edges = graph.edges(g);
  return {edges.begin(), edges.end()};
}

// Puts the Delaunay edges between the listed vertex pairs into a graph.
sig::EdgeSet graphOf(const DelaunayGraph& g, const std::set<Edge>& pairs) {
  sig::EdgeSet graph(g);
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    if (pairs.count(g.edges[e])) graph.add(g, e);
  }
  EXPECT_EQ(graph.edges(g).size(), pairs.size()) << "a listed pair is not a Delaunay edge";
  return graph;
}

using Corners = std::set<std::uint32_t>;

Corners cornersOf(const std::array<std::uint32_t, 3>& t) { return {t[0], t[1], t[2]}; }

std::uint32_t triangleWith(const DelaunayGraph& g, const Corners& corners) {
  for (std::uint32_t t = 0; t < g.triangles.size(); ++t) {
    if (cornersOf(g.triangles[t]) == corners) return t;
  }
  ADD_FAILURE() << "no such Delaunay triangle";
  return 0;
}

std::set<Corners> insideTriangles(const sig::Region& region) {
  std::set<Corners> out;
  for (std::uint32_t t = 0; t < region.triangles().size(); ++t) {
    if (region.inside(t)) out.insert(cornersOf(region.triangles()[t]));
  }
  return out;
}

std::vector<char> insideFlags(const DelaunayGraph& g, const std::set<Corners>& triangles) {
  std::vector<char> inside(g.triangles.size(), 0);
  for (const auto& c : triangles) inside[triangleWith(g, c)] = 1;
  return inside;
}

std::set<Edge> boundaryOf(const sig::Region& region) {
  const auto edges = region.boundary();
  return {edges.begin(), edges.end()};
}

// The closed chain through the listed vertices, as edges.
std::set<Edge> cycle(const std::vector<std::uint32_t>& order) {
  std::set<Edge> out;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t a = order[i], b = order[(i + 1) % order.size()];
    out.insert({std::min(a, b), std::max(a, b)});
  }
  return out;
}

// One closed polygon visiting every distinct input point exactly once, no two of its
// edges crossing or overlapping (CGAL's exact predicates).
void expectSimplePolygonThroughAll(const std::vector<Point>& points, const Result& r) {
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(r.polylines.size(), 1u);
  const Polyline& line = r.polylines[0];
  EXPECT_TRUE(line.closed);
  const std::size_t distinct = points.size() - r.stats.duplicatesMerged;
  EXPECT_EQ(line.indices.size(), distinct);
  EXPECT_EQ(std::set<std::uint32_t>(line.indices.begin(), line.indices.end()).size(),
            line.indices.size());
  EXPECT_EQ(r.edges.size(), distinct);

  auto at = [&](std::uint32_t i) { return Kernel::Point_2(points[i].x, points[i].y); };
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    const auto [a, b] = r.edges[i];
    const Kernel::Segment_2 s(at(a), at(b));
    for (std::size_t j = i + 1; j < r.edges.size(); ++j) {
      const auto [c, d] = r.edges[j];
      const std::set<std::uint32_t> ends{a, b, c, d};
      if (ends.size() == 4) {
        if (CGAL::do_intersect(s, Kernel::Segment_2(at(c), at(d)))) ++crossings;
        continue;
      }
      // Edges sharing an end may only meet there: they overlap when collinear with the
      // other two ends on the same side of the shared one.
      const std::uint32_t shared = (a == c || a == d) ? a : b;
      const std::uint32_t p = shared == a ? b : a, q = (c == shared) ? d : c;
      if (CGAL::collinear(at(p), at(shared), at(q)) &&
          !CGAL::collinear_are_ordered_along_line(at(p), at(shared), at(q)))
        ++crossings;
    }
  }
  EXPECT_EQ(crossings, 0u);
}

// ---------------------------------------------------------------------------------------
// Step 1: SIG edges.

TEST(SigSteps, SpheresThatMissByHalfAPercentDoNotTouch) {
  // Radii 1: the long sides are 0.5% longer than the sum of radii (out), or 0.5% shorter
  // (in). The tolerance for rounding is far smaller than either.
  {
    const DelaunayGraph g = triangulate({{0, 0}, {2.01, 0}, {2.01, 1}, {0, 1}}, false);
    EXPECT_EQ(edgeSet(g, sig::sigDelaunayEdges(g, sig::measure(g))),
              (std::set<Edge>{{1, 2}, {0, 3}}));
  }
  {
    const DelaunayGraph g = triangulate({{0, 0}, {1.99, 0}, {1.99, 1}, {0, 1}}, false);
    EXPECT_EQ(edgeSet(g, sig::sigDelaunayEdges(g, sig::measure(g))),
              (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {0, 3}}));
  }
  // The whole of sigdt (paper rules, so leaves are joined): at tangency the rectangle, just
  // past it the two short sides joined by leaf elimination along the shorter long side.
  EXPECT_EQ(run("sigdt", {{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {{"rho", 1}}).edges,
            (std::vector<Edge>{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  EXPECT_EQ(run("sigdt", {{0, 0}, {2.01, 0}, {2.01, 1}, {0, 1}}, {{"rho", 1}}).edges,
            (std::vector<Edge>{{0, 3}, {1, 2}}));
}

TEST(SigSteps, SigEdgesKeepDelaunayEdgesWhoseSpheresTouch) {
  // Collinear, spacing 1 then a gap of 3 then 0.5: r = 1, 1, 1, 0.5, 0.5. The gap edge
  // 2-3 is longer than 1 + 0.5, the others are within their radii.
  const DelaunayGraph g = triangulate({{0, 0}, {1, 0}, {2, 0}, {5, 0}, {5.5, 0}}, false);
  const sig::EdgeSet sig = sig::sigDelaunayEdges(g, sig::measure(g));
  EXPECT_EQ(edgeSet(g, sig), (std::set<Edge>{{0, 1}, {1, 2}, {3, 4}}));
  EXPECT_EQ(sig.degree, (std::vector<std::uint32_t>{1, 2, 1, 1, 1}));
}

TEST(SigSteps, TangentSpheresCountAsTouchingHoweverTheCoordinatesRound) {
  // A 2 x 1 rectangle: every radius is 1, so the long sides are exactly tangent (|pq| = 2)
  // and the diagonals (sqrt 5) are not in the SIG.
  const std::set<Edge> rectangle{{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  {
    const DelaunayGraph g = triangulate({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, false);
    EXPECT_EQ(edgeSet(g, sig::sigDelaunayEdges(g, sig::measure(g))), rectangle);
  }
  {
    // Decimal coordinates: 0.9 - 0.7 rounds above 2 * (0.2 - 0.1), a tie all the same.
    ASSERT_GT(0.9 - 0.7, (0.2 - 0.1) + (0.2 - 0.1));
    const DelaunayGraph g = triangulate({{0.7, 0.1}, {0.9, 0.1}, {0.9, 0.2}, {0.7, 0.2}}, false);
    EXPECT_EQ(edgeSet(g, sig::sigDelaunayEdges(g, sig::measure(g))), rectangle);
  }
  {
    // A visibly wider rectangle: only the short sides.
    const DelaunayGraph g = triangulate({{0, 0}, {2.1, 0}, {2.1, 1}, {0, 1}}, false);
    EXPECT_EQ(edgeSet(g, sig::sigDelaunayEdges(g, sig::measure(g))),
              (std::set<Edge>{{1, 2}, {0, 3}}));
  }
}

// ---------------------------------------------------------------------------------------
// Step 2: leaf elimination, with the paper's rule and with open ends.

TEST(SigSteps, LeafEliminationGivesEachLeafItsShortestUnusedEdge) {
  // SIG {0-1, 1-2, 3-4}: leaves 0, 2, 3 and 4. Only 2 and 3 have an unused Delaunay edge
  // (2-3, length 3); 0 and 4 are the ends of the line and stay leaves.
  const DelaunayGraph g = triangulate({{0, 0}, {1, 0}, {2, 0}, {5, 0}, {5.5, 0}}, false);
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet graph = sig::sigDelaunayEdges(g, lengths);
  sig::eliminateLeaves(g, lengths, sig::kCloseAllEnds, graph);
  EXPECT_EQ(edgeSet(g, graph), (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {3, 4}}));
}

TEST(SigSteps, WithOpenEndsALeafTakesAnEdgeOnlyWithinRhoTimesTheRadii) {
  // The same gap 2-3: length 3 against r_2 + r_3 = 1.5. rho = 1.5 reaches 2.25 (the gap
  // stays open), rho = 2.5 reaches 3.75 (it is closed).
  const DelaunayGraph g = triangulate({{0, 0}, {1, 0}, {2, 0}, {5, 0}, {5.5, 0}}, false);
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet tight = sig::sigDelaunayEdges(g, lengths);
  sig::eliminateLeaves(g, lengths, 1.5, tight);
  EXPECT_EQ(edgeSet(g, tight), (std::set<Edge>{{0, 1}, {1, 2}, {3, 4}}));
  sig::EdgeSet loose = sig::sigDelaunayEdges(g, lengths);
  sig::eliminateLeaves(g, lengths, 2.5, loose);
  EXPECT_EQ(edgeSet(g, loose), (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {3, 4}}));
}

TEST(SigSteps, WithOpenEndsALeafDoesNotFoldBackOntoItsOwnEdge) {
  // An open chain 3-2-1-0 and a pair 4-5, each end point with a close neighbour:
  //   5 (-2.1,0.4)  4 (-2,0.3)     0 (0,0)  1 (1,0)  2 (1.8,0.6)  3 (1.9,0.75)
  // SIG: 0-1, 1-2, 2-3, 4-5 (r_0 = 1, r_2 = 0.18, r_4 = 0.14: 0-2 and 0-4 are too long).
  // Leaf 0's shortest unused edge, 0-2 (1.90), runs back along 0-1 at an acute angle; its
  // next, 0-4 (2.02), points away and is within 4 * (r_0 + r_4) = 4.57. The other leaves'
  // unused edges all fold back, so with open ends the result is the path 3-2-1-0-4-5.
  const DelaunayGraph g =
      triangulate({{0, 0}, {1, 0}, {1.8, 0.6}, {1.9, 0.75}, {-2, 0.3}, {-2.1, 0.4}}, false);
  const sig::Lengths lengths = sig::measure(g);
  const sig::EdgeSet sig = sig::sigDelaunayEdges(g, lengths);
  ASSERT_EQ(edgeSet(g, sig), (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {4, 5}}));
  {
    // The paper's rule: every leaf takes its shortest unused edge, 0 the folding 0-2.
    sig::EdgeSet graph = sig;
    sig::eliminateLeaves(g, lengths, sig::kCloseAllEnds, graph);
    EXPECT_EQ(edgeSet(g, graph),
              (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {4, 5}, {0, 2}, {0, 4}, {0, 3}, {0, 5}}));
  }
  {
    sig::EdgeSet graph = sig;
    sig::eliminateLeaves(g, lengths, 4.0, graph);
    EXPECT_EQ(edgeSet(g, graph), (std::set<Edge>{{0, 1}, {1, 2}, {2, 3}, {4, 5}, {0, 4}}));
  }
}

// ---------------------------------------------------------------------------------------
// Step 3: degree reduction, and the open-end caps.

TEST(SigSteps, DegreeReductionRemovesLongestEdgesWithoutMakingLeaves) {
  // Unit square 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1) around centre 4, all 8 Delaunay edges.
  // The sides (length 1) go first, in reverse EdgeOrder: 1-2 (both ends degree 3: cut),
  // 2-3 and 0-1 (2 and 1 are down to degree 2: kept), 0-3 (cut). The spokes are shorter
  // and every corner now has degree 2, so the centre keeps degree 4.
  const DelaunayGraph g = triangulate({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}, false);
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet graph(g);
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) graph.add(g, e);
  ASSERT_EQ(g.edges.size(), 8u);
  sig::reduceDegrees(g, lengths, graph);
  EXPECT_EQ(edgeSet(g, graph), (std::set<Edge>{{0, 1}, {2, 3}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}));
}

TEST(SigSteps, OpenCappedEndsTurnsAnEndTriangleIntoAPath) {
  // 1 (0,0) is inside the triangle 0 (-1,0), 2 (1,0.5), 3 (1,-0.4). Graph: 0-1 and the
  // cap 1-2, 2-3, 1-3, where 2 and 3 have no other edge. The longer side at 1 is 1-2
  // (sqrt 1.25 against sqrt 1.16): cutting it leaves the path 0-1-3-2.
  const DelaunayGraph g = triangulate({{-1, 0}, {0, 0}, {1, 0.5}, {1, -0.4}}, false);
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet graph = graphOf(g, {{0, 1}, {1, 2}, {2, 3}, {1, 3}});
  const auto removed = sig::openCappedEnds(g, lengths, graph);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(g.edges[removed[0]], Edge(1, 2));
  EXPECT_EQ(edgeSet(g, graph), (std::set<Edge>{{0, 1}, {1, 3}, {2, 3}}));
  // A vertex with two more edges is not a cap end.
  sig::EdgeSet fuller = graphOf(g, {{0, 1}, {1, 2}, {2, 3}, {1, 3}, {0, 2}});
  EXPECT_TRUE(sig::openCappedEnds(g, lengths, fuller).empty());
}

// ---------------------------------------------------------------------------------------
// Steps 4-5: connect, close, region.

// Two small triangles 3 apart: 0 (0,0), 1 (1,0), 2 (0.5,0.8) and 3 (4,0), 4 (5,0),
// 5 (4.5,1). The bridge 1-3 is the shortest Delaunay edge between them.
const std::vector<Point> kTwoTriangles{{0, 0}, {1, 0}, {0.5, 0.8}, {4, 0}, {5, 0}, {4.5, 1}};

TEST(SigSteps, ConnectComponentsAddsTheShortestJoiningEdges) {
  const DelaunayGraph g = triangulate(kTwoTriangles, true);
  const sig::Lengths lengths = sig::measure(g);
  sig::EdgeSet graph = sig::initialGraph(g, lengths, sig::kCloseAllEnds);
  const std::set<Edge> triangles{{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}};
  ASSERT_EQ(edgeSet(g, graph), triangles);
  const auto added = sig::connectComponents(g, lengths, graph);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(g.edges[added[0]], Edge(1, 3));
  EXPECT_TRUE(sig::connectComponents(g, lengths, graph).empty());  // already connected
}

TEST(SigSteps, EnclosedTrianglesAreThoseFencedOffFromTheOutside) {
  // Square 0..3 around centre 4. The cycle 0-1-2-3-4 encloses the three triangles at
  // sides 0-1, 1-2 and 2-3; the one at side 3-0 is open to the outside.
  const DelaunayGraph g = triangulate({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}, true);
  const sig::EdgeSet graph = graphOf(g, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}});
  const std::vector<char> inside = sig::enclosedTriangles(g, graph);
  std::set<Corners> enclosed;
  for (std::uint32_t t = 0; t < inside.size(); ++t) {
    if (inside[t]) enclosed.insert(cornersOf(g.triangles[t]));
  }
  EXPECT_EQ(enclosed, (std::set<Corners>{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}}));
}

TEST(SigSteps, CloseBoundariesGivesADanglingEdgeItsShorterDetourTriangle) {
  // The two triangles and the bridge 1-3, which lies on the convex hull: its only
  // triangle is 1, 3, 5 (in the quad 1, 3, 5, 2 the Delaunay diagonal is 1-5: 2 is
  // outside the circle through 1, 3, 5) and gets closed by adding 1-5.
  const DelaunayGraph g = triangulate(kTwoTriangles, true);
  sig::EdgeSet graph = graphOf(g, {{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}, {1, 3}});
  std::vector<char> inside;
  const auto closed = sig::closeBoundaries(g, graph, inside);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(cornersOf(g.triangles[closed[0]]), (Corners{1, 3, 5}));
  EXPECT_TRUE(edgeSet(g, graph).count({1, 5}));
  const sig::Region region(g, inside);
  EXPECT_EQ(insideTriangles(region), (std::set<Corners>{{0, 1, 2}, {1, 3, 5}, {3, 4, 5}}));
  EXPECT_EQ(sig::enclosedTriangles(g, graph), inside);
  // A closed loop needs nothing.
  sig::EdgeSet loop = graphOf(g, {{0, 1}, {1, 2}, {0, 2}});
  std::vector<char> loopInside;
  EXPECT_TRUE(sig::closeBoundaries(g, loop, loopInside).empty());
  EXPECT_EQ(loopInside, sig::enclosedTriangles(g, loop));
}

TEST(SigSteps, CloseBoundariesCoversAPathOnceWhereItsTrianglesMeet) {
  // The open path 0-1-2: 0-1 (length 1) comes first and gets its only triangle 0-1-2,
  // which also lies beside 1-2, so 1-2 needs no triangle of its own.
  const DelaunayGraph g = triangulate(kTwoTriangles, true);
  sig::EdgeSet graph = graphOf(g, {{0, 1}, {1, 2}});
  const std::vector<char> before = sig::enclosedTriangles(g, graph);
  EXPECT_EQ(std::count(before.begin(), before.end(), 1), 0);
  std::vector<char> inside;
  const auto closed = sig::closeBoundaries(g, graph, inside);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(cornersOf(g.triangles[closed[0]]), (Corners{0, 1, 2}));
  EXPECT_EQ(edgeSet(g, graph), (std::set<Edge>{{0, 1}, {1, 2}, {0, 2}}));
}

// ---------------------------------------------------------------------------------------
// Steps 6-7: inflate, fill holes, sculpt.

// A fan of six triangles around 0 (0,0): 1 (2,1), 2 (2,-1), 3 (-2,-1), 4 (-2,1),
// 5 (0.3,1.5), 6 (0,-3).
const std::vector<Point> kFan{{0, 0}, {2, 1}, {2, -1}, {-2, -1}, {-2, 1}, {0.3, 1.5}, {0, -3}};

TEST(SigSteps, InflateJoinsTwoTrianglesThatOnlyShareAVertex) {
  // Region 0-1-2 and 0-3-4: vertex 0 has boundary degree 4. The cheapest exterior
  // triangle at 0 is 0-1-5 (cost |05| + |51| - |01| = 1.06, against 1.65 for 0-5-4 and
  // 3.59 for 0-2-6); after it 0-5-4 removes more boundary than it adds. Then 0 conforms.
  const DelaunayGraph g = triangulate(kFan, true);
  ASSERT_EQ(g.triangles.size(), 6u);
  sig::Region region(g, insideFlags(g, {{0, 1, 2}, {0, 3, 4}}));
  EXPECT_EQ(region.boundaryDegree(0), 4u);
  EXPECT_EQ(sig::inflate(g, region), 2u);
  EXPECT_EQ(insideTriangles(region),
            (std::set<Corners>{{0, 1, 2}, {0, 3, 4}, {0, 1, 5}, {0, 4, 5}}));
  EXPECT_EQ(boundaryOf(region), cycle({1, 2, 0, 3, 4, 5}));
}

TEST(SigSteps, FillHolesAddsPocketsCutOffFromTheOutside) {
  // A square around a small inner triangle 4, 5, 6; the region is every triangle but the
  // inner one, which is a hole.
  const DelaunayGraph g =
      triangulate({{-3, -3}, {3, -3}, {3, 3}, {-3, 3}, {0, 1}, {-1, -0.6}, {1, -0.6}}, true);
  std::set<Corners> all;
  for (const auto& t : g.triangles) all.insert(cornersOf(t));
  std::set<Corners> ring = all;
  ASSERT_EQ(ring.erase({4, 5, 6}), 1u);
  sig::Region region(g, insideFlags(g, ring));
  EXPECT_EQ(sig::fillHoles(region), 1u);
  EXPECT_EQ(insideTriangles(region), all);
  EXPECT_EQ(boundaryOf(region), cycle({0, 1, 2, 3}));
  EXPECT_EQ(sig::fillHoles(region), 0u);
}

TEST(SigSteps, SculptOpensTheCheapestTriangleToExposeAnInteriorVertex) {
  // The fan around 0, whole. 0 is interior; opening triangle 0-a-b costs
  // |0a| + |0b| - |ab|: 0-4-5 costs 2.24 + 1.53 - 2.35 = 1.41, the least (0-1-5 1.99,
  // 0-2-6 and 0-3-6 2.41, 0-1-2 and 0-3-4 2.47). Then 0 is on the boundary between 4, 5.
  const DelaunayGraph g = triangulate(kFan, true);
  std::set<Corners> all;
  for (const auto& t : g.triangles) all.insert(cornersOf(t));
  sig::Region region(g, insideFlags(g, all));
  EXPECT_TRUE(region.interior(0));
  EXPECT_EQ(sig::sculpt(region), 0u);
  EXPECT_FALSE(region.interior(0));
  EXPECT_EQ(region.flips(), 0u);
  EXPECT_EQ(boundaryOf(region), cycle({1, 2, 6, 3, 4, 0, 5}));
}

TEST(SigSteps, SculptFlipsWhenEveryBoundaryTriangleIsAnEar) {
  // Centre 0 inside the triangle 1, 3, 5 (circumradius 4); ears 2, 4, 6 stand far out on
  // its sides, so the hexagon 1..6 is triangulated by the three ears and three triangles
  // at 0, and no triangle with a boundary side has 0 as its third corner. Sculpting must
  // flip a side of the inner triangle towards an ear: the search takes the first ear in
  // canonical order (corner 2 has the least x), so side 1-3 becomes 0-2. Of the two new
  // triangles, 0-2-3 is cheaper to open (|23| = 7.89 > |12| = 7.36): 0 lands between 2 and 3.
  const double s = std::sqrt(3.0);
  const std::vector<Point> pts{{0, 0},      {0, 4},      {-7.3, 4.9}, {-2 * s, -2},
                               {0.3, -9.0}, {2 * s, -2}, {7.9, 4.4}};
  const DelaunayGraph g = triangulate(pts, true);
  const std::set<Corners> hexagon{{1, 2, 3}, {3, 4, 5}, {5, 6, 1}, {0, 1, 3}, {0, 3, 5}, {0, 5, 1}};
  sig::Region region(g, insideFlags(g, hexagon));
  ASSERT_TRUE(region.interior(0));
  EXPECT_EQ(sig::sculpt(region), 0u);
  EXPECT_EQ(region.flips(), 1u);
  EXPECT_EQ(boundaryOf(region), cycle({1, 2, 0, 3, 4, 5, 6}));
}

// ---------------------------------------------------------------------------------------
// sigdt.

TEST(Sigdt, ShuffledEllipseAndBlobAreExactlyTheGroundTruth) {
  {
    const auto s = test::shuffle(test::ellipse(200, 2.0, 1.0), 11);
    EXPECT_EQ(test::unshuffle(run("sigdt", s.points).edges, s), chainEdges(200, true));
  }
  {
    const auto s = test::shuffle(test::blob(300), 4);
    const Result r = run("sigdt", s.points);
    EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(300, true));
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_TRUE(r.polylines[0].closed);
  }
}

TEST(Sigdt, OpenArcIsOneOpenPolylineEndingAtTheArcEnds) {
  for (const double sweep : {M_PI / 2, M_PI, 1.5 * M_PI}) {
    const std::size_t n = 60;
    const auto s = test::shuffle(test::arc(n, sweep), 5);
    const Result r = run("sigdt", s.points);
    ASSERT_EQ(r.polylines.size(), 1u) << sweep;
    const Polyline& line = r.polylines[0];
    EXPECT_FALSE(line.closed);
    ASSERT_EQ(line.indices.size(), n);
    const std::set<std::uint32_t> ends{s.original[line.indices.front()],
                                       s.original[line.indices.back()]};
    EXPECT_EQ(ends, (std::set<std::uint32_t>{0, static_cast<std::uint32_t>(n - 1)}));
    EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(n, false));
  }
}

TEST(Sigdt, ThePaperRulesCloseTheEndsOfAnOpenArc) {
  // The tension the open-end rules resolve: with every leaf given an edge (kCloseAllEnds)
  // the arc's ends are joined to something, so there is no open polyline with those ends.
  const std::size_t n = 60;
  const auto s = test::shuffle(test::arc(n, M_PI), 5);
  const DelaunayGraph g = triangulate(s.points, false);
  const sig::EdgeSet graph = sig::initialGraph(g, sig::measure(g), sig::kCloseAllEnds);
  std::size_t leaves = 0;
  for (const auto d : graph.degree) leaves += d == 1;
  EXPECT_EQ(leaves, 0u);
  EXPECT_GT(graph.edges(g).size(), n - 1);
}

TEST(Sigdt, RhoDecidesWhetherNearbyEndsAreJoined) {
  // A 3/4 circle of 20 points: the ends are sqrt 2 apart, 5.7 spacings. rho = 4 reaches
  // 8 spacings and closes the curve; rho = 2 reaches 4 and leaves it open.
  const auto s = test::shuffle(test::arc(20, 1.5 * M_PI), 2);
  const Result closed = run("sigdt", s.points, {{"rho", 4}});
  ASSERT_EQ(closed.polylines.size(), 1u);
  EXPECT_TRUE(closed.polylines[0].closed);
  EXPECT_EQ(test::unshuffle(closed.edges, s), chainEdges(20, true));
  const Result open = run("sigdt", s.points, {{"rho", 2}});
  ASSERT_EQ(open.polylines.size(), 1u);
  EXPECT_FALSE(open.polylines[0].closed);
  EXPECT_EQ(test::unshuffle(open.edges, s), chainEdges(20, false));
}

TEST(Sigdt, DegenerateInputsGiveAPathOrNothing) {
  EXPECT_TRUE(run("sigdt", {}).edges.empty());
  EXPECT_TRUE(run("sigdt", {{1, 2}}).edges.empty());
  EXPECT_EQ(run("sigdt", {{0, 0}, {1, 0}}).edges, (std::vector<Edge>{{0, 1}}));
  std::vector<Point> line;
  for (int i = 0; i < 20; ++i) line.push_back({0.5 * i, 0.25 * i});
  const auto s = test::shuffle(line, 9);
  EXPECT_EQ(test::unshuffle(run("sigdt", s.points).edges, s), chainEdges(20, false));
  EXPECT_THROW(run("sigdt", test::circle(5), {{"rho", 0.5}}), Error);
}

// ---------------------------------------------------------------------------------------
// sig-connect2d.

TEST(SigConnect2d, ShuffledEllipseAndBlobAreExactlyTheGroundTruth) {
  {
    const auto s = test::shuffle(test::ellipse(200, 2.0, 1.0), 11);
    EXPECT_EQ(test::unshuffle(run("sig-connect2d", s.points).edges, s), chainEdges(200, true));
  }
  {
    const auto s = test::shuffle(test::blob(300), 4);
    const Result r = run("sig-connect2d", s.points);
    EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(300, true));
    EXPECT_TRUE(r.warnings.empty());
  }
}

std::vector<Point> sparseStar(int tips, int perEdge) {
  std::vector<Point> corners;
  for (int k = 0; k < 2 * tips; ++k) {
    const double r = k % 2 ? 0.4 : 1.0, t = M_PI / 2 + k * M_PI / tips;
    corners.push_back({r * std::cos(t), r * std::sin(t)});
  }
  std::vector<Point> pts;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const Point a = corners[c], b = corners[(c + 1) % corners.size()];
    for (int i = 0; i < perEdge; ++i) {
      const double t = static_cast<double>(i) / perEdge;
      pts.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
  }
  return pts;
}

std::vector<Point> circleWithInsidePoints(std::size_t onCircle, std::size_t inside, unsigned seed) {
  auto pts = test::circle(onCircle);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  while (pts.size() < onCircle + inside) {
    const Point p{u(rng), u(rng)};
    if (p.x * p.x + p.y * p.y < 0.64) pts.push_back(p);
  }
  return pts;
}

TEST(SigConnect2d, NoisyBlobIsOneSimplePolygonThroughEveryPoint) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto pts = test::shuffle(test::noisyBlob(400, 0.01, seed), seed).points;
    expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
  }
}

TEST(SigConnect2d, SparseStarIsOneSimplePolygonThroughEveryPoint) {
  for (int perEdge : {1, 2, 3}) {
    const auto pts = test::shuffle(sparseStar(5, perEdge), 6).points;
    expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
  }
}

TEST(SigConnect2d, PointsInsideACircleAreOneSimplePolygonThroughEveryPoint) {
  for (unsigned seed : {1u, 2u}) {
    const auto pts = test::shuffle(circleWithInsidePoints(60, 40, seed), seed).points;
    expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
  }
}

TEST(SigConnect2d, UniformRandomPointsAreOneSimplePolygonThroughEveryPoint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts(500);
  for (auto& p : pts) p = {u(rng), u(rng)};
  expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
}

// The result on two circles is in algorithms_test.cpp with every algorithm's; this checks
// the polygon's simplicity and the intermediate graph, which only sig-connect2d reports.
TEST(SigConnect2d, TwoCirclesBecomeOnePolygon) {
  auto pts = test::circle(40, 1.0, 0, 0);
  const auto second = test::circle(40, 1.0, 3.5, 0);
  pts.insert(pts.end(), second.begin(), second.end());
  const Result r = run("sig-connect2d", pts);
  expectSimplePolygonThroughAll(pts, r);
  // The initial graph it reports: both circles, the Kruskal bridge between the nearest
  // points (1, 0) and (2.5, 0), and the one new side of the triangle closing the bridge
  // (its apex is a circle neighbour of one end, so its third side is a circle edge).
  auto circles = chainEdges(40, true);
  const auto other = chainEdges(40, true, 40);
  circles.insert(other.begin(), other.end());
  const std::set<Edge> graph(r.graphEdges.begin(), r.graphEdges.end());
  EXPECT_EQ(graph.size(), 82u);
  EXPECT_TRUE(std::includes(graph.begin(), graph.end(), circles.begin(), circles.end()));
  EXPECT_TRUE(graph.count({0, 60}));
}

TEST(SigConnect2d, OpenArcBecomesOnePolygon) {
  const auto pts = test::shuffle(test::arc(50, M_PI), 8).points;
  expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
}

TEST(SigConnect2d, RealPointSetsAreOneSimplePolygonThroughEveryPoint) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RECURVE_REAL_DATA)) {
    if (entry.path().extension() == ".md") continue;
    std::ifstream in(entry.path());
    const auto pts = parsePoints(in).points;
    SCOPED_TRACE(entry.path().filename().string());
    expectSimplePolygonThroughAll(pts, run("sig-connect2d", pts));
    ++files;
  }
  EXPECT_GE(files, 10u);
}

TEST(SigConnect2d, DuplicatesAreMergedAndStillOnThePolygonOnce) {
  auto pts = test::circle(30);
  pts.push_back(pts[4]);
  pts.push_back(pts[17]);
  const Result r = run("sig-connect2d", pts);
  EXPECT_EQ(r.stats.duplicatesMerged, 2u);
  expectSimplePolygonThroughAll(pts, r);
  EXPECT_EQ(std::set<Edge>(r.edges.begin(), r.edges.end()), chainEdges(30, true));
}

TEST(SigConnect2d, TooFewOrCollinearPointsGiveAnOpenPathAndAWarning) {
  EXPECT_TRUE(run("sig-connect2d", {}).edges.empty());
  const Result one = run("sig-connect2d", {{1, 2}});
  EXPECT_TRUE(one.edges.empty());
  EXPECT_EQ(one.warnings.size(), 1u);
  const Result two = run("sig-connect2d", {{0, 0}, {1, 0}});
  EXPECT_EQ(two.edges, (std::vector<Edge>{{0, 1}}));
  ASSERT_EQ(two.warnings.size(), 1u);
  EXPECT_NE(two.warnings[0].find("fewer than 3"), std::string::npos);
  std::vector<Point> line;
  for (int i = 0; i < 25; ++i) line.push_back({0.5 * i, 0.25 * i});
  const auto s = test::shuffle(line, 9);
  const Result r = run("sig-connect2d", s.points);
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(25, false));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_FALSE(r.polylines[0].closed);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("collinear"), std::string::npos);
  const Result triangle = run("sig-connect2d", {{0, 0}, {1, 0}, {0, 1}});
  EXPECT_EQ(triangle.edges, (std::vector<Edge>{{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_TRUE(triangle.warnings.empty());
}

// ---------------------------------------------------------------------------------------
// Pinned results: sig-connect2d's exact polygon on fixed inputs. Each step has choices
// (queue order, re-queued neighbours) that still give one simple polygon when done
// differently, so only the exact edge list catches such a change.

std::string edgeText(const std::vector<Edge>& edges) {
  std::string out;
  for (const auto& [a, b] : edges) out += std::to_string(a) + "-" + std::to_string(b) + " ";
  return out;
}

TEST(SigConnect2dPinned, HandMadeSpiral) {
  const std::vector<Point> pts{{0, 0},  {4, 0},  {8, 1},  {11, 4}, {12, 8}, {10, 12},
                               {6, 13}, {2, 12}, {-1, 9}, {-2, 5}, {3, 4},  {6, 5},
                               {7, 8},  {4, 9},  {1, 7},  {5, 2},  {9, 6}};
  EXPECT_EQ(run("sig-connect2d", pts).edges, (std::vector<Edge>{{0, 1},
                                                                {0, 9},
                                                                {1, 2},
                                                                {2, 15},
                                                                {3, 4},
                                                                {3, 16},
                                                                {4, 5},
                                                                {5, 6},
                                                                {6, 7},
                                                                {7, 13},
                                                                {8, 9},
                                                                {8, 14},
                                                                {10, 13},
                                                                {10, 14},
                                                                {11, 12},
                                                                {11, 15},
                                                                {12, 16}}));
}

TEST(SigConnect2dPinned, RealOutlines) {
  const std::map<std::string, std::string> expected{
      {"Mouse0.txt",
       "0-4 0-156 1-2 1-155 2-3 3-7 4-5 5-6 6-10 7-8 8-9 9-12 10-11 11-15 12-13 13-14 14-18 "
       "15-16 16-17 17-22 18-19 19-20 20-21 21-26 22-23 23-24 24-36 25-28 25-30 26-27 27-30 "
       "28-31 29-31 29-32 32-33 33-35 34-35 34-37 36-40 37-38 38-39 39-41 40-42 41-43 42-44 "
       "43-45 44-46 45-47 46-48 47-49 48-50 49-52 50-51 51-53 52-54 53-56 54-55 55-57 56-58 "
       "57-59 58-60 59-61 60-62 61-63 62-65 63-64 64-66 65-67 66-68 67-69 68-70 69-72 70-71 "
       "71-73 72-74 73-75 74-77 75-76 76-78 77-80 78-79 79-81 80-82 81-83 82-84 83-86 84-85 "
       "85-89 86-87 87-88 88-92 89-90 90-91 91-98 92-93 93-94 94-95 95-96 96-97 97-99 "
       "98-101 99-100 100-102 101-104 102-103 103-105 104-106 105-107 106-108 107-109 "
       "108-110 109-113 110-111 111-112 112-117 113-114 114-115 115-116 116-120 117-118 "
       "118-121 119-121 119-122 120-123 122-124 123-127 124-125 125-126 126-129 127-128 "
       "128-130 129-131 130-133 131-132 132-134 133-136 134-135 135-137 136-138 137-139 "
       "138-140 139-142 140-141 141-143 142-145 143-144 144-146 145-146 147-148 147-150 "
       "148-149 149-151 150-152 151-154 152-153 153-156 154-155 "},
      {"butterfly_2percent_noise.txt",
       "0-2 0-163 1-162 1-163 2-3 3-4 4-5 5-6 6-7 7-8 8-9 9-10 10-11 11-12 12-13 13-14 "
       "14-15 15-16 16-17 17-18 18-19 19-20 20-21 21-22 22-23 23-24 24-25 25-26 26-27 27-28 "
       "28-30 29-31 29-32 30-31 32-33 33-34 34-35 35-36 36-37 37-38 38-39 39-40 40-41 41-42 "
       "42-43 43-44 44-45 45-46 46-47 47-48 48-49 49-50 50-51 51-52 52-53 53-54 54-55 55-56 "
       "56-57 57-58 58-59 59-60 60-61 61-62 62-63 63-64 64-65 65-66 66-67 67-68 68-69 69-70 "
       "70-71 71-72 72-73 73-74 74-75 75-76 76-77 77-78 78-79 79-80 80-81 81-82 82-83 83-84 "
       "84-85 85-86 86-87 87-88 88-89 89-90 90-91 91-92 92-93 93-94 94-95 95-96 96-97 97-98 "
       "98-99 99-100 100-101 101-102 102-103 103-104 104-108 105-106 105-108 106-107 "
       "107-109 109-110 110-111 111-112 112-113 113-114 114-115 115-116 116-117 117-118 "
       "118-119 119-120 120-121 121-122 122-123 123-124 124-125 125-126 126-127 127-128 "
       "128-129 129-130 130-131 131-132 132-133 133-134 134-135 135-136 136-137 137-138 "
       "138-139 139-140 140-141 141-142 142-143 143-146 144-145 144-147 145-146 147-148 "
       "148-149 149-150 150-151 151-152 152-153 153-155 154-155 154-156 156-157 157-158 "
       "158-159 159-160 160-161 161-162 "},
  };
  for (const auto& [file, edges] : expected) {
    std::ifstream in(std::string(RECURVE_REAL_DATA) + "/" + file);
    const auto pts = parsePoints(in).points;
    ASSERT_FALSE(pts.empty()) << file;
    EXPECT_EQ(edgeText(run("sig-connect2d", pts).edges), edges) << file;
  }
}

}  // namespace
}  // namespace recurve
