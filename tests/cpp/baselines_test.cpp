// The classic baselines (crust, NN-crust, OTR, alpha shape): their known behaviour on
// clean and noisy curves, their documented failure modes, and robustness on degenerate
// and real input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::chainEdges;

const char* const kBaselines[] = {"crust", "nn-crust", "otr", "alpha"};

Result run(const std::string& algorithm, const std::vector<Point>& points, Params params = {}) {
  Options o;
  o.algorithm = algorithm;
  o.params = std::move(params);
  return reconstruct(points, o);
}

std::vector<std::size_t> degrees(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::size_t> degree(n, 0);
  for (auto [a, b] : edges) ++degree[a], ++degree[b];
  return degree;
}

double distanceToSegment(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A unit circle with Gaussian radial noise, in shuffled order.
std::vector<Point> noisyCircle(std::size_t n, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Point> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 1 + noise(rng);
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return test::shuffle(pts, seed).points;
}

// The points times 2^exponent (about 1e149 for 495).
std::vector<Point> scaled(const std::vector<Point>& points, int exponent) {
  std::vector<Point> out;
  for (const Point& p : points)
    out.push_back({std::ldexp(p.x, exponent), std::ldexp(p.y, exponent)});
  return out;
}

// The invariants every Result promises: indices in range, first < second, sorted, unique.
void expectWellFormed(const Result& r, std::size_t n, const std::string& context) {
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    const auto [a, b] = r.edges[i];
    ASSERT_LT(b, n) << context;
    ASSERT_LT(a, b) << context << ": self-loop or unordered edge";
    if (i > 0) {
      ASSERT_LT(r.edges[i - 1], r.edges[i]) << context << ": unsorted or duplicate edge";
    }
  }
  EXPECT_EQ(r.stats.edges, r.edges.size()) << context;
  EXPECT_EQ(r.stats.points, n) << context;
}

// ---- crust ----------------------------------------------------------------------------

TEST(Crust, DenseShuffledCircleIsExact) {
  const auto s = test::shuffle(test::circle(200), 3);
  const Result r = run("crust", s.points);
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(200, true));
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
}

TEST(Crust, DenseShuffledEllipseIsExact) {
  const auto s = test::shuffle(test::ellipse(300, 2.0, 1.0), 8);
  EXPECT_EQ(test::unshuffle(run("crust", s.points).edges, s), chainEdges(300, true));
}

TEST(Crust, RightTriangleLosesTheEdgeThroughItsVoronoiVertex) {
  // The circumcentre of a right triangle is the midpoint of its hypotenuse, which cuts
  // the hypotenuse out of the Delaunay triangulation of samples plus Voronoi vertices.
  const Result r = run("crust", {{0, 0}, {1, 0}, {0, 1}});
  EXPECT_EQ(r.edges, (std::vector<Edge>{{0, 1}, {0, 2}}));
}

// ---- NN-crust -------------------------------------------------------------------------

TEST(NnCrust, DenseShuffledClosedCurveIsExact) {
  const auto s = test::shuffle(test::blob(300), 6);
  EXPECT_EQ(test::unshuffle(run("nn-crust", s.points).edges, s), chainEdges(300, true));
  const auto e = test::shuffle(test::ellipse(300, 2.0, 1.0), 4);
  EXPECT_EQ(test::unshuffle(run("nn-crust", e.points).edges, e), chainEdges(300, true));
}

TEST(NnCrust, OpenArcEndsJoinAcrossTheGap) {
  // Dey and Kumar's guarantee is for closed curves. At an open arc's end every sample on
  // the far side of the first edge qualifies as a half neighbour, so each end also takes
  // the chord to the other end and the three-quarter arc comes back closed.
  const std::size_t n = 90;
  const auto s = test::shuffle(test::arc(n, 1.5 * M_PI), 5);
  const auto edges = test::unshuffle(run("nn-crust", s.points).edges, s);
  auto expected = chainEdges(n, false);
  expected.insert({0, static_cast<std::uint32_t>(n - 1)});
  EXPECT_EQ(edges, expected);
}

TEST(NnCrust, SemicircleEndsStayOpenBecauseNothingLiesBehindThem) {
  // The same rule leaves an end alone when no sample lies 90 degrees or more away from
  // its first edge, as at the ends of a half circle.
  const std::size_t n = 60;
  const auto s = test::shuffle(test::arc(n, M_PI), 5);
  EXPECT_EQ(test::unshuffle(run("nn-crust", s.points).edges, s), chainEdges(n, false));
}

// ---- OTR ------------------------------------------------------------------------------

TEST(Otr, NoisyCircleBecomesOneClosedPolygonNearTheCircle) {
  // The bounds below are in terms of the tolerance, so it is set here rather than left to
  // the default: 0.03 keeps them as tight as when this was the default.
  const auto pts = noisyCircle(400, 0.01, 1);
  const Result r = run("otr", pts, {{"tolerance", 0.03}});
  ASSERT_EQ(r.polylines.size(), 1u);
  const Polyline& line = r.polylines[0];
  EXPECT_TRUE(line.closed);
  EXPECT_GE(line.indices.size(), 8u);
  // A simplification: most samples are dropped, the rest are joined in order around the
  // centre (the polygon winds once).
  EXPECT_LT(line.indices.size(), pts.size() / 4);
  double winding = 0;
  for (std::size_t k = 0; k < line.indices.size(); ++k) {
    const Point& a = pts[line.indices[k]];
    const Point& b = pts[line.indices[(k + 1) % line.indices.size()]];
    winding += std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
  }
  EXPECT_NEAR(std::abs(winding), 2 * M_PI, 1e-9);
  // The tolerance bounds the transport cost per sample, and a sample's distance to the
  // polygon is at most its transport distance, so the RMS distance stays under the
  // tolerance (0.03 of the diagonal, 2.83 here). The polygon itself stays near the circle.
  const double tolerance = 0.03 * 2 * std::sqrt(2.0);
  double sumSquares = 0, farthestSample = 0, farthestEdgePoint = 0;
  for (const Point& p : pts) {
    double nearest = INFINITY;
    for (auto [a, b] : r.edges) nearest = std::min(nearest, distanceToSegment(p, pts[a], pts[b]));
    sumSquares += nearest * nearest;
    farthestSample = std::max(farthestSample, nearest);
  }
  for (auto [a, b] : r.edges) {
    for (double t = 0; t <= 1; t += 0.125) {
      const Point q{pts[a].x + t * (pts[b].x - pts[a].x), pts[a].y + t * (pts[b].y - pts[a].y)};
      farthestEdgePoint = std::max(farthestEdgePoint, std::abs(std::hypot(q.x, q.y) - 1));
    }
  }
  const double rms = std::sqrt(sumSquares / static_cast<double>(pts.size()));
  EXPECT_LT(rms, tolerance) << line.indices.size() << " vertices";
  EXPECT_LT(farthestSample, 2 * tolerance) << line.indices.size() << " vertices";
  EXPECT_LT(farthestEdgePoint, 2 * tolerance) << line.indices.size() << " vertices";
}

TEST(Otr, LargerToleranceGivesACoarserPolygon) {
  const auto pts = noisyCircle(400, 0.01, 2);
  const Result fine = run("otr", pts, {{"tolerance", 0.02}});
  const Result coarse = run("otr", pts, {{"tolerance", 0.08}});
  EXPECT_GT(coarse.edges.size(), 2u);
  EXPECT_LT(coarse.edges.size(), fine.edges.size());
}

TEST(Otr, DefaultToleranceJoinsSparseSamples) {
  // 36 points around a circle, spaced 1/16 of the bounding-box diagonal apart like the
  // dataset's sparse cases: the default tolerance gives one closed polygon through some
  // of them, where the former default 0.03 left every point unconnected.
  std::vector<Point> pts;
  for (int i = 0; i < 36; ++i) pts.push_back({std::cos(M_PI * i / 18), std::sin(M_PI * i / 18)});
  const Result r = run("otr", pts);
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
  EXPECT_GE(r.polylines[0].indices.size(), 6u);
  EXPECT_TRUE(run("otr", pts, {{"tolerance", 0.03}}).edges.empty());
}

TEST(Otr, ToleranceBelowTheSpacingLeavesPointsUnconnected) {
  // Joining two samples transports mass over about the sample spacing, so a tolerance far
  // below it allows no collapse and every point stays an isolated output vertex.
  const auto pts = noisyCircle(400, 0.01, 3);
  EXPECT_TRUE(run("otr", pts, {{"tolerance", 0.0005}}).edges.empty());
}

TEST(Otr, OutputIndicesRefersToFirstOccurrencesOfDuplicates) {
  auto pts = noisyCircle(200, 0.005, 4);
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; i += 3) pts.push_back(pts[i]);
  const Result r = run("otr", pts);
  EXPECT_FALSE(r.edges.empty());
  for (auto [a, b] : r.edges) {
    EXPECT_LT(a, n);
    EXPECT_LT(b, n);
  }
}

// ---- alpha shape ----------------------------------------------------------------------

TEST(Alpha, OptimalAlphaOnADenseCircleIsTheCircle) {
  const auto s = test::shuffle(test::circle(200), 9);
  const Result r = run("alpha", s.points);
  EXPECT_EQ(test::unshuffle(r.edges, s), chainEdges(200, true));
}

TEST(Alpha, TooSmallAlphaGivesNoBoundary) {
  // Spacing is 2 pi / 200 = 0.031 on a circle of diagonal 2.83: a disc of radius 0.001 x
  // diagonal fits no Delaunay triangle, so nothing is solid.
  const auto pts = test::circle(200);
  EXPECT_TRUE(run("alpha", pts, {{"alpha", 0.001}}).edges.empty());
}

TEST(Alpha, SmallerAlphaKeepsFewerEdgesThanTheOptimum) {
  // On a noisy ring the optimal alpha gives the ring's outline; a smaller disc only fits
  // some triangles, so the solid part and its boundary shrink.
  const auto pts = noisyCircle(300, 0.01, 5);
  const Result optimal = run("alpha", pts);
  const Result small = run("alpha", pts, {{"alpha", 0.004}});
  EXPECT_LT(small.edges.size(), optimal.edges.size());
}

// Crossing number of a ray to +x against every boundary edge: inside the region the
// edges bound, holes included.
bool insideBoundary(const Point& p, const std::vector<Point>& pts, const std::vector<Edge>& edges) {
  bool inside = false;
  for (auto [i, j] : edges) {
    const Point &a = pts[i], &b = pts[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

// Samples that are neither on the boundary nor inside the region it bounds.
std::size_t samplesOutside(const std::vector<Point>& pts, const Result& r) {
  const auto degree = degrees(pts.size(), r.edges);
  std::size_t outside = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (degree[i] == 0 && !insideBoundary(pts[i], pts, r.edges)) ++outside;
  }
  return outside;
}

TEST(Alpha, BoundaryIsAUnionOfCyclesEnclosingEverySampleFromTheOptimumOn) {
  const auto pts = noisyCircle(300, 0.02, 6);
  // Every vertex of a regularized boundary has even degree.
  for (double alpha : {0.01, 0.03, 0.1}) {
    const Result r = run("alpha", pts, {{"alpha", alpha}});
    for (std::size_t d : degrees(pts.size(), r.edges)) EXPECT_EQ(d % 2, 0u) << alpha;
  }
  // CGAL's optimal alpha is the smallest at which every sample is on or inside the shape.
  EXPECT_EQ(samplesOutside(pts, run("alpha", pts)), 0u);
  EXPECT_GT(samplesOutside(pts, run("alpha", pts, {{"alpha", 0.01}})), 0u);
  // A disc much larger than the ring fits every triangle but slivers along the hull: one
  // outline around everything.
  const Result filled = run("alpha", pts, {{"alpha", 5}});
  ASSERT_EQ(filled.polylines.size(), 1u);
  EXPECT_TRUE(filled.polylines[0].closed);
  EXPECT_EQ(samplesOutside(pts, filled), 0u);
}

// ---- all four -------------------------------------------------------------------------

TEST(Baselines, AreRegisteredWithTheirParameters) {
  std::map<std::string, std::vector<std::string>> params;
  for (const auto& info : algorithms()) {
    for (const auto& p : info.params) params[info.id].push_back(p.name);
    params[info.id];
  }
  EXPECT_EQ(params.at("crust"), std::vector<std::string>{});
  EXPECT_EQ(params.at("nn-crust"), std::vector<std::string>{});
  EXPECT_EQ(params.at("otr"), (std::vector<std::string>{"tolerance", "relevance"}));
  EXPECT_EQ(params.at("alpha"), std::vector<std::string>{"alpha"});
}

TEST(Baselines, SurviveDegenerateInput) {
  std::vector<Point> collinear, nearlyCollinear, oneDuplicated(20, {0.5, -2});
  for (int i = 0; i < 40; ++i) {
    collinear.push_back({0.25 * i, -0.5 * i});
    nearlyCollinear.push_back({1.0 * i, 1e-12 * (i % 3)});
  }
  auto circleWithDuplicates = test::circle(60);
  for (int i = 0; i < 60; i += 2) circleWithDuplicates.push_back(circleWithDuplicates[i]);
  const auto huge = scaled(test::blob(100), 495), tiny = scaled(test::blob(100), -495);
  const std::vector<std::pair<std::string, std::vector<Point>>> cases{
      {"empty", {}},
      {"one point", {{1, 2}}},
      {"two points", {{0, 0}, {1, 0}}},
      {"two equal points", {{3, 3}, {3, 3}}},
      {"collinear", collinear},
      {"nearly collinear", nearlyCollinear},
      {"one point repeated", oneDuplicated},
      {"circle with duplicates", circleWithDuplicates},
      {"huge coordinates", huge},
      {"tiny coordinates", tiny},
  };
  for (const char* algorithm : kBaselines) {
    for (const auto& [name, pts] : cases) {
      const std::string context = std::string(algorithm) + " on " + name;
      try {
        expectWellFormed(run(algorithm, pts), pts.size(), context);
      } catch (const Error& e) {
        ADD_FAILURE() << context << ": " << e.what();
      }
    }
  }
}

TEST(Baselines, ResultsDoNotDependOnTheUnitOfLength) {
  // Scaling by 2^k is exact, so any difference comes from overflow or underflow inside.
  const auto s = test::shuffle(test::blob(200), 12);
  for (const char* algorithm : kBaselines) {
    const Result reference = run(algorithm, s.points);
    EXPECT_FALSE(reference.edges.empty()) << algorithm;
    for (int exponent : {-495, -40, 40, 495}) {
      EXPECT_EQ(run(algorithm, scaled(s.points, exponent)).edges, reference.edges)
          << algorithm << " scaled by 2^" << exponent;
    }
  }
}

TEST(Baselines, TwoPointsAndCollinearInputBehaveAsDocumented) {
  // Without triangles there are no Voronoi vertices, so crust keeps the Delaunay path;
  // NN-crust finds the path too; an alpha shape of collinear points has no area.
  std::vector<Point> line;
  for (int i = 0; i < 12; ++i) line.push_back({2.0 * i, 1.0 * i});
  const auto s = test::shuffle(line, 1);
  for (const char* algorithm : {"crust", "nn-crust"}) {
    EXPECT_EQ(test::unshuffle(run(algorithm, s.points).edges, s), chainEdges(12, false))
        << algorithm;
    EXPECT_EQ(run(algorithm, {{0, 0}, {1, 0}}).edges, (std::vector<Edge>{{0, 1}})) << algorithm;
  }
  const Result alpha = run("alpha", line);
  EXPECT_TRUE(alpha.edges.empty());
  EXPECT_FALSE(alpha.warnings.empty());
}

TEST(Baselines, DuplicatesAreReportedAsTheirFirstOccurrence) {
  auto pts = test::circle(150);
  const std::size_t n = pts.size();
  pts.push_back(pts[7]);
  pts.push_back(pts[100]);
  for (const char* algorithm : {"crust", "nn-crust", "alpha"}) {
    const Result r = run(algorithm, pts);
    EXPECT_EQ(r.stats.duplicatesMerged, 2u) << algorithm;
    EXPECT_EQ(std::set<Edge>(r.edges.begin(), r.edges.end()), chainEdges(n, true)) << algorithm;
  }
}

TEST(Baselines, ParametersOutOfRangeAreErrors) {
  const auto pts = test::circle(20);
  EXPECT_THROW(run("otr", pts, {{"tolerance", -1}}), Error);
  EXPECT_THROW(run("otr", pts, {{"relevance", 0}}), Error);
  EXPECT_THROW(run("alpha", pts, {{"alpha", -0.1}}), Error);
  EXPECT_THROW(run("crust", pts, {{"delta", 2}}), Error);
}

TEST(Baselines, RealPointSetsGiveWellFormedResults) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RECURVE_REAL_DATA)) {
    const auto ext = entry.path().extension();
    if (ext != ".txt" && ext != ".xy") continue;
    std::ifstream in(entry.path());
    const std::vector<Point> pts = parsePoints(in).points;
    ASSERT_GT(pts.size(), 100u) << entry.path();
    ++files;
    for (const char* algorithm : kBaselines) {
      const std::string context =
          std::string(algorithm) + " on " + entry.path().filename().string();
      const Result r = run(algorithm, pts);
      expectWellFormed(r, pts.size(), context);
      EXPECT_FALSE(r.edges.empty()) << context;
      const auto degree = degrees(pts.size(), r.edges);
      if (std::string(algorithm) == "nn-crust") {
        // Every point keeps at least its nearest-neighbour edge.
        EXPECT_EQ(std::count(degree.begin(), degree.end(), 0u), 0) << context;
      }
      if (std::string(algorithm) == "alpha") {
        for (std::size_t d : degree) EXPECT_EQ(d % 2, 0u) << context;
      }
    }
  }
  EXPECT_GE(files, 16u);
}

// Two lines of 201 points crossing near their middles: OTR collapses every edge along a
// line for free, and the vertices left on one line fan out to the other's samples, so
// its work grows as about n^3. It stops at its work budget with a message instead of
// running for minutes (hours at the CLI's 5,000 points).
std::vector<Point> crossingLines(int perLine) {
  std::vector<Point> pts;
  for (int i = 0; i < perLine; ++i) {
    const double t = -1 + 2.0 * i / (perLine - 1);
    pts.push_back({t, 0.3 * t});
    pts.push_back({0.3 * t + 0.001, -t});
  }
  return pts;
}

TEST(Otr, CrossingLinesStopAtTheWorkBudget) {
  try {
    run("otr", crossingLines(201));
    FAIL() << "expected OTR to refuse";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("work budget"), std::string::npos) << e.what();
  }
}

TEST(Otr, CurvesAndGridsStayWithinTheBudget) {
  EXPECT_NO_THROW(run("otr", test::circle(2000)));
  std::vector<Point> grid;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) grid.push_back({double(i), double(j)});
  EXPECT_NO_THROW(run("otr", grid));
  // Short crossing lines are slow per point but small.
  EXPECT_NO_THROW(run("otr", crossingLines(60)));
}

}  // namespace
}  // namespace recurve
