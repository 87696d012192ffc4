// auto's stray-point rule (the `outliers` parameter): points that no curve at the local
// spacing passes through are left out with no edge and listed in Result::outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

Result withOutliers(const std::vector<Point>& points, double on = 1) {
  Options options;
  options.params["outliers"] = on;
  return reconstruct(points, options);
}

// A circle of 120 samples (spacing 2 pi / 120, about 0.052) and extra points.
std::vector<Point> circleWith(const std::vector<Point>& extra) {
  std::vector<Point> pts = test::circle(120);
  pts.insert(pts.end(), extra.begin(), extra.end());
  return pts;
}

constexpr double kSpacing = 2 * 3.14159265358979323846 / 120;

std::vector<std::uint32_t> indicesFrom(std::uint32_t first, std::uint32_t count) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t k = 0; k < count; ++k) out.push_back(first + k);
  return out;
}

void expectLeftOut(const Result& r, const std::vector<std::uint32_t>& stray) {
  EXPECT_EQ(r.outliers, stray);
  for (const auto& [a, b] : r.edges) {
    EXPECT_FALSE(std::binary_search(stray.begin(), stray.end(), a)) << a << "-" << b;
    EXPECT_FALSE(std::binary_search(stray.begin(), stray.end(), b)) << a << "-" << b;
  }
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
  EXPECT_EQ(r.polylines[0].indices.size(), 120u);
}

TEST(StrayPoints, ASingleStrayPointJustPastFourSpacingsIsLeftOut) {
  const double d = 1 + 4.2 * kSpacing;
  expectLeftOut(withOutliers(circleWith({{d, 0.01}})), {120});
  // Inside the circle too.
  const double e = 1 - 4.2 * kSpacing;
  expectLeftOut(withOutliers(circleWith({{0, e}})), {120});
}

TEST(StrayPoints, AStrayPairAndAStrayTripleAreLeftOut) {
  expectLeftOut(withOutliers(circleWith({{1.6, 0.2}, {1.62, 0.21}})), indicesFrom(120, 2));
  expectLeftOut(withOutliers(circleWith({{-1.5, 0.7}, {-1.52, 0.69}, {-1.51, 0.72}})),
                indicesFrom(120, 3));
}

TEST(StrayPoints, AShortRealCurveBesideALargeOneKeepsItsEdges) {
  // Five samples of a short straight stroke, at the circle's spacing, well outside it.
  std::vector<Point> stroke;
  for (int k = 0; k < 5; ++k) stroke.push_back({1.8 + k * kSpacing, 0.3});
  const Result r = withOutliers(circleWith(stroke));
  EXPECT_TRUE(r.outliers.empty());
  ASSERT_EQ(r.polylines.size(), 2u);
  EXPECT_EQ(r.edges.size(), 120u + 4u);
}

TEST(StrayPoints, OnByDefaultOffWithZeroAndNothingIsFlaggedOnCleanOrNoisyCurves) {
  const std::vector<Point> pts = circleWith({{1.6, 0.2}});
  EXPECT_EQ(reconstruct(pts, Options{}).outliers, indicesFrom(120, 1));
  const Result off = withOutliers(pts, 0);
  EXPECT_TRUE(off.outliers.empty());
  EXPECT_EQ(off.edges.size(), 121u);  // the stray point threaded in
  EXPECT_TRUE(withOutliers(test::circle(200)).outliers.empty());
  EXPECT_TRUE(withOutliers(test::noisyBlob(400, 0.01, 3)).outliers.empty());
}

TEST(StrayPoints, AClusterOfSixThatZigzagsIsLeftOut) {
  // Six points a few circle spacings apart that chain up as mutual nearest neighbours, but
  // turn sharply at most of them: a clump, not a curve.
  const std::vector<Point> clump = {{1.60, 0.20}, {1.66, 0.24}, {1.63, 0.30},
                                    {1.70, 0.33}, {1.66, 0.39}, {1.73, 0.42}};
  expectLeftOut(withOutliers(circleWith(clump)), indicesFrom(120, 6));
}

TEST(StrayPoints, ASmallCircleOfSevenSamplesKeepsItsEdges) {
  // Seven samples of a circle a tenth the big one's size, well inside it: a real curve
  // turning by 51 degrees at every sample, which is smooth enough.
  std::vector<Point> small;
  for (int k = 0; k < 7; ++k)
    small.push_back({0.1 * std::cos(2 * 3.14159265358979323846 * k / 7) + 0.2,
                     0.1 * std::sin(2 * 3.14159265358979323846 * k / 7)});
  const Result r = withOutliers(circleWith(small));
  EXPECT_TRUE(r.outliers.empty());
  EXPECT_EQ(r.polylines.size(), 2u);
}

TEST(StrayPoints, AStrayPointBeyondAnOpenCurvesEndIsLeftOut) {
  // An open arc whose end sample has the stray point for its second nearest neighbour: the
  // chain edge to it is far longer than the arc's spacing, so it is not the arc's.
  std::vector<Point> pts;
  for (int k = 0; k < 40; ++k) pts.push_back({k * 0.05, 0.1 * std::sin(k * 0.05)});
  pts.push_back({39 * 0.05 + 0.3, 0.1 * std::sin(39 * 0.05) + 0.05});
  const Result r = withOutliers(pts);
  EXPECT_EQ(r.outliers, indicesFrom(40, 1));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_EQ(r.polylines[0].indices.size(), 40u);
}

TEST(StrayPoints, ALoneSparseSampleBetweenTwoDenseStretchesIsKept) {
  // An adaptive outline: a dense quarter circle, one sample 3.5 of its spacings on, and a
  // dense straight stretch as far again. That sample is further than kSpacingJump spacings
  // from both, but it and the straight stretch's end are among each other's two nearest,
  // and the jump is less than kStrayDistance, so it is on that curve.
  std::vector<Point> pts;
  const double pi = 3.14159265358979323846, h = pi / 2 / 78;
  for (int k = 0; k <= 78; ++k)
    pts.push_back({std::cos(pi / 2 * k / 78), std::sin(pi / 2 * k / 78)});
  pts.push_back({-3.5 * h, 1});
  for (int k = 0; k < 40; ++k) pts.push_back({-7 * h - k * h, 1});
  const Result r = withOutliers(pts);
  EXPECT_TRUE(r.outliers.empty());
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_EQ(r.polylines[0].indices.size(), pts.size());
}

TEST(StrayPoints, NoisyCurveWithStrayPointsLeavesThemOutAndKeepsTheCurve) {
  std::vector<Point> pts = test::noisyBlob(300, 0.004, 5);
  const std::size_t curve = pts.size();
  for (const Point& p : std::vector<Point>{{1.8, 0.1}, {-1.7, -0.9}, {0.1, 1.9}}) pts.push_back(p);
  const Result r = withOutliers(pts);
  EXPECT_EQ(r.outliers, indicesFrom(static_cast<std::uint32_t>(curve), 3));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
}

// Closed curves of `perCurve` samples each, moved by Gaussian noise of `noise` spacings,
// and `scatter` points over their bounding box, each at least 4.5 spacings from them.
std::vector<Point> curvesInAScatter(int curves, std::size_t perCurve, double noise,
                                    std::size_t scatter, unsigned seed) {
  std::vector<Point> pts, fine;
  const double pi = 3.14159265358979323846;
  const double radius = 0.5, h = 2 * pi * radius / static_cast<double>(perCurve);
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0, noise * h);
  for (int c = 0; c < curves; ++c) {
    const double cx = 1.2 * c - 0.6 * (curves - 1);
    for (std::size_t i = 0; i < perCurve; ++i) {
      const double t = 2 * pi * static_cast<double>(i) / static_cast<double>(perCurve);
      pts.push_back({cx + radius * std::cos(t) + jitter(rng), radius * std::sin(t) + jitter(rng)});
    }
    for (int i = 0; i < 20000; ++i)
      fine.push_back(
          {cx + radius * std::cos(2 * pi * i / 20000), radius * std::sin(2 * pi * i / 20000)});
  }
  const std::size_t curveSamples = pts.size();
  std::uniform_real_distribution<double> ux(-0.6 * curves, 0.6 * curves), uy(-0.6, 0.6);
  while (pts.size() < curveSamples + scatter) {
    const Point p{ux(rng), uy(rng)};
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point& q : fine) nearest = std::min(nearest, std::hypot(p.x - q.x, p.y - q.y));
    if (nearest >= 4.5 * h) pts.push_back(p);
  }
  return pts;
}

TEST(StrayPoints, AWideScatterOfStrayPointsIsLeftOutWhole) {
  // 200 stray points chain up by chance into pieces that look like short curves; each is
  // surrounded by more of the scatter than it holds.
  const std::vector<Point> pts = curvesInAScatter(1, 2000, 0, 200, 4);
  const Result r = withOutliers(pts);
  EXPECT_EQ(r.outliers, indicesFrom(2000, 200));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
  const test::Shuffled s = test::shuffle(pts, 5);
  std::vector<std::uint32_t> back;
  for (const std::uint32_t i : withOutliers(s.points).outliers) back.push_back(s.original[i]);
  std::sort(back.begin(), back.end());
  EXPECT_EQ(back, r.outliers);
}

TEST(StrayPoints, AScatterAroundNoisyCurvesIsNotTakenForTheirNoise) {
  // Noise of 0.3 spacings breaks the curves into pieces; the scatter's coarse search meets
  // those pieces, but at the curves' finer spacing they are the curves' own.
  const std::vector<Point> pts = curvesInAScatter(2, 1000, 0.3, 200, 6);
  const Result r = withOutliers(pts);
  EXPECT_EQ(r.outliers, indicesFrom(2000, 200));
  EXPECT_EQ(r.polylines.size(), 2u);
}

TEST(StrayPoints, TheCurvesAreWhatTheyWouldBeWithoutTheStrayPoints) {
  // The scatter is appended, so the curve samples keep their indices in both runs. A few
  // scatter points may chain into a sparse curve of their own (as seed 4's do, at twenty
  // times the curves' spacing); the curves' own edges must be those of the curves alone.
  for (const double noise : {0.0, 0.3})
    for (const unsigned seed : {4u, 6u}) {
      const std::vector<Point> pts = curvesInAScatter(2, 1000, noise, 200, seed);
      std::vector<Edge> curveEdges;
      for (const Edge& e : withOutliers(pts).edges)
        if (e.second < 2000) curveEdges.push_back(e);
      const Result alone = withOutliers({pts.begin(), pts.begin() + 2000});
      EXPECT_TRUE(alone.outliers.empty());
      EXPECT_EQ(curveEdges, alone.edges) << noise << " " << seed;
    }
  const std::vector<Point> pts = circleWith({{1.6, 0.2}, {1.62, 0.21}, {0, 1 - 4.5 * kSpacing}});
  EXPECT_EQ(withOutliers(pts).edges, withOutliers(test::circle(120)).edges);
}

TEST(StrayPoints, DoNotDependOnInputOrderRotationOrScale) {
  const std::vector<Point> pts =
      circleWith({{1.6, 0.2}, {1.62, 0.21}, {-1.5, 0.7}, {0, 1 - 4.5 * kSpacing}});
  const std::vector<std::uint32_t> want = indicesFrom(120, 4);
  EXPECT_EQ(withOutliers(pts).outliers, want);
  const test::Shuffled s = test::shuffle(pts, 11);
  std::vector<std::uint32_t> back;
  for (const std::uint32_t i : withOutliers(s.points).outliers) back.push_back(s.original[i]);
  std::sort(back.begin(), back.end());
  EXPECT_EQ(back, want);
  for (const double turn : {0.7, 2.9})
    for (const double scale : {1e-6, 1.0, 1e6}) {
      std::vector<Point> moved;
      for (const Point& p : pts)
        moved.push_back({scale * (p.x * std::cos(turn) - p.y * std::sin(turn)),
                         scale * (p.x * std::sin(turn) + p.y * std::cos(turn))});
      EXPECT_EQ(withOutliers(moved).outliers, want) << turn << " " << scale;
    }
}

}  // namespace
}  // namespace recurve
