// auto: the parameter-free default. Floors per feature class on the generated dataset
// (measured at seed 1, checked again at seed 2, which the rules were not tuned on), the
// noisy real outlines as single closed curves, and the properties every result keeps:
// it interpolates, it does not depend on input order, and clean input never reaches
// the noisy path.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "algorithms/noisy_order.hpp"
#include "core/delaunay.hpp"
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
  // Outliers left with no edge over all, and points left with no edge that are outliers.
  double outlierRecall = 1;
  double outlierPrecision = 1;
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
    EXPECT_GE(row->outlierRecall, floor.outlierRecall);
    EXPECT_GE(row->outlierPrecision, floor.outlierPrecision);
  }
}

TEST(Auto, ReachesItsFloorsOnEveryClassOfTheTunedSeed) {
  // Measured: every clean class 100% exact (crossings too, where the best single
  // algorithm, sigdt, has 77.8%) but crossings between samples, 87.5% (0% without the
  // repair; the misses are sparse hatching and sparse crossing waves, which turn by more
  // than 30 degrees a sample). The crossings' variations: shared samples at uneven steps
  // 83.3%, branches stopping short of a curve 50%, noisy crossings 42.9 /
  // 7.1% exact and 50 / 21.4% topology at 0.003 / 0.01, noisy crossings between samples 25 /
  // 0% exact and 50 / 41.7% topology. All clean 94.6%; noisy topology 100 / 100 / 75% at the three
  // levels; with outliers, all of them left out and only they, curves 91.7% exact and 95.8% right
  // in topology, as on the same cases without their outliers.
  expectFloors(1, {{"smooth", 0, 100, 100},
                   {"open", 0, 100, 100},
                   {"components", 0, 100, 100},
                   {"corners", 0, 100, 100},
                   {"crossings", 0, 100, 100},
                   {"crossings-between", 0, 87, 87},
                   {"crossings-uneven", 0, 83, 83},
                   {"junctions-short", 0, 50, 50},
                   {"crossings-noisy", 0.003, 42, 50},
                   {"crossings-noisy", 0.01, 7, 21},
                   {"crossings-between-noisy", 0.003, 25, 50},
                   {"crossings-between-noisy", 0.01, 0, 41},
                   {"density", 0, 100, 100},
                   {"noise", 0.003, 90, 100},
                   {"noise", 0.01, 40, 93},
                   {"noise", 0.03, 0, 70},
                   {"outliers", 0, 100, 100},
                   {"outliers", 0.003, 83, 91},
                   {kAllWithOutliers, 0, 91, 95},
                   {kAllClean, 0, 94, 94},
                   {kAllNoisy, 0, 33, 65}});
}

TEST(Auto, ReachesItsFloorsOnAnUntunedSeed) {
  // Measured at seed 2: clean 100% exact but crossings between samples, 81.3% (right in
  // topology too; 0% and 25% without the repair); its variations 77.8% (uneven
  // steps), 50 (short branches), noisy crossings 50 / 14.3% exact at 0.003 / 0.01, noisy
  // crossings between samples 33.3 / 0%; noisy topology 100 / 93.8 / 75%. (Seeds 3 to
  // 6, never tuned on, give the same figures for the older clean classes and 93.8, 93.8,
  // 93.8 and 100% at 0.01.)
  // With outliers: all left out and only they, curves 95.8% exact and right in topology.
  expectFloors(2, {{"smooth", 0, 100, 100},
                   {"open", 0, 100, 100},
                   {"components", 0, 100, 100},
                   {"corners", 0, 100, 100},
                   {"crossings", 0, 100, 100},
                   {"crossings-between", 0, 81, 81},
                   {"crossings-uneven", 0, 77, 77},
                   {"junctions-short", 0, 50, 50},
                   {"crossings-noisy", 0.003, 50, 57},
                   {"crossings-noisy", 0.01, 14, 14},
                   {"crossings-between-noisy", 0.003, 33, 58},
                   {"crossings-between-noisy", 0.01, 0, 25},
                   {"density", 0, 100, 100},
                   {"noise", 0.003, 90, 100},
                   {"noise", 0.01, 30, 90},
                   {"noise", 0.03, 0, 70},
                   {"outliers", 0, 100, 100},
                   {"outliers", 0.003, 91, 91},
                   {kAllWithOutliers, 0, 95, 95},
                   {kAllClean, 0, 93, 93},
                   {kAllNoisy, 0, 34, 63}});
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
  // Every point but the stray ones is on a curve. Of the real scans only Monitor0 has any:
  // two lone samples inside its outline, under its noisy top edge, each more than three of
  // the outline's spacings from it, which auto used to reach with spikes out and back.
  for (const auto& entry : std::filesystem::directory_iterator(RECURVE_REAL_DATA)) {
    if (entry.path().extension() == ".md") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const auto pts = readReal(name);
    const Result r = runAuto(pts);
    EXPECT_EQ(r.outliers.size(), name == "Monitor0.txt" ? 2u : 0u);
    const auto d = degrees(pts.size(), r.edges);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const bool stray = std::binary_search(r.outliers.begin(), r.outliers.end(), i);
      EXPECT_EQ(d[i] == 0, stray) << i;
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
  // Off: the clean rule, which is sigdt's with the reach at 1, plus the passes put back
  // through crossing samples and the gaps closed between ends aimed at each other: every
  // edge added runs to a vertex of degree 4 or joins two of sigdt's ends, and every edge
  // removed has an end that now runs to a vertex of degree 4 instead.
  const Result off = runAuto(noisy, {{"denoise", 0}});
  EXPECT_TRUE(off.proxyPoints.empty());
  const std::vector<Edge> clean = reconstruct(noisy, sig).edges;
  const auto d = degrees(noisy.size(), off.edges);
  std::vector<char> besideCrossing(noisy.size(), 0);
  for (const auto& [a, b] : off.edges) {
    if (d[a] == 4) besideCrossing[b] = 1;
    if (d[b] == 4) besideCrossing[a] = 1;
  }
  std::vector<Edge> added, removed;
  std::set_difference(off.edges.begin(), off.edges.end(), clean.begin(), clean.end(),
                      std::back_inserter(added));
  std::set_difference(clean.begin(), clean.end(), off.edges.begin(), off.edges.end(),
                      std::back_inserter(removed));
  const auto cleanDegree = degrees(noisy.size(), clean);
  for (const auto& [a, b] : added)
    EXPECT_TRUE(d[a] == 4 || d[b] == 4 || (cleanDegree[a] == 1 && cleanDegree[b] == 1))
        << a << " " << b;
  for (const auto& [a, b] : removed) EXPECT_TRUE(besideCrossing[a] || besideCrossing[b]) << a;
  const std::vector<Point> smooth = test::blob(120);
  EXPECT_EQ(runAuto(smooth, {{"denoise", 0}}).edges, reconstruct(smooth, sig).edges);
  const Result on = runAuto(test::blob(120), {{"denoise", 2}});
  EXPECT_FALSE(on.proxyPoints.empty());
  ASSERT_EQ(on.polylines.size(), 1u);
  EXPECT_TRUE(on.polylines[0].closed);
}

// Two evenly sampled segments crossing at a shared sample, at `degrees` to each other,
// rotated by `turn`: points 0..2k on the first, 2k+1.. on the second (its middle sample
// is the shared one, so it is left out).
std::vector<Point> crossingSegments(int k, double degrees, double turn) {
  std::vector<Point> pts;
  const double pi = 3.14159265358979323846;
  for (const double angle : {turn, turn + degrees * pi / 180})
    for (int i = -k; i <= k; ++i) {
      if (angle != turn && i == 0) continue;
      pts.push_back({i * std::cos(angle), i * std::sin(angle)});
    }
  return pts;
}

TEST(Auto, CurvesCrossingAtASharedSampleBothPassThroughIt) {
  // At 60 degrees the samples beside the crossing are as far from each other as from it,
  // and below that nearer, so the SIG's degree reduction alone joins them around it.
  constexpr int k = 8;
  for (const double degrees : {45.0, 55.0, 60.0, 70.0, 90.0})
    for (const double turn : {0.0, 0.3, 1.1}) {
      SCOPED_TRACE("crossing at " + std::to_string(degrees) + " degrees, turned " +
                   std::to_string(turn));
      const auto s = test::shuffle(crossingSegments(k, degrees, turn), 5);
      const Result r = runAuto(s.points);
      std::set<Edge> expected = test::chainEdges(2 * k + 1, false);
      // The second segment in order: its k samples before the crossing, the shared one
      // (index k of the first), then its k samples after.
      std::vector<std::uint32_t> second;
      for (int i = 0; i < k; ++i) second.push_back(2 * k + 1 + i);
      second.push_back(k);
      for (int i = 0; i < k; ++i) second.push_back(3 * k + 1 + i);
      for (std::size_t i = 0; i + 1 < second.size(); ++i)
        expected.emplace(std::min(second[i], second[i + 1]), std::max(second[i], second[i + 1]));
      EXPECT_EQ(test::unshuffle(r.edges, s), expected);
    }
}

TEST(Auto, AClosedCurveStaysClosedAcrossAGapAimedAtFromBothSides) {
  // A circle of 40 even samples with one left out, and a sample added half a spacing
  // inside each end of the gap: the ends' spheres of influence no longer reach across the
  // gap, but both ends run straight on into each other and the gap is under two spacings.
  const double pi = 3.14159265358979323846, step = 2 * pi / 40;
  std::vector<Point> pts;
  for (int i = 1; i < 40; ++i) pts.push_back({std::cos(i * step), std::sin(i * step)});
  for (const double t : {1.5 * step, 38.5 * step}) pts.push_back({std::cos(t), std::sin(t)});
  for (const double scale : {1.0, 1e-3})
    for (const unsigned seed : {1u, 2u}) {
      std::vector<Point> scaled;
      for (const Point& p : pts) scaled.push_back({p.x * scale + 3, p.y * scale - 2});
      const Result r = runAuto(test::shuffle(scaled, seed).points);
      ASSERT_EQ(r.polylines.size(), 1u);
      EXPECT_TRUE(r.polylines[0].closed);
      EXPECT_EQ(r.edges.size(), pts.size());
    }
}

// A circle of n even samples with sample 0 left out and a sample added halfway along each
// end edge, the first of them moved inward by `inward` of the radius: that end's last edge
// then turns by more than 30 degrees into the gap, as noise makes it do.
std::vector<Point> loopWithAGap(int n, double inward) {
  const double pi = 3.14159265358979323846, step = 2 * pi / n;
  auto at = [&](double i) { return Point{std::cos(i * step), std::sin(i * step)}; };
  const double mid = (1 - inward) * std::cos(step / 2);
  std::vector<Point> pts{at(1), {mid * std::cos(1.5 * step), mid * std::sin(1.5 * step)}};
  for (int i = 2; i < n - 1; ++i) pts.push_back(at(i));
  const double half = std::cos(step / 2);
  pts.push_back({half * std::cos((n - 1.5) * step), half * std::sin((n - 1.5) * step)});
  pts.push_back(at(n - 1));
  return pts;
}

// A fixed pseudo-random value in [-1, 1] for sample i, the same on every platform's libm
// to far better than the offsets need.
double jitter(int i) {
  const double v = std::sin(i * 12.9898 + 1.0) * 43758.5453;
  return 2 * (v - std::floor(v)) - 1;
}

// Connected pieces over all n vertices (isolated ones included) and independent cycles.
struct Topology {
  std::size_t components = 0, cycles = 0;
};
Topology topology(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::set<Edge> distinct(edges.begin(), edges.end());
  std::size_t components = n;
  for (const auto& [a, b] : distinct)
    if (find(a) != find(b)) parent[find(a)] = find(b), --components;
  return {components, distinct.size() + components - n};
}

// Rotated by `turn` about the origin, scaled and moved.
std::vector<Point> placed(const std::vector<Point>& pts, double turn, double scale) {
  std::vector<Point> out;
  const double c = std::cos(turn), s = std::sin(turn);
  for (const Point& p : pts)
    out.push_back({scale * (c * p.x - s * p.y) + 5 * scale, scale * (s * p.x + c * p.y) - scale});
  return out;
}

// n samples of the unit arc from angle 0 to `sweep`, each moved along the normal by up to
// 0.6 spacings (jitter): enough to break the clean rule's curve into zigzagging pieces.
std::vector<Point> noisyArc(int n, double sweep) {
  const double step = sweep / (n - 1);
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i) {
    const double r = 1 + 0.6 * step * jitter(i), t = i * step;
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return pts;
}

// Across three turns, three scales and two input orders, calls `visit` with each placement
// of `pts` (placed as above), shuffled.
template <typename Visit>
void forEachPlacement(const std::vector<Point>& pts, Visit visit) {
  for (const double turn : {0.0, 1.3, 3.9})
    for (const double scale : {1.0, 1e-3, 250.0})
      for (const unsigned seed : {1u, 2u}) {
        SCOPED_TRACE("turned " + std::to_string(turn) + ", scaled " + std::to_string(scale) +
                     ", order " + std::to_string(seed));
        visit(test::shuffle(placed(pts, turn, scale), seed));
      }
}

// Checks `expect` on auto's result for every placement of `pts`.
template <typename Check>
void everyPlacement(const std::vector<Point>& pts, Check expect) {
  forEachPlacement(pts, [&](const test::Shuffled& s) { expect(runAuto(s.points)); });
}

TEST(Auto, ALoopStaysClosedWhereNoiseTurnsAnEndByUpTo60Degrees) {
  // 17 samples: one end's last edge turns by 50 degrees into a gap of about two spacings
  // (the other by 32), within the 60 a curve sampled at epsilon < 1/2 may turn.
  const std::vector<Point> pts = loopWithAGap(17, 0.06);
  everyPlacement(pts, [&](const Result& r) {
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_TRUE(r.polylines[0].closed);
    EXPECT_EQ(r.edges.size(), pts.size());
  });
}

TEST(Auto, AHairpinsEndsAcrossAGapOfTwoSpacingsStayOpen) {
  // Two parallel strokes 1.9 spacings apart, joined by a half circle at one end, with a
  // sample added half a spacing in from each open end: the ends are Delaunay neighbours
  // under two spacings apart that their spheres of influence do not join, and each turns
  // by 90 degrees into the gap.
  const double pi = 3.14159265358979323846, h = 0.1, r = 0.95 * h;
  std::vector<Point> pts{{0, r}, {0.5 * h, r}};
  for (int i = 1; i < 12; ++i) pts.push_back({i * h, r});
  for (int i = 1; i < 3; ++i)
    pts.push_back({11 * h + r * std::sin(i * pi / 3), r * std::cos(i * pi / 3)});
  for (int i = 11; i >= 1; --i) pts.push_back({i * h, -r});
  pts.push_back({0.5 * h, -r});
  pts.push_back({0, -r});
  everyPlacement(pts, [&](const Result& r) {
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_FALSE(r.polylines[0].closed);
    EXPECT_EQ(r.edges.size(), pts.size() - 1);
  });
}

// Checks `expect` on the edges of auto's result for every placement of `pts`, named by the
// indices of `pts`.
template <typename Check>
void everyPlacedEdgeSet(const std::vector<Point>& pts, Check expect) {
  forEachPlacement(
      pts, [&](const test::Shuffled& s) { expect(test::unshuffle(runAuto(s.points).edges, s)); });
}

// n samples of a circle of radius r about (x, y), the first at `phase` of a spacing.
std::vector<Point> circleSamples(double x, double y, double r, int n, double phase) {
  const double pi = 3.14159265358979323846;
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * pi * (i + phase) / n;
    pts.push_back({x + r * std::cos(t), y + r * std::sin(t)});
  }
  return pts;
}

std::set<Edge> unionOf(std::set<Edge> a, const std::set<Edge>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

TEST(Auto, CurvesCrossingBetweenSamplesRunStraightThroughAsAnX) {
  // Two segments of 16 samples at unequal spacings (1 and 0.8) from unequal phases, so that
  // no sample lies at the crossing: the edges through it cross, which no Delaunay edges do.
  // Without the repair the two curves bend into each other there and touch.
  const double pi = 3.14159265358979323846;
  constexpr int k = 8;
  for (const double degrees : {30.0, 45.0, 60.0, 75.0, 90.0}) {
    SCOPED_TRACE("crossing at " + std::to_string(degrees) + " degrees");
    const double c = std::cos(degrees * pi / 180), s = std::sin(degrees * pi / 180);
    std::vector<Point> pts;
    for (int i = -k; i < k; ++i) pts.push_back({i + 0.5, 0});
    for (int i = -k; i < k; ++i) pts.push_back({0.8 * (i + 0.3) * c, 0.8 * (i + 0.3) * s});
    const std::set<Edge> expected =
        unionOf(test::chainEdges(2 * k, false), test::chainEdges(2 * k, false, 2 * k));
    everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
  }
}

TEST(Auto, ShallowCrossingsBetweenSamplesRunStraightThrough) {
  // Two segments of 24 samples crossing at 15 to 25 degrees, at spacings 1 and 0.9 or 1.1.
  // Near the crossing the clean rule makes a ladder of rungs between the branches and cuts
  // the samples nearest the crossing off as a short piece of their own; those samples
  // belong to the repair's zone too, or the branches cannot be run through them.
  const double pi = 3.14159265358979323846;
  constexpr int k = 12;
  for (const double degrees : {15.0, 20.0, 25.0})
    for (const auto& [spacing, phase] : {std::pair{0.9, 0.3}, std::pair{1.1, 0.45}}) {
      SCOPED_TRACE("crossing at " + std::to_string(degrees) + " degrees, spacing " +
                   std::to_string(spacing));
      const double c = std::cos(degrees * pi / 180), s = std::sin(degrees * pi / 180);
      std::vector<Point> pts;
      for (int i = -k; i < k; ++i) pts.push_back({i + 0.5, 0});
      for (int i = -k; i < k; ++i)
        pts.push_back({spacing * (i + phase) * c, spacing * (i + phase) * s});
      const std::set<Edge> expected =
          unionOf(test::chainEdges(2 * k, false), test::chainEdges(2 * k, false, 2 * k));
      everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
    }
}

TEST(Auto, ASampleJustPastACrossingStaysOnItsOwnBranch) {
  // Two gently waving curves crossing at about 90 degrees. The first has a sample 0.07
  // spacings past the crossing, the second one 0.1 past it. From the second curve's end
  // above, the first curve's sample lies straighter ahead than its own, but it has no way
  // on from there; the join is made where the curve can go on.
  const std::vector<Point> pts{{-3.9696, -0.3238},
                               {-2.9952, -0.1043},
                               {-1.9997, -0.014},
                               {-1.0, 0.0075},
                               {0, 0},
                               {1.0, -0.0053},
                               {1.9995, 0.0235},
                               {2.9935, 0.1284},
                               {3.9614, 0.374},
                               {-0.1321, -3.8739},
                               {0.0166, -2.8869},
                               {0.0379, -1.8882},
                               {-0.0081, -0.89},
                               {-0.082, 0.1067},
                               {-0.1526, 1.1035},
                               {-0.1881, 2.1021},
                               {-0.1458, 3.1001}};
  const std::set<Edge> expected =
      unionOf(test::chainEdges(9, false), test::chainEdges(8, false, 9));
  everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
}

TEST(Auto, ABranchStoppingJustShortOfACurveLeavesItStraight) {
  // A straight bar of 13 samples, and a slanting branch of 7 at spacing 0.9 whose end stops
  // 0.25 or 0.4 spacings short of the bar, between two of its samples. The clean rule bends
  // the bar through the branch's end; the bar's samples either side are one step apart.
  for (const double gap : {0.25, 0.4})
    for (const double along : {0.3, 0.5}) {
      SCOPED_TRACE("gap " + std::to_string(gap) + ", at " + std::to_string(along));
      std::vector<Point> pts;
      for (int i = -6; i <= 6; ++i) pts.push_back({static_cast<double>(i), 0});
      for (int j = 0; j < 7; ++j) pts.push_back({along + 0.06 * j, -gap - 0.9 * j});
      const std::set<Edge> expected =
          unionOf(test::chainEdges(13, false), test::chainEdges(7, false, 13));
      everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
    }
}

TEST(Auto, AJunctionAtASharedSampleStaysAJunctionWithUnequalSteps) {
  // A T whose foot is a sample of the bar, with the bar's next sample 0.35, 0.6 or 1 step
  // on: the bar runs straight through the foot, so it is the junction's shared sample.
  for (const double first : {0.35, 0.6, 1.0}) {
    SCOPED_TRACE("first step " + std::to_string(first));
    std::vector<Point> pts;
    for (int i = -6; i <= 0; ++i) pts.push_back({static_cast<double>(i), 0});
    for (int i = 0; i < 6; ++i) pts.push_back({first + i, 0});
    for (int j = 1; j <= 6; ++j) pts.push_back({0.05 * j, -0.9 * j});
    std::set<Edge> expected = unionOf(test::chainEdges(13, false), test::chainEdges(6, false, 13));
    expected.insert({6, 13});
    everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
  }
}

TEST(Auto, AStrokeEndingJustPastACrossingLosesTheChordFromItsEnd) {
  // A line of 12 samples, and a stroke of 8 at spacing 0.9 crossing it at 56 degrees
  // between samples, with its end two samples past the crossing. The clean rule draws a
  // chord from that end across to the line, 2.6 spacings long; the end may lose it.
  std::vector<Point> pts;
  for (int i = 0; i < 12; ++i) pts.push_back({static_cast<double>(i), 0});
  for (int j = 0; j < 8; ++j) pts.push_back({2.4373 + 0.5077 * j, -3.5275 + 0.7447 * j});
  const std::set<Edge> expected =
      unionOf(test::chainEdges(12, false), test::chainEdges(8, false, 12));
  everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
}

TEST(Auto, OverlappingCirclesCrossTwiceBetweenSamplesAndStayTwoLoops) {
  // Two circles of 40 and 36 samples overlapping by different amounts: curved branches
  // crossing at 35 to 145 degrees, twice each.
  for (const double apart : {0.6, 1.0, 1.4}) {
    SCOPED_TRACE("centres " + std::to_string(apart) + " apart");
    std::vector<Point> pts = circleSamples(0, 0, 1, 40, 0.1);
    for (const Point& p : circleSamples(apart, 0.05, 1, 36, 0.37)) pts.push_back(p);
    const std::set<Edge> expected =
        unionOf(test::chainEdges(40, true), test::chainEdges(36, true, 40));
    everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
  }
}

TEST(Auto, ACurveCrossingAHairFromAnotherCurvesSampleCrossesItsEdgeInstead) {
  // A curve of 7 samples (spacing 1, bending more to one side) and another of 8 crossing it
  // at about 65 degrees, whose sample 11 lies between the first curve's samples 3 and 4,
  // 0.013 spacings off their edge. Joining crossings at shared samples threads the first
  // curve through it (3-11-4, each half a spacing); that curve's spacing says 3-4 is one
  // step across the second curve.
  const std::vector<Point> pts{{-2.9165, 0.6138},
                               {-1.9772, 0.2739},
                               {-0.9965, 0.0813},
                               {0, 0},
                               {1, 0},
                               {1.9984, 0.0586},
                               {2.9935, 0.1591},
                               {1.9068, 3.7984},
                               {1.6489, 2.8194},
                               {1.3286, 1.8589},
                               {0.9585, 0.9165},
                               {0.5566, -0.0129},
                               {0.1441, -0.9376},
                               {-0.2568, -1.8675},
                               {-0.6249, -2.8107}};
  const std::set<Edge> expected =
      unionOf(test::chainEdges(7, false), test::chainEdges(8, false, 7));
  everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
}

TEST(Auto, ThreeSamplesOfACurveAreAnOpenPathAndThreeCornersATriangle) {
  // Three consecutive samples of a circle (the middle one turns by 45 degrees) are what is
  // left of a clicked circle: an open path, without a warning. Three corners of a
  // triangle (each turning by more than 60) stay one closed curve.
  const double pi = 3.14159265358979323846;
  std::vector<Point> arc;
  for (int i = 0; i < 3; ++i) arc.push_back({std::cos(i * pi / 4), std::sin(i * pi / 4)});
  everyPlacedEdgeSet(
      arc, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, test::chainEdges(3, false)); });
  EXPECT_TRUE(runAuto(arc).warnings.empty());
  everyPlacedEdgeSet({{0, 0}, {2, 0}, {1, 1.7}}, [&](const std::set<Edge>& edges) {
    EXPECT_EQ(edges, test::chainEdges(3, true));
  });
}

TEST(Auto, SharpCornersAndCurvesThatTouchWithoutCrossingStayAsTheyAre) {
  // Two V shapes, the second upside down, a little steeper and more densely sampled, whose
  // sampled corners face each other across 0.7 or 1.3 spacings: read through their corners
  // they would make an X with a bend at each corner, but each keeps its corner. And two
  // circles that come within one and two spacings of each other.
  const double pi = 3.14159265358979323846;
  for (const auto& [degrees, gap] : std::vector<std::pair<double, double>>{
           {30, 0.7}, {30, 1.3}, {45, 0.7}, {45, 1.3}, {60, 1.3}}) {
    SCOPED_TRACE("corners of " + std::to_string(degrees) + " degrees, " + std::to_string(gap) +
                 " apart");
    std::vector<Point> pts;
    for (const auto& [side, slope, spacing] :
         {std::array{1.0, degrees, 1.0}, std::array{-1.0, degrees + 4, 0.9}}) {
      const double c = std::cos(slope * pi / 180), s = std::sin(slope * pi / 180);
      for (int i = -6; i <= 6; ++i)
        pts.push_back({i * spacing * c, side * (gap / 2 + std::abs(i) * spacing * s)});
    }
    const std::set<Edge> expected =
        unionOf(test::chainEdges(13, false), test::chainEdges(13, false, 13));
    everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
  }
  const double step = 2 * pi / 40;
  for (const double gap : {1.0, 2.0}) {
    SCOPED_TRACE("circles touching across " + std::to_string(gap) + " spacings");
    std::vector<Point> pts = circleSamples(0, 0, 1, 40, 0);
    for (const Point& p : circleSamples(2 + gap * step, 0, 1, 40, 0.5)) pts.push_back(p);
    const std::set<Edge> expected =
        unionOf(test::chainEdges(40, true), test::chainEdges(40, true, 40));
    everyPlacedEdgeSet(pts, [&](const std::set<Edge>& edges) { EXPECT_EQ(edges, expected); });
  }
}

TEST(Auto, ATinyLoopBesideANoisyOpenCurveJoinsItsEnd) {
  // A unit arc of 50 samples, each moved along the normal by up to 0.6 spacings, which
  // breaks the clean rule's curve into zigzagging pieces; 3.5 spacings past its last
  // sample, three samples 0.25 spacings from their centre: the noise has pushed the
  // curve's last samples together into a triangle. Their nearest-neighbour distances are
  // a quarter of the spacing, so the noisy region's reach never brings them in, but no
  // smooth closed curve is sampled by three points: they belong to the curve's end.
  constexpr int n = 50;
  constexpr double sweep = 2, step = sweep / (n - 1);
  std::vector<Point> pts = noisyArc(n, sweep);
  const double pi = 3.14159265358979323846, end = sweep + 3.5 * step;
  for (int k = 0; k < 3; ++k)
    pts.push_back({std::cos(end) + 0.25 * step * std::cos(k * 2 * pi / 3),
                   std::sin(end) + 0.25 * step * std::sin(k * 2 * pi / 3)});
  everyPlacement(pts, [&](const Result& r) {
    // One open curve through every sample.
    const Topology t = topology(pts.size(), r.edges);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.cycles, 0u);
    const auto d = degrees(pts.size(), r.edges);
    EXPECT_EQ(std::count(d.begin(), d.end(), 0u), 0);
    EXPECT_FALSE(r.proxyPoints.empty());
  });
}

TEST(Auto, APieceBesideANoisyEndReachesItWithItsSpacingNotAPushedPair) {
  // The noisy arc above, with one more sample 0.15 spacings beside its last one (noise
  // pushed the two together), and 3.4 spacings past that end five evenly spaced samples
  // that carry the arc on, a piece of their own that does not zigzag. The two samples
  // nearest each other across the gap are the pushed pair's and the short piece's first,
  // and their nearest-neighbour distances (0.15 and 1 spacing) do not reach 3.4 spacings;
  // the pieces' spacings (their median nearest distances) do.
  constexpr int n = 50;
  constexpr double sweep = 2, step = sweep / (n - 1);
  std::vector<Point> pts = noisyArc(n, sweep);
  const double last = 1 + 0.6 * step * jitter(n - 1) + 0.15 * step;
  pts.push_back({last * std::cos(sweep), last * std::sin(sweep)});
  for (int k = 0; k < 5; ++k) {
    const double t = sweep + (3.4 + k) * step;
    pts.push_back({std::cos(t), std::sin(t)});
  }
  everyPlacement(pts, [&](const Result& r) {
    const Topology t = topology(pts.size(), r.edges);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.cycles, 0u);
  });
}

TEST(Auto, ALonePolygonOfFewSamplesKeepsTheCleanRule) {
  // Five corners of a regular pentagon, and nothing noisy anywhere: a loop of so few
  // samples is only taken for noise beside pieces that noise broke.
  const double pi = 3.14159265358979323846;
  std::vector<Point> pts;
  for (int k = 0; k < 5; ++k) pts.push_back({std::cos(k * 2 * pi / 5), std::sin(k * 2 * pi / 5)});
  for (const double scale : {1.0, 1e-3}) {
    const Result r = runAuto(test::shuffle(placed(pts, 0.4, scale), 3).points);
    ASSERT_EQ(r.polylines.size(), 1u);
    EXPECT_TRUE(r.polylines[0].closed);
    EXPECT_TRUE(r.proxyPoints.empty());
    EXPECT_TRUE(r.warnings.empty());
  }
}

TEST(Auto, CoarseCurveJoinsConsecutiveClustersThatASliverKeptApart) {
  // Samples along a gentle open curve in groups of four, 0.45, 0.45 and 0.15 apart with a
  // gap of 1.05 to the next group. Clusters of radius 1, seeded from the lower x, take
  // three samples each and leave the fourth as a sliver cluster 0.6 from the full one, so
  // both centroids' spheres of influence are 0.6 while the next full cluster's centroid is
  // 1.5 on: the clean rule on the centroids leaves every pair apart, although consecutive
  // clusters of radius 1 are up to 2 apart along the curve.
  std::vector<Point> pts;
  for (int group = 0; group < 6; ++group)
    for (const double x : {0.0, 0.45, 0.9, 1.05}) {
      const double at = group * 2.1 + x;
      pts.push_back({at, -0.01 * at * at});
    }
  // Turns up to 40 degrees keep the samples' lexicographic order along the curve, and so
  // the clusters.
  for (const double turn : {0.0, 0.3, -0.7})
    for (const double scale : {1.0, 1e-3, 40.0})
      for (const unsigned seed : {1u, 2u}) {
        SCOPED_TRACE("turned " + std::to_string(turn) + ", scaled " + std::to_string(scale) +
                     ", order " + std::to_string(seed));
        const auto s = test::shuffle(placed(pts, turn, scale), seed);
        const DelaunayGraph g = triangulate(s.points, false);
        const auto coarse = noisy::orderAlongCoarseCurve(g, scale);
        ASSERT_TRUE(coarse.has_value());
        EXPECT_EQ(coarse->centroids.size(), 12u);
        const Topology proxy = topology(coarse->centroids.size(), coarse->curve);
        EXPECT_EQ(proxy.components, 1u);
        EXPECT_EQ(proxy.cycles, 0u);
        EXPECT_EQ(test::unshuffle(coarse->edges, s), test::chainEdges(pts.size(), false));
      }
}

TEST(Auto, AHeavilyNoisyClosedCurveOfManySamplesStaysClosed) {
  // 5000 samples of a five-lobed blob, each moved by up to two spacings in x and y. The
  // coarse curve at the first clean radius can come out as one path whose two ends are
  // consecutive clusters; joined, it is the loop it should be.
  constexpr int n = 5000;
  const double pi = 3.14159265358979323846, noise = 2 * 2 * pi * 1.1 / n;
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * pi * i / n, r = 1 + 0.25 * std::sin(5 * t);
    pts.push_back(
        {r * std::cos(t) + noise * jitter(2 * i), r * std::sin(t) + noise * jitter(2 * i + 1)});
  }
  for (const double turn : {0.0, 1.3, 3.9})
    for (const double scale : {1.0, 1e-3, 300.0}) {
      SCOPED_TRACE("turned " + std::to_string(turn) + ", scaled " + std::to_string(scale));
      const Result r = runAuto(test::shuffle(placed(pts, turn, scale), 4).points);
      ASSERT_EQ(r.polylines.size(), 1u);
      EXPECT_TRUE(r.polylines[0].closed);
      EXPECT_EQ(r.polylines[0].indices.size(), pts.size());
    }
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
