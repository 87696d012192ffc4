// auto: the parameter-free default. Floors per feature class on the generated dataset
// (measured at seed 1, checked again at seed 2, which the rules were not tuned on), the
// noisy real outlines as single closed curves, and the properties every result keeps:
// it interpolates, it does not depend on input order, and clean input never reaches
// the noisy path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "recurve/dataset.hpp"
#include "recurve/evaluation.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

Result runAuto(const std::vector<Point>& points, Params params = {}) {
  Options options;
  options.algorithm = "auto";
  options.params = std::move(params);
  return reconstruct(points, options);
}

std::vector<std::size_t> degrees(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::size_t> d(n, 0);
  for (const auto& [a, b] : edges) ++d[a], ++d[b];
  return d;
}

struct Floor {
  std::string featureClass;
  double noise;
  double exactPercent;
  double topologyPercent;
};

void expectFloors(std::uint64_t seed, const std::vector<Floor>& floors) {
  const std::vector<DatasetCase> cases = generateDataset(seed);
  const auto rows = summariseEvaluation(cases, evaluateDataset(cases, {std::string("auto")}));
  for (const Floor& floor : floors) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const EvaluationSummary& r) {
      return r.featureClass == floor.featureClass && r.noise == floor.noise;
    });
    ASSERT_NE(row, rows.end()) << floor.featureClass;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + floor.featureClass + " at noise " +
                 std::to_string(floor.noise));
    EXPECT_GE(row->exactPercent, floor.exactPercent);
    EXPECT_GE(row->topologyPercent, floor.topologyPercent);
  }
}

TEST(Auto, ReachesItsFloorsOnEveryClassOfTheTunedSeed) {
  // Measured: every clean class 100% exact but crossings (83.3%), where the best single
  // algorithm (sigdt) has 77.8%; noisy topology 100 / 87.5 / 75% at the three levels.
  expectFloors(1, {{"smooth", 0, 100, 100},
                   {"open", 0, 100, 100},
                   {"components", 0, 100, 100},
                   {"corners", 0, 100, 100},
                   {"crossings", 0, 80, 90},
                   {"density", 0, 100, 100},
                   {"noise", 0.003, 90, 100},
                   {"noise", 0.01, 30, 85},
                   {"noise", 0.03, 0, 70},
                   {kAllClean, 0, 96, 98},
                   {kAllNoisy, 0, 40, 85}});
}

TEST(Auto, ReachesItsFloorsOnAnUntunedSeed) {
  // Measured at seed 2: clean 95.4% exact (crossings 72.2%, as sigdt), noisy topology
  // 100 / 81.2 / 75%.
  expectFloors(2, {{"smooth", 0, 100, 100},
                   {"open", 0, 100, 100},
                   {"components", 0, 100, 100},
                   {"corners", 0, 100, 100},
                   {"density", 0, 100, 100},
                   {"noise", 0.003, 90, 100},
                   {"noise", 0.03, 0, 70},
                   {kAllClean, 0, 93, 95},
                   {kAllNoisy, 0, 40, 80}});
}

std::vector<Point> readReal(const std::string& name) {
  std::ifstream in(std::string(RECURVE_REAL_DATA) + "/" + name);
  return parsePoints(in).points;
}

TEST(Auto, NoisyRealOutlinesAreOneClosedCurveThroughEveryPoint) {
  for (const char* name : {"apple_2percent_noise.txt", "butterfly_2percent_noise.txt",
                           "crab_2percent_noise.txt", "dolphin_2percent_noise.txt"}) {
    SCOPED_TRACE(name);
    const auto pts = readReal(name);
    ASSERT_GT(pts.size(), 100u);
    const Result r = runAuto(pts);
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_TRUE(r.polylines[0].closed);
    EXPECT_EQ(r.polylines[0].indices.size(), pts.size() - r.stats.duplicatesMerged);
    EXPECT_FALSE(r.proxyPoints.empty());
  }
}

TEST(Auto, EveryRealPointIsOnACurveAndSmoothPartsHaveDegreeAtMostTwo) {
  for (const auto& entry : std::filesystem::directory_iterator(RECURVE_REAL_DATA)) {
    if (entry.path().extension() == ".md") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const auto pts = readReal(entry.path().filename().string());
    const Result r = runAuto(pts);
    const auto d = degrees(pts.size(), r.edges);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_GE(d[i], 1u) << i;
      EXPECT_LE(d[i], 2u) << i;
    }
  }
}

TEST(Auto, NoisyClosedCurveIsOneLoopThroughEverySample) {
  for (const double noise : {0.01, 0.03, 0.06}) {
    SCOPED_TRACE(noise);
    const auto s = test::shuffle(test::noisyBlob(200, noise, 7), 3);
    const Result r = runAuto(s.points);
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_TRUE(r.polylines[0].closed);
    EXPECT_EQ(r.polylines[0].indices.size(), 200u);
    EXPECT_FALSE(r.proxyPoints.empty());
    for (const Edge& e : r.proxyEdges) {
      EXPECT_LT(e.first, r.proxyPoints.size());
      EXPECT_LT(e.second, r.proxyPoints.size());
    }
  }
}

TEST(Auto, CleanInputKeepsTheCleanRuleAndBuildsNoProxy) {
  // Open arcs keep their ends, closed curves close, and no proxy is made.
  const auto arc = test::shuffle(test::arc(40, 4.5), 5);
  const Result open = runAuto(arc.points);
  ASSERT_EQ(open.polylines.size(), 1u);
  EXPECT_FALSE(open.polylines[0].closed);
  EXPECT_TRUE(open.proxyPoints.empty());
  const Result closed = runAuto(test::shuffle(test::blob(120), 6).points);
  ASSERT_EQ(closed.polylines.size(), 1u);
  EXPECT_TRUE(closed.polylines[0].closed);
  EXPECT_TRUE(closed.proxyPoints.empty());
}

TEST(Auto, DenoiseOffIsTheCleanRuleAndOnAlwaysOrdersAlongTheProxy) {
  const auto noisy = test::shuffle(test::noisyBlob(200, 0.03, 11), 4).points;
  Options sig;
  sig.algorithm = "sigdt";
  sig.params = {{"rho", 1}};
  EXPECT_EQ(runAuto(noisy, {{"denoise", 0}}).edges, reconstruct(noisy, sig).edges);
  EXPECT_TRUE(runAuto(noisy, {{"denoise", 0}}).proxyPoints.empty());
  const Result on = runAuto(test::blob(120), {{"denoise", 2}});
  EXPECT_FALSE(on.proxyPoints.empty());
  ASSERT_EQ(on.polylines.size(), 1u);
  EXPECT_TRUE(on.polylines[0].closed);
}

TEST(Auto, NoisyInputOrderDoesNotMatter) {
  const auto ordered = test::noisyBlob(300, 0.03, 21);
  const auto shuffled = test::shuffle(ordered, 9);
  const Result a = runAuto(ordered), b = runAuto(shuffled.points);
  std::set<Edge> mapped;
  for (const auto& [i, j] : b.edges) {
    const std::uint32_t p = shuffled.original[i], q = shuffled.original[j];
    mapped.emplace(std::min(p, q), std::max(p, q));
  }
  EXPECT_EQ(std::set<Edge>(a.edges.begin(), a.edges.end()), mapped);
}

}  // namespace
}  // namespace recurve
