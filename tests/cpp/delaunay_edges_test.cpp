// delaunayEdges(): the triangulation shown by the app's Delaunay layer.
#include <gtest/gtest.h>

#include <cmath>

#include "recurve/delaunay_edges.hpp"
#include "shapes.hpp"

using recurve::Edge;
using recurve::Point;

TEST(DelaunayEdges, SquareWithCentreHasEightEdges) {
  // Four hull edges plus four spokes to the centre; no diagonal survives.
  const std::vector<Point> pts{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const auto edges = recurve::delaunayEdges(pts);
  const std::vector<Edge> expected{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
  EXPECT_EQ(edges, expected);
}

TEST(DelaunayEdges, ConvexPolygonHasTwoNMinusThreeEdges) {
  const auto pts = recurve::test::circle(50);
  const auto edges = recurve::delaunayEdges(recurve::test::shuffle(pts).points);
  EXPECT_EQ(edges.size(), 2 * 50 - 3);
  EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
  for (const auto& e : edges) EXPECT_LT(e.first, e.second);
}

TEST(DelaunayEdges, CollinearPointsGiveThePath) {
  const std::vector<Point> pts{{0, 0}, {3, 3}, {1, 1}, {2, 2}};
  const std::vector<Edge> expected{{0, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(recurve::delaunayEdges(pts), expected);
}

TEST(DelaunayEdges, DuplicatesMapToTheFirstOccurrence) {
  const std::vector<Point> pts{{0, 0}, {1, 0}, {0, 1}, {1, 0}};
  const std::vector<Edge> expected{{0, 1}, {0, 2}, {1, 2}};
  EXPECT_EQ(recurve::delaunayEdges(pts), expected);
}

TEST(DelaunayEdges, FewPointsAndBadPoints) {
  EXPECT_TRUE(recurve::delaunayEdges({}).empty());
  EXPECT_TRUE(recurve::delaunayEdges({{1, 1}}).empty());
  EXPECT_EQ(recurve::delaunayEdges({{1, 1}, {2, 2}}), (std::vector<Edge>{{0, 1}}));
  try {
    recurve::delaunayEdges({{0, 0}, {1, NAN}});
    FAIL() << "expected an InputError";
  } catch (const recurve::InputError& e) {
    EXPECT_EQ(e.index(), 1u);
  }
}
