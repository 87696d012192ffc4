// auto's stray-point rule (the `outliers` parameter): points that no curve at the local
// spacing passes through are left out with no edge and listed in Result::outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

TEST(StrayPoints, OffByDefaultAndNothingIsFlaggedOnCleanOrNoisyCurves) {
  const std::vector<Point> pts = circleWith({{1.6, 0.2}});
  EXPECT_TRUE(reconstruct(pts, Options{}).outliers.empty());
  EXPECT_TRUE(withOutliers(pts, 0).outliers.empty());
  EXPECT_TRUE(withOutliers(test::circle(200)).outliers.empty());
  EXPECT_TRUE(withOutliers(test::noisyBlob(400, 0.01, 3)).outliers.empty());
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
