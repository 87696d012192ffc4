// Options::stages: every algorithm reports its named stages, from the Delaunay
// triangulation to a last stage whose edges are its result, and each stage's edges are
// what the papers say that step gives, checked here against independent computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "algorithms/stages.hpp"
#include "cli_runner.hpp"
#include "recurve/delaunay_edges.hpp"
#include "recurve/reconstruct.hpp"
#include "registry_params.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::registeredIds;

Result run(const std::vector<Point>& points, const std::string& algorithm, bool stages,
           Params params = {}) {
  Options options;
  options.algorithm = algorithm;
  options.params = std::move(params);
  options.stages = stages;
  return reconstruct(points, options);
}

const Stage* find(const Result& r, const std::string& id) {
  for (const Stage& s : r.stages)
    if (s.id == id) return &s;
  return nullptr;
}

std::vector<std::string> ids(const Result& r) {
  std::vector<std::string> out;
  for (const Stage& s : r.stages) out.push_back(s.id);
  return out;
}

std::set<Edge> asSet(const std::vector<Edge>& edges) { return {edges.begin(), edges.end()}; }

double distance(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Each point's nearest-neighbour distance by brute force (no triangulation involved).
std::vector<double> nearestDistances(const std::vector<Point>& points) {
  std::vector<double> out(points.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j)
      if (i != j) out[i] = std::min(out[i], distance(points[i], points[j]));
  return out;
}

// A closed blob, an open arc, two separate circles and a noisy blob, each shuffled and at
// a scale that is not a power of two (so the stages' mapping back to the caller's frame
// is exercised); jittered a little so no two lengths tie.
std::map<std::string, std::vector<Point>> shapes() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  auto prepare = [&](std::vector<Point> points) {
    for (Point& p : points) p = {37.5 * (p.x + jitter(rng)), 37.5 * (p.y + jitter(rng))};
    return test::shuffle(points, 5).points;
  };
  std::vector<Point> two = test::circle(40, 1, 0, 0);
  for (const Point& p : test::circle(30, 0.6, 3, 0.5)) two.push_back(p);
  return {{"blob", prepare(test::blob(120))},
          {"arc", prepare(test::arc(50, 4.0))},
          {"two", prepare(two)},
          {"noisy", prepare(test::noisyBlob(200, 0.02, 3))}};
}

class StagesOfEveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(StagesOfEveryAlgorithm, StagesRunFromTheDelaunayEdgesToTheResult) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result r = run(points, GetParam(), true);
    ASSERT_GE(r.stages.size(), 2u);
    EXPECT_EQ(r.stages.front().id, "delaunay");
    EXPECT_EQ(r.stages.front().edges, delaunayEdges(points));
    EXPECT_EQ(r.stages.back().edges, r.edges) << "last stage " << r.stages.back().id;
    std::set<std::string> seen;
    for (const Stage& s : r.stages) {
      EXPECT_FALSE(s.id.empty());
      EXPECT_TRUE(seen.insert(s.id).second) << "stage id " << s.id << " twice";
      EXPECT_FALSE(s.caption.empty()) << s.id;
      EXPECT_EQ(s.caption.find('\n'), std::string::npos) << "one line: " << s.id;
      EXPECT_TRUE(std::is_sorted(s.edges.begin(), s.edges.end())) << s.id;
      EXPECT_EQ(std::adjacent_find(s.edges.begin(), s.edges.end()), s.edges.end()) << s.id;
      for (const auto& [a, b] : s.edges) {
        EXPECT_LT(a, b) << s.id;
        EXPECT_LT(b, points.size()) << s.id;
      }
      for (const Circle& c : s.circles) EXPECT_TRUE(std::isfinite(c.radius)) << s.id;
    }
  }
}

TEST_P(StagesOfEveryAlgorithm, OffRecordsNothingAndTheResultIsTheSame) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result off = run(points, GetParam(), false);
    const Result on = run(points, GetParam(), true);
    EXPECT_TRUE(off.stages.empty());
    // otr on the noisy blob gives different edges from one call to the next within a
    // process even with stages off (CGAL's OTR depends on more than its seeded random
    // generator): there is no one result to compare with there.
    if (run(points, GetParam(), false).edges != off.edges) {
      EXPECT_EQ(GetParam(), "otr") << "only otr is known not to repeat itself";
      continue;
    }
    EXPECT_EQ(on.edges, off.edges);
    EXPECT_EQ(on.graphEdges, off.graphEdges);
    EXPECT_EQ(on.warnings, off.warnings);
    EXPECT_EQ(on.proxyEdges, off.proxyEdges);
    ASSERT_EQ(on.proxyPoints.size(), off.proxyPoints.size());
    for (std::size_t i = 0; i < on.proxyPoints.size(); ++i) {
      EXPECT_EQ(on.proxyPoints[i].x, off.proxyPoints[i].x);
      EXPECT_EQ(on.proxyPoints[i].y, off.proxyPoints[i].y);
    }
    ASSERT_EQ(on.polylines.size(), off.polylines.size());
    for (std::size_t k = 0; k < on.polylines.size(); ++k) {
      EXPECT_EQ(on.polylines[k].indices, off.polylines[k].indices);
      EXPECT_EQ(on.polylines[k].closed, off.polylines[k].closed);
    }
  }
}

TEST_P(StagesOfEveryAlgorithm, DegenerateInputsStillEndWithTheResult) {
  const std::vector<std::vector<Point>> inputs = {{},
                                                  {{1, 2}},
                                                  {{0, 0}, {1, 1}},
                                                  {{0, 0}, {1, 1}, {2, 2}, {3, 3}},
                                                  {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 0}}};
  for (const auto& points : inputs) {
    SCOPED_TRACE(points.size());
    const Result r = run(points, GetParam(), true);
    ASSERT_FALSE(r.stages.empty());
    EXPECT_EQ(r.stages.front().edges, delaunayEdges(points));
    EXPECT_EQ(r.stages.back().edges, r.edges);
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, StagesOfEveryAlgorithm, ::testing::ValuesIn(registeredIds()),
                         test::testNameOf);

// ---- the SIG steps (sigdt, sig-connect2d, auto) ------------------------------------------

TEST(SigStages, SpheresAreEachPointsNearestNeighbourCircle) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result r = run(points, "sigdt", true);
    const Stage* spheres = find(r, "spheres");
    ASSERT_NE(spheres, nullptr);
    const std::vector<double> nearest = nearestDistances(points);
    ASSERT_EQ(spheres->circles.size(), points.size());
    // One circle per point, in some order: match them up by centre.
    std::map<std::pair<double, double>, double> radius;
    for (const Circle& c : spheres->circles) radius[{c.centre.x, c.centre.y}] = c.radius;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto it = radius.find({points[i].x, points[i].y});
      ASSERT_NE(it, radius.end()) << "no circle at point " << i;
      EXPECT_NEAR(it->second, nearest[i], 1e-12 * nearest[i]) << i;
    }
    EXPECT_TRUE(spheres->edges.empty());
  }
}

// The paper's SIG ∩ DT: Delaunay edges pq whose closed spheres of influence (radius the
// nearest-neighbour distance) intersect, |pq| <= r_p + r_q, found here by brute force.
std::set<Edge> sigIntersectDelaunay(const std::vector<Point>& points) {
  const std::vector<double> r = nearestDistances(points);
  std::set<Edge> out;
  for (const auto& [a, b] : delaunayEdges(points))
    if (distance(points[a], points[b]) <= (r[a] + r[b]) * (1 + 1e-9)) out.insert({a, b});
  return out;
}

TEST(SigStages, SigStageIsTheSigRestrictedToTheDelaunayEdges) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const std::set<Edge> expected = sigIntersectDelaunay(points);
    for (const char* algorithm : {"sigdt", "sig-connect2d", "auto"}) {
      SCOPED_TRACE(algorithm);
      const Result r = run(points, algorithm, true);
      const Stage* sig = find(r, "sig");
      ASSERT_NE(sig, nullptr);
      EXPECT_EQ(asSet(sig->edges), expected);
    }
  }
}

std::vector<std::size_t> degrees(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::size_t> out(n, 0);
  for (const auto& [a, b] : edges) ++out[a], ++out[b];
  return out;
}

TEST(SigStages, LeafEliminationOnlyAddsAndDegreeReductionOnlyRemovesPastTwo) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    for (const char* algorithm : {"sigdt", "sig-connect2d"}) {
      SCOPED_TRACE(algorithm);
      const Result r = run(points, algorithm, true);
      const Stage *sig = find(r, "sig"), *leaves = find(r, "leaves"), *reduced = find(r, "degrees");
      ASSERT_TRUE(sig && leaves && reduced);
      const std::set<Edge> before = asSet(sig->edges), added = asSet(leaves->edges),
                           kept = asSet(reduced->edges);
      EXPECT_TRUE(std::includes(added.begin(), added.end(), before.begin(), before.end()));
      EXPECT_TRUE(std::includes(added.begin(), added.end(), kept.begin(), kept.end()));
      const auto degree = degrees(points.size(), reduced->edges);
      for (const auto& [a, b] : reduced->edges)
        EXPECT_FALSE(degree[a] > 2 && degree[b] > 2) << "edge " << a << "-" << b << " kept";
      if (std::string(algorithm) == "sig-connect2d") {
        // The paper's rule closes every end: no point is left with fewer than two edges.
        for (const std::size_t d : degrees(points.size(), leaves->edges)) EXPECT_GE(d, 2u);
      }
    }
  }
}

std::size_t components(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::uint32_t> parent(n);
  for (std::uint32_t v = 0; v < n; ++v) parent[v] = v;
  auto root = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::size_t count = n;
  for (const auto& [a, b] : edges)
    if (root(a) != root(b)) parent[root(a)] = root(b), --count;
  return count;
}

TEST(SigStages, SigConnect2dConnectsClosesInflatesAndSculptsInABoundedNumberOfStages) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result r = run(points, "sig-connect2d", true);
    const Stage *degreesStage = find(r, "degrees"), *connect = find(r, "connect"),
                *close = find(r, "close");
    ASSERT_TRUE(degreesStage && connect && close);
    EXPECT_EQ(components(points.size(), connect->edges), 1u);
    const std::set<Edge> before = asSet(degreesStage->edges), joined = asSet(connect->edges);
    EXPECT_TRUE(std::includes(joined.begin(), joined.end(), before.begin(), before.end()));
    EXPECT_EQ(close->edges, r.graphEdges);
    std::size_t inflateSnapshots = 0, sculptSnapshots = 0;
    for (const Stage& s : r.stages) {
      inflateSnapshots += s.id.rfind("inflate-", 0) == 0;
      sculptSnapshots += s.id.rfind("sculpt-", 0) == 0;
    }
    EXPECT_LE(inflateSnapshots, LoopSnapshots::kParts - 1);
    EXPECT_LE(sculptSnapshots, LoopSnapshots::kParts - 1);
    EXPECT_EQ(r.stages.back().id, "sculpt");
    EXPECT_LE(r.stages.size(), 20u);
  }
  // The noisy blob needs both loops: its snapshots show the region changing.
  const Result noisy = run(shapes().at("noisy"), "sig-connect2d", true);
  const Stage* firstSculpt = find(noisy, "sculpt-1");
  ASSERT_NE(firstSculpt, nullptr) << "sculpting should take several steps on noisy samples";
  EXPECT_NE(firstSculpt->edges, noisy.edges);
}

TEST(LoopSnapshotsTest, AFewEvenlySpacedSnapshotsWhateverTheLength) {
  for (std::size_t total = 0; total <= 200; ++total) {
    LoopSnapshots loop(total);
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < total; ++i)
      if (loop.step()) at.push_back(loop.done());
    EXPECT_LE(at.size(), LoopSnapshots::kParts - 1) << total;
    for (const std::size_t s : at) EXPECT_LT(s, total);
    if (total >= LoopSnapshots::kParts) {
      ASSERT_EQ(at.size(), LoopSnapshots::kParts - 1) << total;
      for (std::size_t k = 0; k < at.size(); ++k)
        EXPECT_EQ(at[k], (k + 1) * total / LoopSnapshots::kParts);
    }
  }
}

// ---- CNCUR --------------------------------------------------------------------------------

// Each point's two shortest Delaunay edges, from delaunayEdges() (no ties in these shapes).
std::set<Edge> twoShortest(const std::vector<Point>& points) {
  std::vector<std::vector<std::pair<double, Edge>>> around(points.size());
  for (const Edge& e : delaunayEdges(points)) {
    const double d = distance(points[e.first], points[e.second]);
    around[e.first].push_back({d, e});
    around[e.second].push_back({d, e});
  }
  std::set<Edge> out;
  for (auto& list : around) {
    std::sort(list.begin(), list.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(2, list.size()); ++k)
      out.insert(list[k].second);
  }
  return out;
}

TEST(CncurStages, TwoShortestEdgesPerPointThenDeltaPruning) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result closed = run(points, "cncur", true);
    EXPECT_EQ(ids(closed), (std::vector<std::string>{"delaunay", "two-shortest"}));
    EXPECT_EQ(asSet(closed.stages[1].edges), twoShortest(points));

    const Result open = run(points, "cncur", true, {{"delta", 1.8}});
    EXPECT_EQ(ids(open), (std::vector<std::string>{"delaunay", "two-shortest", "delta"}));
    EXPECT_EQ(open.stages[1].edges, closed.stages[1].edges);
    const std::set<Edge> all = asSet(open.stages[1].edges), pruned = asSet(open.stages[2].edges);
    EXPECT_TRUE(std::includes(all.begin(), all.end(), pruned.begin(), pruned.end()));
    if (name == "arc") {
      EXPECT_LT(pruned.size(), all.size()) << "δ opens the arc's ends";
    }
  }
}

// ---- crust -------------------------------------------------------------------------------

TEST(CrustStages, VoronoiVerticesAreTheDelaunayCircumcentres) {
  for (const auto& [name, points] : shapes()) {
    SCOPED_TRACE(name);
    const Result r = run(points, "crust", true);
    EXPECT_EQ(ids(r), (std::vector<std::string>{"delaunay", "voronoi", "crust"}));
    const Stage& voronoi = r.stages[1];
    // One Voronoi vertex per finite Delaunay triangle: T = E - V + 1 (Euler).
    const std::size_t edges = delaunayEdges(points).size();
    EXPECT_EQ(voronoi.points.size(), edges - points.size() + 1);
    // Each is the centre of an empty circle through three samples.
    for (const Point& v : voronoi.points) {
      std::vector<double> d;
      for (const Point& p : points) d.push_back(distance(v, p));
      std::sort(d.begin(), d.end());
      EXPECT_NEAR(d[1], d[0], 1e-6 * d[0]);
      EXPECT_NEAR(d[2], d[0], 1e-6 * d[0]);
    }
  }
}

// ---- auto --------------------------------------------------------------------------------

TEST(AutoStages, TheCrossingsStageHasTheEdgesThatCrossBetweenSamples) {
  // Two segments crossing at 70 degrees with no sample at the crossing: the stage after the
  // open ends puts in the two edges that cross there (caller indices 7-8 and 23-24), and
  // says so; before it no two edges cross.
  std::vector<Point> points;
  for (int i = -8; i < 8; ++i) points.push_back({i + 0.5, 0});
  const double c = std::cos(70 * 3.14159265358979323846 / 180),
               s = std::sin(70 * 3.14159265358979323846 / 180);
  for (int i = -8; i < 8; ++i) points.push_back({0.8 * (i + 0.3) * c, 0.8 * (i + 0.3) * s});
  const Result r = run(points, "auto", true);
  const Stage *caps = find(r, "caps"), *crossings = find(r, "crossings");
  ASSERT_TRUE(caps && crossings);
  EXPECT_NE(crossings->caption.find(": 1 found"), std::string::npos) << crossings->caption;
  auto has = [](const Stage& stage, Edge e) {
    return std::find(stage.edges.begin(), stage.edges.end(), e) != stage.edges.end();
  };
  for (const Edge& e : {Edge{7, 8}, Edge{23, 24}}) {
    EXPECT_FALSE(has(*caps, e));
    EXPECT_TRUE(has(*crossings, e));
  }
  EXPECT_EQ(ids(r).back(), "regions");
}

TEST(AutoStages, TheRepairsStageMarksTheEndsOfEachGapItCloses) {
  // A circle of 40 even samples with sample 0 left out, and a sample added half a spacing
  // inside each end of the gap: the clean rule leaves the gap between caller indices 0 and
  // 38 open and the gap repair closes it, so the repairs stage has that one edge more than
  // the crossings stage, and marks its two ends.
  const double pi = 3.14159265358979323846, step = 2 * pi / 40;
  std::vector<Point> pts;
  for (int i = 1; i < 40; ++i) pts.push_back({std::cos(i * step), std::sin(i * step)});
  for (const double t : {1.5 * step, 38.5 * step}) pts.push_back({std::cos(t), std::sin(t)});
  const Result r = run(pts, "auto", true);
  const Stage *crossings = find(r, "crossings"), *repairs = find(r, "repairs");
  ASSERT_TRUE(crossings && repairs);
  std::vector<Edge> added;
  const std::set<Edge> before = asSet(crossings->edges);
  for (const Edge& e : repairs->edges)
    if (!before.count(e)) added.push_back(e);
  EXPECT_EQ(added, (std::vector<Edge>{{0, 38}}));
  std::set<std::pair<double, double>> marked;
  for (const Point& p : repairs->points) marked.insert({p.x, p.y});
  EXPECT_EQ(repairs->points.size(), 2u);
  EXPECT_EQ(marked,
            (std::set<std::pair<double, double>>{{pts[0].x, pts[0].y}, {pts[38].x, pts[38].y}}));
  EXPECT_NE(repairs->caption.find("1 gaps"), std::string::npos) << repairs->caption;

  // A clean closed curve needs no gap closed: nothing is marked.
  EXPECT_TRUE(find(run(shapes().at("blob"), "auto", true), "repairs")->points.empty());
}

TEST(AutoStages, RegionsMarkTheNoisySamplesAndTheProxyIsTheResultsProxy) {
  const auto all = shapes();
  const Result clean = run(all.at("blob"), "auto", true);
  const Stage* cleanRegions = find(clean, "regions");
  ASSERT_NE(cleanRegions, nullptr);
  EXPECT_TRUE(cleanRegions->points.empty());
  EXPECT_EQ(clean.stages.back().id, "regions");
  EXPECT_EQ(find(clean, "proxy"), nullptr);

  const Result noisy = run(all.at("noisy"), "auto", true);
  const Stage *regions = find(noisy, "regions"), *proxy = find(noisy, "proxy");
  ASSERT_TRUE(regions && proxy);
  EXPECT_FALSE(regions->points.empty());
  // The clean rule's edges, which the noisy region's samples then leave for the proxy.
  EXPECT_EQ(regions->edges, find(noisy, "caps")->edges);
  ASSERT_EQ(proxy->points.size(), noisy.proxyPoints.size());
  for (std::size_t i = 0; i < proxy->points.size(); ++i) {
    EXPECT_DOUBLE_EQ(proxy->points[i].x, noisy.proxyPoints[i].x);
    EXPECT_DOUBLE_EQ(proxy->points[i].y, noisy.proxyPoints[i].y);
  }
  EXPECT_EQ(proxy->circles.size(), proxy->points.size());

  // denoise = 2 treats every sample as noisy.
  const auto& points = all.at("noisy");
  const Result everywhere = run(points, "auto", true, {{"denoise", 2}});
  EXPECT_EQ(find(everywhere, "regions")->points.size(), points.size());
  const Result never = run(points, "auto", true, {{"denoise", 0}});
  EXPECT_TRUE(find(never, "regions")->points.empty());
}

// ---- the CLI -----------------------------------------------------------------------------

// The text of the JSON array that follows `"key":` from `from` on (brackets balanced).
std::string arrayAfter(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::size_t at = json.find("\"" + key + "\":", from);
  if (at == std::string::npos) return "";
  const std::size_t start = json.find('[', at);
  int depth = 0;
  for (std::size_t i = start; i < json.size(); ++i) {
    depth += json[i] == '[' ? 1 : json[i] == ']' ? -1 : 0;
    if (depth == 0) return json.substr(start, i - start + 1);
  }
  return "";
}

TEST(CliStages, JsonWithStagesListsThemAndTheLastIsTheResult) {
  std::string text;
  const auto all = shapes();  // the range below must not point into a temporary
  for (const Point& p : all.at("arc"))
    text += std::to_string(p.x) + " " + std::to_string(p.y) + "\n";
  const std::string file = test::writeTemp("stages-arc.xy", text);
  const auto withStages =
      test::runCli("reconstruct --algorithm sigdt --format json --stages " + file);
  ASSERT_EQ(withStages.status, 0) << withStages.out;
  const std::string& json = withStages.out;
  std::vector<std::string> found;
  for (std::size_t at = json.find("{\"id\":\""); at != std::string::npos;
       at = json.find("{\"id\":\"", at + 1)) {
    const std::size_t start = at + 7;
    found.push_back(json.substr(start, json.find('"', start) - start));
  }
  EXPECT_EQ(found,
            (std::vector<std::string>{"delaunay", "spheres", "sig", "leaves", "degrees", "caps"}));
  EXPECT_NE(json.find("\"caption\":\"SIG ∩ Delaunay"), std::string::npos);
  const std::string resultEdges = arrayAfter(json, "edges");
  const std::string lastStageEdges = arrayAfter(json, "edges", json.rfind("{\"id\":\""));
  EXPECT_FALSE(resultEdges.empty());
  EXPECT_EQ(lastStageEdges, resultEdges);
  // The spheres stage writes one [x, y, r] per point.
  const std::string circles = arrayAfter(json, "circles", json.find("{\"id\":\"spheres\""));
  EXPECT_EQ(std::count(circles.begin(), circles.end(), '['), 1 + 50);

  const auto plain = test::runCli("reconstruct --algorithm sigdt --format json " + file);
  ASSERT_EQ(plain.status, 0);
  EXPECT_EQ(plain.out.find("\"stages\""), std::string::npos);
  EXPECT_EQ(arrayAfter(plain.out, "edges"), resultEdges);

  const auto wrongFormat = test::runCli("reconstruct --format edges --stages " + file);
  EXPECT_EQ(wrongFormat.status, 64);
  EXPECT_NE(wrongFormat.out.find("--stages needs --format json"), std::string::npos);
}

}  // namespace
}  // namespace recurve
