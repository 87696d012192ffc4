// Degenerate input every algorithm must handle the same way as generic input: exactly
// collinear points (built without CGAL's quadratic dimension-1 insertion), coordinates of
// any scale (the power-of-two frame of reconstruct()), and exact distance ties (grids and
// symmetric sets, broken by coordinates, never by input order).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/delaunay.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"
#include "registry_params.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::chainEdges;

Result run(const std::string& id, const std::vector<Point>& points, const Params& params = {}) {
  Options options;
  options.algorithm = id;
  options.params = params;
  return reconstruct(points, options);
}

// Edges as coordinate pairs, so results on differently ordered inputs compare directly.
using PointKey = std::pair<double, double>;
std::set<std::pair<PointKey, PointKey>> geometricEdges(const Result& r,
                                                       const std::vector<Point>& pts) {
  std::set<std::pair<PointKey, PointKey>> out;
  for (const auto& [a, b] : r.edges) {
    PointKey p{pts[a].x, pts[a].y}, q{pts[b].x, pts[b].y};
    if (q < p) std::swap(p, q);
    out.insert({p, q});
  }
  return out;
}

class Degenerate : public ::testing::TestWithParam<std::string> {};

// ---- exactly collinear input ------------------------------------------------------------

// n integer points on the line through (-7, 5) with direction (3, -2), shuffled, with some
// repeated: the ordered (ground-truth) positions and the shuffled input.
test::Shuffled collinearInput(std::size_t n, unsigned seed) {
  std::vector<Point> line;
  for (std::size_t i = 0; i < n; ++i) line.push_back({-7.0 + 3.0 * i, 5.0 - 2.0 * i});
  return test::shuffle(line, seed);
}

TEST(CollinearDelaunay, IsThePathAlongTheLineInBothVertexOrders) {
  // A million points: CGAL's own dimension-1 insertion took minutes here.
  const auto s = collinearInput(1000000, 3);
  std::vector<Point> pts = s.points;
  pts.push_back(pts[5]);  // one duplicate, merged into its first occurrence
  for (const VertexOrder order : {VertexOrder::input, VertexOrder::spatial}) {
    const DelaunayGraph g = triangulate(pts, true, order);
    ASSERT_EQ(g.vertexCount(), 1000000u);
    EXPECT_EQ(g.duplicates, 1u);
    EXPECT_EQ(g.dimension, 1);
    EXPECT_TRUE(g.triangles.empty());
    ASSERT_EQ(g.edges.size(), 999999u);
    // Each edge joins positions k and k + 1 along the line.
    std::vector<char> seen(999999, 0);
    for (const auto& [a, b] : g.edges) {
      ASSERT_LT(a, b);
      const std::uint32_t i = s.original[g.inputIndex[a]], j = s.original[g.inputIndex[b]];
      ASSERT_EQ(std::max(i, j) - std::min(i, j), 1u);
      seen[std::min(i, j)] = 1;
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 999999);
    for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
      const std::uint32_t at = s.original[g.inputIndex[v]];
      ASSERT_EQ(g.degree(v), at == 0 || at == 999999 ? 1u : 2u);
    }
  }
  EXPECT_EQ(delaunayOnly(pts), 1000000u);
}

TEST(CollinearDelaunay, TinyCasesKeepTheirDimension) {
  EXPECT_EQ(triangulate({}, false).dimension, -1);
  EXPECT_EQ(triangulate({{1, 2}, {1, 2}}, false).dimension, 0);
  EXPECT_EQ(triangulate({{1, 2}, {1, 2}}, false).duplicates, 1u);
  EXPECT_EQ(triangulate({{1, 2}, {3, 2}}, false).edges, (std::vector<Edge>{{0, 1}}));
  // One point off the line: a proper triangulation.
  const DelaunayGraph g = triangulate({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 0}}, true);
  EXPECT_EQ(g.dimension, 2);
  EXPECT_EQ(g.triangles.size(), 3u);
}

// What each algorithm gives on collinear points: the path, except alpha (no area).
TEST_P(Degenerate, CollinearInputIsOnePathInOrder) {
  const std::size_t n = GetParam() == "otr" ? 300 : 3000;  // OTR is slow
  const auto s = collinearInput(n, 5);
  const Result r = run(GetParam(), s.points);
  if (GetParam() == "alpha") {
    EXPECT_TRUE(r.edges.empty());
    EXPECT_FALSE(r.warnings.empty());
    return;
  }
  if (GetParam() == "otr") {
    // OTR simplifies: at most one open path through some of the points.
    EXPECT_LE(r.polylines.size(), 1u);
    for (const Polyline& line : r.polylines) EXPECT_FALSE(line.closed);
    return;
  }
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(n, false));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_FALSE(r.polylines[0].closed);
}

TEST(CollinearSession, LoadsALongLineAndKeepsThePath) {
  // 100,000 points on a line: each CGAL insertion scanned the line unless it lies past an
  // end, which the session's sorted order makes every insertion of a collinear load do.
  const auto s = collinearInput(100000, 7);
  Options options;
  options.algorithm = "cncur";
  Session session(options);
  session.insert(s.points);
  EXPECT_EQ(test::unshuffle(session.result().edges, s), chainEdges(100000, false));
  // A second collinear batch past both ends, then a point off the line.
  session.insert({{-10, 7}, {-7.0 + 3.0 * 100000, 5.0 - 2.0 * 100000}});
  EXPECT_EQ(session.result().edges.size(), 100001u);
  session.insert({{0, 0}});
  EXPECT_EQ(session.result().edges, reconstruct(
                                        [&] {
                                          std::vector<Point> all;
                                          for (const PointId id : session.ids())
                                            all.push_back(session.point(id));
                                          return all;
                                        }(),
                                        options)
                                        .edges);
}

// ---- scale ------------------------------------------------------------------------------

TEST_P(Degenerate, CircleGivesTheSameEdgesAtEveryScale) {
  const std::vector<Point> unit = test::shuffle(test::circle(50), 4).points;
  const Result reference = run(GetParam(), unit);
  EXPECT_FALSE(reference.edges.empty());
  auto expectSame = [&](const std::vector<Point>& pts, double radius) {
    const Result r = run(GetParam(), pts);
    EXPECT_EQ(r.edges, reference.edges) << "radius " << radius;
    EXPECT_EQ(r.polylines.size(), reference.polylines.size()) << "radius " << radius;
  };
  // Radii that are powers of two scale every coordinate exactly: identical for everyone.
  for (const int exponent : {-665, -541, -100, 332}) {
    std::vector<Point> pts;
    for (const Point& p : unit)
      pts.push_back({std::ldexp(p.x, exponent), std::ldexp(p.y, exponent)});
    expectSame(pts, std::ldexp(1.0, exponent));
  }
  // Decimal radii round every coordinate a little differently. OTR decimates the regular
  // 50-gon among exactly equal costs, so that rounding decides which edge it collapses
  // first, and it is compared at exact scalings only.
  if (GetParam() == "otr") return;
  for (const double radius : {1e-200, 1e-163, 1e-100, 1e100}) {
    std::vector<Point> pts;
    for (const Point& p : unit) pts.push_back({p.x * radius, p.y * radius});
    expectSame(pts, radius);
  }
}

TEST(ScaleSession, TinyDrawingMatchesReconstruct) {
  std::vector<Point> pts;
  for (const Point& p : test::circle(50)) pts.push_back({p.x * 1e-200, p.y * 1e-200});
  for (const char* id : {"cncur", "nn-crust"}) {
    Options options;
    options.algorithm = id;
    Session session(options);
    session.insert(pts);
    const auto edges = session.result().edges;
    EXPECT_EQ(std::set<Edge>(edges.begin(), edges.end()), chainEdges(50, true)) << id;
    EXPECT_EQ(session.result().edges, reconstruct(pts, options).edges) << id;
  }
}

// ---- exact ties -------------------------------------------------------------------------

std::vector<Point> grid(int n) {
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) pts.push_back({double(i), double(j)});
  return pts;
}

TEST_P(Degenerate, ExactTiesDoNotDependOnInputOrder) {
  // The two orders of the 3x3 grid that gave 12 and 10 CNCUR edges.
  const std::vector<Point> a{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1},
                             {1, 2}, {2, 0}, {2, 1}, {2, 2}};
  const std::vector<Point> b{{0, 2}, {0, 0}, {1, 0}, {2, 2}, {2, 0},
                             {0, 1}, {1, 1}, {1, 2}, {2, 1}};
  EXPECT_EQ(geometricEdges(run(GetParam(), a), a), geometricEdges(run(GetParam(), b), b));
  // Grids, a square with its centre, and eight co-circular points with mirror symmetry.
  const std::vector<Point> octagon{{1, 2},   {2, 1},   {2, -1}, {1, -2},
                                   {-1, -2}, {-2, -1}, {-2, 1}, {-1, 2}};
  for (const auto& ordered :
       {grid(3), grid(5), grid(8), std::vector<Point>{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}},
        octagon}) {
    const auto reference = geometricEdges(run(GetParam(), ordered), ordered);
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
      const auto s = test::shuffle(ordered, seed);
      EXPECT_EQ(geometricEdges(run(GetParam(), s.points), s.points), reference)
          << ordered.size() << " points, shuffle seed " << seed;
    }
  }
}

TEST(Ties, LocalRulesBreakEqualLengthsByCoordinates) {
  // Every vertex of the square has two neighbours at distance 1 and keeps both (closed
  // curves); the centre of the plus sign has four at distance 1 and keeps the two
  // lexicographically smallest: (0, 1) and (1, 0) before (1, 2) and (2, 1).
  const std::vector<Point> plus{{2, 1}, {1, 2}, {1, 1}, {1, 0}, {0, 1}};
  std::set<std::pair<PointKey, PointKey>> expected{{{0, 1}, {1, 1}},
                                                   {{1, 0}, {1, 1}},
                                                   {{1, 1}, {1, 2}},
                                                   {{1, 1}, {2, 1}},
                                                   // Each arm's second edge: the hull sides.
                                                   {{0, 1}, {1, 0}},
                                                   {{0, 1}, {1, 2}},
                                                   {{1, 0}, {2, 1}},
                                                   {{1, 2}, {2, 1}}};
  const auto edges = geometricEdges(run("cncur", plus), plus);
  // The centre keeps (0, 1) and (1, 0); the arms keep the centre and their nearer arm.
  EXPECT_TRUE(edges.count({{0, 1}, {1, 1}}));
  EXPECT_TRUE(edges.count({{1, 0}, {1, 1}}));
  for (const auto& e : edges) EXPECT_TRUE(expected.count(e));
}

INSTANTIATE_TEST_SUITE_P(Registry, Degenerate, ::testing::ValuesIn(test::registeredIds()),
                         test::testNameOf);

}  // namespace
}  // namespace recurve
