// Reconstruction metrics on hand-made cases whose values are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "recurve/metrics.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

// The unit square's corners and its four sides.
const std::vector<Point> kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const std::vector<Edge> kSquareSides{{0, 1}, {1, 2}, {2, 3}, {0, 3}};

TEST(Metrics, IdenticalEdgeSetsAreExact) {
  // Same edges in another order and orientation.
  const std::vector<Edge> edges{{3, 2}, {3, 0}, {1, 0}, {2, 1}};
  const Metrics m = evaluateReconstruction(kSquare, edges, kSquareSides);
  EXPECT_TRUE(m.exact);
  EXPECT_EQ(m.precision, 1);
  EXPECT_EQ(m.recall, 1);
  EXPECT_EQ(m.f1, 1);
  EXPECT_EQ(m.hausdorff, 0);
  EXPECT_EQ(m.rms, 0);
  EXPECT_EQ(m.curves, 1u);
  EXPECT_EQ(m.truthCurves, 1u);
  EXPECT_EQ(m.openEnds, 0u);
  EXPECT_EQ(m.truthOpenEnds, 0u);
  EXPECT_TRUE(m.manifold);
}

TEST(Metrics, OneMissingEdgeGivesKnownRecallAndDistance) {
  const std::vector<Edge> edges{{1, 2}, {2, 3}, {0, 3}};  // bottom side missing
  const Metrics m = evaluateReconstruction(kSquare, edges, kSquareSides);
  EXPECT_FALSE(m.exact);
  EXPECT_EQ(m.matchedEdges, 3u);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.recall, 0.75);
  EXPECT_DOUBLE_EQ(m.f1, 6.0 / 7.0);
  // The bottom side's midpoint is 1/2 from the nearest remaining side; diagonal sqrt(2).
  // Sampling every 1/4000 of the diagonal finds it to within 1/8000.
  EXPECT_NEAR(m.hausdorff, 0.5 / std::sqrt(2.0), 1.0 / 8000);
  EXPECT_EQ(m.curves, 1u);
  EXPECT_EQ(m.openEnds, 2u);
  EXPECT_EQ(m.truthOpenEnds, 0u);
}

TEST(Metrics, ExtraEdgeLowersPrecisionAndBreaksManifold) {
  std::vector<Edge> edges = kSquareSides;
  edges.push_back({0, 2});  // a diagonal
  const Metrics m = evaluateReconstruction(kSquare, edges, kSquareSides);
  EXPECT_FALSE(m.exact);
  EXPECT_DOUBLE_EQ(m.precision, 0.8);
  EXPECT_DOUBLE_EQ(m.recall, 1.0);
  EXPECT_FALSE(m.manifold);
  // The diagonal's midpoint (1/2, 1/2) is 1/2 from every side.
  EXPECT_NEAR(m.hausdorff, 0.5 / std::sqrt(2.0), 1.0 / 8000);
}

TEST(Metrics, ShiftedPolylineHasTheShiftAsDistance) {
  // Truth along y = 0, reconstruction along y = 0.1 through its own copies of the points.
  std::vector<Point> points;
  for (int i = 0; i < 4; ++i) points.push_back({double(i), 0});
  for (int i = 0; i < 4; ++i) points.push_back({double(i), 0.1});
  const std::vector<Edge> truth{{0, 1}, {1, 2}, {2, 3}}, edges{{4, 5}, {5, 6}, {6, 7}};
  const Metrics m = evaluateReconstruction(points, edges, truth);
  const double diagonal = std::sqrt(9 + 0.01);
  EXPECT_EQ(m.f1, 0);
  EXPECT_NEAR(m.hausdorff, 0.1 / diagonal, 1e-12);
  EXPECT_NEAR(m.rms, 0.1 / diagonal, 1e-12);
}

TEST(Metrics, TentOverASegmentHasKnownHausdorffAndRms) {
  // Truth: (0,0)-(2,0). Reconstruction: (0,0)-(1,1)-(2,0), apex 1 above the truth.
  const std::vector<Point> points{{0, 0}, {2, 0}, {1, 1}};
  const Metrics m = evaluateReconstruction(points, {{0, 2}, {1, 2}}, {{0, 1}});
  const double diagonal = std::sqrt(5.0);
  EXPECT_NEAR(m.hausdorff, 1 / diagonal, 1e-12);
  // Along the tent the squared distance integrates to 2 * sqrt(2) / 3, along the truth
  // to 1/3 (distance x / sqrt(2) from the nearer side); lengths 2 sqrt(2) and 2.
  const double rms =
      std::sqrt((2 * std::sqrt(2.0) / 3 + 1.0 / 3) / (2 * std::sqrt(2.0) + 2)) / diagonal;
  EXPECT_NEAR(m.rms, rms, 1e-6);
}

TEST(Metrics, EmptyReconstructionScoresZeroAndMaximalDistance) {
  const Metrics m = evaluateReconstruction(kSquare, {}, kSquareSides);
  EXPECT_FALSE(m.exact);
  EXPECT_EQ(m.precision, 0);
  EXPECT_EQ(m.recall, 0);
  EXPECT_EQ(m.f1, 0);
  EXPECT_EQ(m.hausdorff, 1);
  EXPECT_EQ(m.rms, 1);
  EXPECT_EQ(m.curves, 0u);
  EXPECT_EQ(m.truthCurves, 1u);
}

TEST(Metrics, TopologyCountsCurvesOpenEndsAndJunctions) {
  // Truth: a cross through a shared centre (degree 4) = four chains with four open ends.
  const std::vector<Point> points{{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const std::vector<Edge> cross{{0, 1}, {0, 2}, {0, 3}, {0, 4}};
  // Reconstruction: one straight line through the centre and a detached segment.
  const Metrics m = evaluateReconstruction(points, {{0, 1}, {0, 2}, {3, 4}}, cross);
  EXPECT_EQ(m.truthCurves, 4u);
  EXPECT_EQ(m.truthOpenEnds, 4u);
  EXPECT_EQ(m.curves, 2u);
  EXPECT_EQ(m.openEnds, 4u);
  EXPECT_TRUE(m.manifold);
  EXPECT_FALSE(evaluateReconstruction(points, cross, cross).manifold);
}

TEST(Metrics, TopologyComparesPiecesAndCyclesOverAllPoints) {
  // Truth: one closed square. A fragmented square (two sides missing) has the points in
  // two pieces and no cycle; an isolated point counts as a piece of its own.
  const Metrics whole = evaluateReconstruction(kSquare, kSquareSides, kSquareSides);
  EXPECT_EQ(whole.components, 1u);
  EXPECT_EQ(whole.cycles, 1u);
  EXPECT_TRUE(whole.topologyCorrect);
  const Metrics broken = evaluateReconstruction(kSquare, {{0, 1}, {2, 3}}, kSquareSides);
  EXPECT_EQ(broken.components, 2u);
  EXPECT_EQ(broken.cycles, 0u);
  EXPECT_EQ(broken.truthComponents, 1u);
  EXPECT_EQ(broken.truthCycles, 1u);
  EXPECT_FALSE(broken.topologyCorrect);
  const Metrics isolated = evaluateReconstruction(kSquare, {{0, 1}, {1, 2}}, kSquareSides);
  EXPECT_EQ(isolated.components, 2u);  // the path 0-1-2 and the lone point 3
  EXPECT_FALSE(isolated.topologyCorrect);
  // Same pieces and cycles but other edges: right topology, not exact.
  const Metrics diagonal =
      evaluateReconstruction(kSquare, {{0, 2}, {2, 1}, {1, 3}, {3, 0}}, kSquareSides);
  EXPECT_FALSE(diagonal.exact);
  EXPECT_TRUE(diagonal.topologyCorrect);
  // A spurious loop: a chord adds a cycle.
  std::vector<Edge> chord = kSquareSides;
  chord.push_back({0, 2});
  const Metrics loop = evaluateReconstruction(kSquare, chord, kSquareSides);
  EXPECT_EQ(loop.cycles, 2u);
  EXPECT_FALSE(loop.topologyCorrect);
  // Duplicates are one point: a repeated corner does not add a piece.
  std::vector<Point> repeated = kSquare;
  repeated.push_back(kSquare[2]);
  EXPECT_TRUE(evaluateReconstruction(repeated, kSquareSides, kSquareSides).topologyCorrect);
}

TEST(Metrics, ATruthImpliesItsOutliersThePointsOnNoTrueEdge) {
  // A triangle, a duplicate of its first corner and two lone points.
  const std::vector<Point> pts = {{0, 0}, {1, 0}, {0, 1}, {0, 0}, {5, 5}, {6, 6}};
  const std::vector<Edge> truth = {{0, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(truthOutliers(pts, truth), (std::vector<std::uint32_t>{4, 5}));
  EXPECT_TRUE(truthOutliers(pts, {}).empty());
  const Metrics left = evaluateReconstruction(pts, truth, truth, truthOutliers(pts, truth));
  EXPECT_TRUE(left.exact);
  EXPECT_EQ(left.outliersLeftOut, 2u);
  const Metrics joined = evaluateReconstruction(pts, {{0, 1}, {1, 2}, {0, 2}, {2, 4}}, truth,
                                                truthOutliers(pts, truth));
  EXPECT_EQ(joined.outliersLeftOut, 1u);
}

TEST(Metrics, DuplicatePointsStandForTheirFirstOccurrence) {
  // Point 4 repeats point 0; reconstruct() reports edges at 0, the truth may use 4.
  std::vector<Point> points = kSquare;
  points.push_back(kSquare[0]);
  const Metrics m = evaluateReconstruction(points, kSquareSides, {{4, 1}, {1, 2}, {2, 3}, {3, 4}});
  EXPECT_TRUE(m.exact);
}

TEST(Metrics, BadEdgesAndPointsAreReported) {
  EXPECT_THROW(evaluateReconstruction(kSquare, {{0, 4}}, kSquareSides), InputError);
  EXPECT_THROW(evaluateReconstruction(kSquare, kSquareSides, {{2, 2}}), InputError);
  std::vector<Point> bad = kSquare;
  bad[2].y = std::numeric_limits<double>::quiet_NaN();
  try {
    evaluateReconstruction(bad, kSquareSides, kSquareSides);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.index(), 2u);
  }
}

TEST(Metrics, LargeIdenticalCurveIsExactWithZeroDistance) {
  const auto s = test::shuffle(test::circle(50000));
  const auto truthSet = test::chainEdges(50000, true);
  // Truth over the shuffled indices.
  std::vector<std::uint32_t> position(s.original.size());
  for (std::size_t k = 0; k < s.original.size(); ++k) position[s.original[k]] = k;
  std::vector<Edge> truth;
  for (auto [a, b] : truthSet) truth.emplace_back(position[a], position[b]);
  std::vector<Edge> shifted = truth;  // one truth edge replaced by a diameter
  shifted[0] = {truth[0].first, position[25000]};
  const Metrics same = evaluateReconstruction(s.points, truth, truth);
  EXPECT_TRUE(same.exact);
  EXPECT_EQ(same.hausdorff, 0);
  const Metrics off = evaluateReconstruction(s.points, shifted, truth);
  EXPECT_FALSE(off.exact);
  EXPECT_NEAR(off.hausdorff, 1 / std::sqrt(8.0), 1e-3);  // radius 1, diagonal 2 sqrt(2)
}

}  // namespace
}  // namespace recurve
