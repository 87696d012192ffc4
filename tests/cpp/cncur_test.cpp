#include <gtest/gtest.h>

#include <cmath>

#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::chainEdges;

Options cncur(double delta = NAN) {
  Options o;
  o.algorithm = "cncur";
  if (!std::isnan(delta)) o.params["delta"] = delta;
  return o;
}

TEST(Cncur, ShuffledCircleIsOneClosedCurveThroughNeighbours) {
  const auto s = test::shuffle(test::circle(120));
  const Result r = reconstruct(s.points, cncur());
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
  EXPECT_EQ(r.polylines[0].indices.size(), 120u);
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(120, true));
  EXPECT_EQ(r.stats.points, 120u);
  EXPECT_EQ(r.stats.edges, 120u);
  EXPECT_EQ(r.stats.curves, 1u);
}

TEST(Cncur, EllipseIsExact) {
  const auto s = test::shuffle(test::ellipse(200, 2.0, 1.0), 11);
  const Result r = reconstruct(s.points, cncur());
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(200, true));
}

TEST(Cncur, OpenArcWithDeltaIsOneOpenPolylineEndingAtTheArcEnds) {
  const std::size_t n = 60;
  const auto s = test::shuffle(test::arc(n, M_PI), 5);
  const Result r = reconstruct(s.points, cncur(1.8));
  ASSERT_EQ(r.polylines.size(), 1u);
  const Polyline& line = r.polylines[0];
  EXPECT_FALSE(line.closed);
  ASSERT_EQ(line.indices.size(), n);
  std::set<std::uint32_t> ends{s.original[line.indices.front()], s.original[line.indices.back()]};
  EXPECT_EQ(ends, (std::set<std::uint32_t>{0, static_cast<std::uint32_t>(n - 1)}));
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(n, false));
}

TEST(Cncur, OpenArcWithoutDeltaJoinsItsEnds) {
  // Without delta CNCUR assumes closed curves: each end keeps a second, longer edge.
  const auto s = test::shuffle(test::arc(60, M_PI), 5);
  const Result r = reconstruct(s.points, cncur());
  EXPECT_GT(r.edges.size(), 59u);
}

TEST(Cncur, SecondEdgeExactlyDeltaTimesTheFirstIsDropped) {
  // The unit square: every second edge is exactly 1 times the first. At delta = 1 each
  // vertex keeps only its first edge, the lexicographically smaller neighbour of the two
  // at distance 1: (0,0)-(0,1), (1,0)-(0,0), (1,1)-(0,1). Just above 1 both are kept.
  const std::vector<Point> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Options o = cncur();
  o.params["delta"] = 1;
  EXPECT_EQ(reconstruct(square, o).edges, (std::vector<Edge>{{0, 1}, {0, 3}, {2, 3}}));
  o.params["delta"] = 1.000001;
  EXPECT_EQ(reconstruct(square, o).edges, (std::vector<Edge>{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
}

TEST(Cncur, CollinearPointsGiveOnePath) {
  std::vector<Point> pts;
  for (int i = 0; i < 30; ++i) pts.push_back({0.5 * i, 0.25 * i});
  const auto s = test::shuffle(pts, 9);
  const Result r = reconstruct(s.points, cncur());
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_FALSE(r.polylines[0].closed);
  EXPECT_EQ(r.polylines[0].indices.size(), 30u);
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(30, false));
}

TEST(Cncur, DuplicatesAreMergedIntoTheFirstOccurrence) {
  auto pts = test::circle(40);
  pts.push_back(pts[3]);   // index 40 duplicates 3
  pts.push_back(pts[10]);  // index 41 duplicates 10
  pts.push_back(pts[3]);   // index 42 duplicates 3
  const Result r = reconstruct(pts, cncur());
  EXPECT_EQ(r.stats.duplicatesMerged, 3u);
  EXPECT_EQ(r.stats.points, 43u);
  EXPECT_EQ(std::set<Edge>(r.edges.begin(), r.edges.end()), chainEdges(40, true));
}

TEST(Cncur, DuplicateOfALaterPointStillMapsToTheFirst) {
  // The duplicate comes first in the input: the result must use index 0, not 2.
  std::vector<Point> pts{{1, 1}, {0, 0}, {1, 1}, {2, 0}};
  const Result r = reconstruct(pts, cncur());
  for (auto [a, b] : r.edges) {
    EXPECT_NE(a, 2u);
    EXPECT_NE(b, 2u);
  }
  EXPECT_EQ(r.stats.duplicatesMerged, 1u);
}

TEST(Cncur, NanIsAnErrorNamingTheIndex) {
  auto pts = test::circle(10);
  pts[6].y = NAN;
  try {
    reconstruct(pts, cncur());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.index(), 6u);
    EXPECT_NE(std::string(e.what()).find("6"), std::string::npos);
  }
  pts[6].y = 0;
  pts[2].x = INFINITY;
  EXPECT_THROW(reconstruct(pts, cncur()), InputError);
}

TEST(Cncur, ZeroOneAndTwoPoints) {
  EXPECT_TRUE(reconstruct({}, cncur()).edges.empty());
  EXPECT_TRUE(reconstruct({{1, 2}}, cncur()).edges.empty());
  const Result two = reconstruct({{0, 0}, {1, 0}}, cncur());
  ASSERT_EQ(two.edges.size(), 1u);
  EXPECT_EQ(two.edges[0], Edge(0, 1));
  ASSERT_EQ(two.polylines.size(), 1u);
  EXPECT_FALSE(two.polylines[0].closed);
  const Result same = reconstruct({{1, 1}, {1, 1}}, cncur());
  EXPECT_TRUE(same.edges.empty());
  EXPECT_EQ(same.stats.duplicatesMerged, 1u);
}

TEST(Cncur, EdgesAreSortedAndUnique) {
  const auto s = test::shuffle(test::blob(200), 4);
  const Result r = reconstruct(s.points, cncur());
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    EXPECT_LT(r.edges[i].first, r.edges[i].second);
    if (i) {
      EXPECT_LT(r.edges[i - 1], r.edges[i]);
    }
  }
}

TEST(Registry, UnknownAlgorithmAndBadParameterAreErrors) {
  Options o;
  o.algorithm = "nope";
  EXPECT_THROW(reconstruct(test::circle(5), o), Error);
  Options bad = cncur(0.5);  // below the documented minimum of 1
  EXPECT_THROW(reconstruct(test::circle(5), bad), Error);
  Options unknown = cncur();
  unknown.params["nope"] = 1;
  EXPECT_THROW(reconstruct(test::circle(5), unknown), Error);
}

}  // namespace
}  // namespace recurve
