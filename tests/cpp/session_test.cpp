// The incremental Session: after every edit its result must be reconstruct() of the live
// points in ascending id order (mapped to ids), and changes() must be the exact difference
// between the edge sets of two calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "recurve/delaunay_edges.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"
#include "shapes.hpp"

namespace recurve {

// Names the parameterised cases in gtest's output.
void PrintTo(const Options& options, std::ostream* out) {
  *out << options.algorithm;
  for (const auto& [key, value] : options.params) *out << " " << key << "=" << value;
}

namespace {

Options algorithm(const std::string& id, Params params = {}) {
  Options o;
  o.algorithm = id;
  o.params = std::move(params);
  return o;
}

// What the registry says of the algorithm `id`.
bool isIncremental(const std::string& id) {
  for (const AlgorithmInfo& info : algorithms())
    if (info.id == id) return info.incremental;
  ADD_FAILURE() << "no algorithm " << id;
  return false;
}

std::string describe(const std::vector<Edge>& edges) {
  std::ostringstream out;
  for (const auto& [a, b] : edges) out << a << "-" << b << " ";
  return out.str();
}

std::vector<Edge> edgeList(std::initializer_list<Edge> edges) { return edges; }

// Compares the session with a fresh reconstruct() (and delaunayEdges()) of its points.
::testing::AssertionResult matchesFromScratch(Session& s) {
  const std::vector<PointId> ids = s.ids();
  std::vector<Point> points;
  for (const PointId id : ids) points.push_back(s.point(id));
  Result expected = reconstruct(points, s.options());
  for (Edge& e : expected.edges) e = {ids[e.first], ids[e.second]};
  for (Edge& e : expected.graphEdges) e = {ids[e.first], ids[e.second]};
  for (Polyline& line : expected.polylines)
    for (std::uint32_t& i : line.indices) i = ids[i];
  std::vector<Edge> delaunay = delaunayEdges(points);
  for (Edge& e : delaunay) e = {ids[e.first], ids[e.second]};
  std::sort(delaunay.begin(), delaunay.end());

  const Result got = s.result();
  if (s.delaunayEdges() != delaunay)
    return ::testing::AssertionFailure()
           << "Delaunay edges differ: session " << describe(s.delaunayEdges()) << "\nfrom scratch "
           << describe(delaunay);
  if (got.edges != expected.edges)
    return ::testing::AssertionFailure() << "edges differ: session " << describe(got.edges)
                                         << "\nfrom scratch " << describe(expected.edges);
  if (got.graphEdges != expected.graphEdges)
    return ::testing::AssertionFailure() << "intermediate graphs differ";
  if (got.polylines.size() != expected.polylines.size())
    return ::testing::AssertionFailure() << "polyline counts differ";
  for (std::size_t k = 0; k < got.polylines.size(); ++k) {
    if (got.polylines[k].indices != expected.polylines[k].indices ||
        got.polylines[k].closed != expected.polylines[k].closed)
      return ::testing::AssertionFailure() << "polyline " << k << " differs";
  }
  if (got.stats.points != expected.stats.points ||
      got.stats.duplicatesMerged != expected.stats.duplicatesMerged ||
      got.stats.edges != expected.stats.edges || got.stats.curves != expected.stats.curves)
    return ::testing::AssertionFailure() << "stats differ";
  if (got.warnings != expected.warnings) return ::testing::AssertionFailure() << "warnings differ";
  std::vector<PointId> outliers;
  for (const std::uint32_t i : expected.outliers) outliers.push_back(ids[i]);
  if (got.outliers != outliers)
    return ::testing::AssertionFailure() << "outliers differ: session " << got.outliers.size()
                                         << ", from scratch " << outliers.size();
  if (got.proxyPoints.size() != expected.proxyPoints.size() ||
      got.proxyEdges != expected.proxyEdges)
    return ::testing::AssertionFailure() << "proxies differ";
  return ::testing::AssertionSuccess();
}

// Applies the changes to what the caller knew and checks they were consistent with it.
::testing::AssertionResult applyChanges(const EdgeChanges& c, std::set<Edge>& known) {
  for (const Edge& e : c.removed) {
    if (!known.erase(e))
      return ::testing::AssertionFailure()
             << "removed an unknown edge " << e.first << "-" << e.second;
  }
  for (const Edge& e : c.added) {
    if (!known.insert(e).second)
      return ::testing::AssertionFailure() << "added a known edge " << e.first << "-" << e.second;
  }
  if (!std::is_sorted(c.added.begin(), c.added.end()) ||
      !std::is_sorted(c.removed.begin(), c.removed.end()))
    return ::testing::AssertionFailure() << "changes are not sorted";
  return ::testing::AssertionSuccess();
}

using PointSource = std::function<Point(std::mt19937&)>;

struct Scenario {
  const char* name;
  PointSource point;
  double nudge;  // size of a small displacement
};

// Degenerate on purpose: integer grids are full of co-circular quadruples, collinear runs
// and repeated points.
const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all{
      {"integer grid",
       [](std::mt19937& rng) {
         std::uniform_int_distribution<int> c(0, 6);
         return Point{double(c(rng)), double(c(rng))};
       },
       1.0},
      {"collinear run",
       [](std::mt19937& rng) {
         std::uniform_int_distribution<int> t(0, 40);
         const int x = t(rng);
         if (rng() % 10 == 0) return Point{double(x), double(t(rng))};  // now and then off the line
         return Point{double(x), 2.0 * x - 3};
       },
       1.0},
      {"half grid and circle",
       [](std::mt19937& rng) {
         if (rng() % 2) {
           std::uniform_int_distribution<int> c(-4, 4);
           return Point{0.5 * c(rng), 0.5 * c(rng)};
         }
         const int k = static_cast<int>(rng() % 24);
         return Point{2 * std::cos(k * M_PI / 12), 2 * std::sin(k * M_PI / 12)};
       },
       0.5},
      {"noisy curve",
       [](std::mt19937& rng) {
         std::uniform_real_distribution<double> u(0, 1);
         const double t = 2 * M_PI * u(rng), r = 1 + 0.25 * std::sin(5 * t) + 0.02 * u(rng);
         return Point{r * std::cos(t), r * std::sin(t)};
       },
       0.02},
  };
  return all;
}

// Random inserts (single and batched, with duplicates), moves (small, far, onto other
// points) and removes (including everything now and then), comparing with a fresh
// reconstruct() after every edit and checking changes() at random moments.
void runRandomEdits(Session& s, const Scenario& scenario, unsigned seed, int steps,
                    const std::function<void(std::mt19937&)>& extra = {}) {
  std::mt19937 rng(seed);
  std::set<Edge> known;
  auto anyLive = [&](const std::vector<PointId>& live) { return live[rng() % live.size()]; };
  for (int step = 0; step < steps; ++step) {
    const std::vector<PointId> live = s.ids();
    const int roll = static_cast<int>(rng() % 100);
    std::string what;
    if (live.empty() || roll < 35 || (live.size() < 6 && roll < 60)) {
      const std::size_t count = rng() % 20 == 0 ? 70 : 1 + rng() % 4;
      std::vector<Point> batch;
      for (std::size_t k = 0; k < count; ++k) {
        if (!live.empty() && rng() % 5 == 0)
          batch.push_back(s.point(anyLive(live)));
        else if (!batch.empty() && rng() % 8 == 0)
          batch.push_back(batch[rng() % batch.size()]);
        else
          batch.push_back(scenario.point(rng));
      }
      const std::vector<PointId> ids = s.insert(batch);
      ASSERT_EQ(ids.size(), count);
      for (std::size_t k = 1; k < ids.size(); ++k) ASSERT_EQ(ids[k], ids[k - 1] + 1);
      what = "insert " + std::to_string(count);
    } else if (roll < 72) {
      const PointId id = anyLive(live);
      Point to;
      const int kind = static_cast<int>(rng() % 10);
      if (kind < 3) {
        to = s.point(anyLive(live));  // onto another point (or itself)
      } else if (kind < 6) {
        const Point from = s.point(id);
        std::uniform_int_distribution<int> step3(-1, 1);
        to = {from.x + scenario.nudge * step3(rng), from.y + scenario.nudge * step3(rng)};
      } else {
        to = scenario.point(rng);
      }
      s.move(id, to);
      EXPECT_EQ(s.point(id).x, to.x);
      EXPECT_EQ(s.point(id).y, to.y);
      what = "move " + std::to_string(id);
    } else if (roll < 98 || live.size() < 3) {
      std::vector<PointId> gone;
      const std::size_t count = live.size() > 60 ? 20 : 1 + rng() % 3;
      for (std::size_t k = 0; k < count && k < live.size(); ++k) {
        const PointId id = anyLive(live);
        if (std::find(gone.begin(), gone.end(), id) == gone.end()) gone.push_back(id);
      }
      s.remove(gone);
      what = "remove " + std::to_string(gone.size());
    } else {
      s.remove(live);
      EXPECT_EQ(s.size(), 0u);
      what = "remove all";
    }
    if (extra) extra(rng);
    ASSERT_TRUE(matchesFromScratch(s))
        << scenario.name << ", step " << step << " (" << what << "), " << s.size() << " points";
    if (rng() % 3 == 0) {
      ASSERT_TRUE(applyChanges(s.changes(), known)) << scenario.name << ", step " << step;
      const Result r = s.result();
      ASSERT_EQ(std::vector<Edge>(known.begin(), known.end()), r.edges)
          << scenario.name << ", step " << step;
    }
  }
}

class SessionLocal : public ::testing::TestWithParam<Options> {};

TEST_P(SessionLocal, RandomEditsMatchReconstructFromScratchAfterEveryStep) {
  unsigned seed = 1;
  for (const Scenario& scenario : scenarios()) {
    Session s(GetParam());
    EXPECT_TRUE(s.incremental());
    runRandomEdits(s, scenario, seed++, 2000);
    if (HasFatalFailure()) return;
  }
}

// Every incremental algorithm in the registry at its defaults, plus CNCUR with delta set,
// which takes the open-end branch of its rule (1.0 drops every second edge).
std::vector<Options> localCases() {
  std::vector<Options> cases;
  for (const AlgorithmInfo& info : algorithms()) {
    if (!info.incremental) continue;
    cases.push_back(algorithm(info.id));
    if (info.id == "cncur") {
      cases.push_back(algorithm("cncur", {{"delta", 1.8}}));
      cases.push_back(algorithm("cncur", {{"delta", 1.0}}));
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(LocalAlgorithms, SessionLocal, ::testing::ValuesIn(localCases()),
                         [](const ::testing::TestParamInfo<Options>& info) {
                           std::string name = info.param.algorithm;
                           for (const auto& [key, value] : info.param.params)
                             name += "_" + key + std::to_string(static_cast<int>(value * 10));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Larger neighbourhoods and point location through the triangulation hierarchy: a dense
// curve edited the way a person would (drags, stray clicks, erasing), checked now and then.
TEST(Session, LargeDrawingStaysExactUnderManyEdits) {
  for (const Options& options : {algorithm("cncur", {{"delta", 1.8}}), algorithm("nn-crust")}) {
    Session s(options);
    s.insert(test::shuffle(test::blob(20000), 3).points);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0, 1);
    const double spacing = 8.3 / 20000;
    for (int step = 1; step <= 3000; ++step) {
      const std::vector<PointId> live = s.ids();
      const PointId id = live[rng() % live.size()];
      const Point p = s.point(id);
      const double r = 3 * spacing * unit(rng), a = 2 * M_PI * unit(rng);
      const Point near{p.x + r * std::cos(a), p.y + r * std::sin(a)};
      switch (rng() % 4) {
        case 0:
        case 1:
          s.move(id, near);
          break;
        case 2:
          s.insert({near, {2 * unit(rng) - 1, 2 * unit(rng) - 1}});
          break;
        default:
          s.remove({id});
      }
      if (step % 500 == 0) {
        ASSERT_TRUE(matchesFromScratch(s)) << options.algorithm << ", step " << step;
      }
    }
  }
}

TEST(Session, GlobalAlgorithmsRecomputeAndSaySo) {
  for (const AlgorithmInfo& info : algorithms()) {
    if (info.incremental) continue;
    // Seeded by the algorithm's id, so that registering another algorithm does not change
    // the edits the others are tested with.
    unsigned seed = 100;
    for (const char c : info.id) seed = seed * 31 + static_cast<unsigned char>(c);
    SCOPED_TRACE(info.id);
    for (const Scenario& scenario : {scenarios()[0], scenarios()[3]}) {
      Session s(algorithm(info.id));
      EXPECT_FALSE(s.incremental()) << info.id;
      runRandomEdits(s, scenario, seed++, info.id == "otr" ? 60 : 150);
      if (HasFatalFailure()) return;
      EXPECT_FALSE(s.lastEdit().incremental);
      EXPECT_EQ(s.lastEdit().recomputedVertices, 0u);
    }
  }
}

TEST(Session, SwitchingAlgorithmsKeepsResultAndChangesExact) {
  const std::vector<Options> cycle{
      algorithm("cncur"),        algorithm("nn-crust"), algorithm("cncur", {{"delta", 1.5}}),
      algorithm("sigdt"),        algorithm("cncur"),    algorithm("crust"),
      algorithm("sig-connect2d")};
  Session s(cycle[0]);
  std::size_t next = 1;
  runRandomEdits(s, scenarios()[2], 7, 600, [&](std::mt19937& rng) {
    if (rng() % 15 == 0) {
      s.setOptions(cycle[next]);
      EXPECT_EQ(s.incremental(), isIncremental(cycle[next].algorithm));
      next = (next + 1) % cycle.size();
    }
  });
}

TEST(Session, ChangesOnACollinearRunWithDuplicates) {
  Session s(algorithm("cncur"));
  EXPECT_EQ(s.insert({{0, 0}, {1, 0}, {3, 0}}), (std::vector<PointId>{0, 1, 2}));
  EdgeChanges c = s.changes();
  EXPECT_EQ(c.added, edgeList({{0, 1}, {1, 2}}));
  EXPECT_TRUE(c.removed.empty());

  EXPECT_EQ(s.insert({{4, 0}}), std::vector<PointId>{3});
  c = s.changes();
  EXPECT_EQ(c.added, edgeList({{2, 3}}));
  EXPECT_TRUE(c.removed.empty());

  // Onto point 1: the pair {1, 2} is one location, named by 1.
  s.move(2, {1, 0});
  c = s.changes();
  EXPECT_EQ(c.added, edgeList({{1, 3}}));
  EXPECT_EQ(c.removed, edgeList({{1, 2}, {2, 3}}));
  EXPECT_EQ(s.result().stats.duplicatesMerged, 1u);

  // Removing 1 hands the location's edges to 2.
  s.remove({1});
  c = s.changes();
  EXPECT_EQ(c.added, edgeList({{0, 2}, {2, 3}}));
  EXPECT_EQ(c.removed, edgeList({{0, 1}, {1, 3}}));

  c = s.changes();
  EXPECT_TRUE(c.added.empty() && c.removed.empty());

  // Away and back between two calls: nothing to report.
  s.move(3, {10, 0});
  s.move(3, {4, 0});
  c = s.changes();
  EXPECT_TRUE(c.added.empty() && c.removed.empty());
  EXPECT_EQ(s.result().edges, edgeList({{0, 2}, {2, 3}}));
}

TEST(Session, ChangesWhenACentreJoinsACoCircularSquare) {
  Session s(algorithm("cncur"));
  s.insert({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  // Sides (length 2) beat the diagonal, whichever way the co-circular square is split.
  EXPECT_EQ(s.changes().added, edgeList({{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  // The centre is nearest to every corner; each corner's second edge is a tie between two
  // sides, won by the lexicographically smaller far end: (0,0) keeps (0,2), (2,0) keeps
  // (0,0), (2,2) keeps (0,2), (0,2) keeps (0,0). Side 1-2 goes. The centre's two edges go
  // to the corners (0,0) and (0,2).
  s.insert({{1, 1}});
  const EdgeChanges c = s.changes();
  EXPECT_EQ(c.added, edgeList({{0, 4}, {1, 4}, {2, 4}, {3, 4}}));
  EXPECT_EQ(c.removed, edgeList({{1, 2}}));
  EXPECT_TRUE(matchesFromScratch(s));
}

TEST(Session, ChangesAcrossASwitchToAGlobalAlgorithmAndBack) {
  Session s(algorithm("cncur"));
  s.insert({{0, 0}, {1, 0}, {3, 0}});
  s.setOptions(algorithm("sigdt"));
  // Not yet told anything: everything sigdt finds is new.
  EdgeChanges c = s.changes();
  EXPECT_EQ(c.added, s.result().edges);
  EXPECT_TRUE(c.removed.empty());
  s.setOptions(algorithm("cncur"));
  c = s.changes();
  const std::vector<Edge> edges = s.result().edges;
  const std::set<Edge> known(edges.begin(), edges.end());
  EXPECT_TRUE(c.added.empty() && c.removed.empty()) << "sigdt and cncur agree on a run";
  s.remove({0, 1, 2});
  c = s.changes();
  EXPECT_TRUE(c.added.empty());
  EXPECT_EQ(std::set<Edge>(c.removed.begin(), c.removed.end()), known);
}

TEST(Session, AMoveOrInsertReDecidesOnlyANeighbourhood) {
  Session s(algorithm("cncur"));
  // A five-lobed curve (a circle would make every point a neighbour of the centre).
  s.insert(test::shuffle(test::blob(10000)).points);
  EXPECT_EQ(s.lastEdit().recomputedVertices, 10000u);
  s.changes();
  const Point p = s.point(1234);
  s.move(1234, {p.x * 1.0001, p.y * 1.0001});
  EXPECT_TRUE(s.lastEdit().incremental);
  EXPECT_LE(s.lastEdit().recomputedVertices, 100u);
  EXPECT_GE(s.lastEdit().recomputedVertices, 3u);
  s.insert({{p.x * 0.9999, p.y * 0.9999}});
  EXPECT_LE(s.lastEdit().recomputedVertices, 100u);
  EXPECT_TRUE(matchesFromScratch(s));

  s.setOptions(algorithm("sigdt"));
  s.move(1234, p);
  EXPECT_FALSE(s.lastEdit().incremental);
  EXPECT_EQ(s.lastEdit().recomputedVertices, 0u);
}

// auto updates a window around each edit (Algorithm::windowReach). On drawings a person
// makes (clean and noisy curves, corners, crossings, stray clicks, several curves), every
// edit of a random sequence gives what reconstruct() gives, and on the clean ones most
// edits were windows, not whole runs.
struct AutoDrawing {
  const char* name;
  std::vector<Point> points;
  double spacing;
  // A smooth curve, unevenly sampled: drags, inserts and removals keep it clean, so the
  // edits should stay windows. (On the evenly spaced square and lines, a nudge of a fifth
  // of a spacing already breaks the spheres' tangency and makes a short noisy piece, which
  // is run whole; on noisy curves every edit is run whole.)
  bool clean;
};

std::vector<AutoDrawing> autoDrawings() {
  std::vector<AutoDrawing> out;
  const double tau = 2 * M_PI;
  {
    std::vector<Point> p = test::blob(1500);
    out.push_back({"clean closed curve", p, 8.3 / 1500, true});
  }
  {
    std::vector<Point> p;  // a square (corners) beside an open arc
    for (int k = 0; k < 400; ++k) {
      const double t = k / 100.0;
      const int side = k / 100;
      const double u = t - side;
      const Point corner[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
      p.push_back({corner[side].x + u * (corner[side + 1].x - corner[side].x),
                   corner[side].y + u * (corner[side + 1].y - corner[side].y)});
    }
    for (int k = 0; k < 300; ++k) {
      const double t = 0.45 * tau * k / 299;  // ends far from facing each other
      p.push_back({2.5 + 0.6 * std::cos(t), 0.5 + 0.6 * std::sin(t)});
    }
    out.push_back({"square and open arc", p, 0.01, false});
  }
  {
    std::vector<Point> p;  // two strokes crossing between samples, and one through a sample
    for (int k = -200; k <= 200; ++k) {
      p.push_back({k * 0.005, k * 0.005 * 0.7 + 0.0013});
      p.push_back({k * 0.005, -k * 0.005 * 0.9});
    }
    out.push_back({"crossing strokes", p, 0.0061, false});
  }
  {
    std::vector<Point> p = test::noisyBlob(1200, 0.004, 3);
    out.push_back({"noisy curve", p, 8.3 / 1200, false});
  }
  {
    std::vector<Point> p = test::circle(800);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int k = 0; k < 12; ++k) p.push_back({u(rng), u(rng)});
    out.push_back({"circle with stray points", p, tau / 800, false});
  }
  return out;
}

TEST(Session, AutoEditsAreWindowsThatMatchReconstruct) {
  for (const AutoDrawing& drawing : autoDrawings()) {
    SCOPED_TRACE(drawing.name);
    Session s(algorithm("auto"));
    ASSERT_TRUE(s.incremental());
    s.insert(test::shuffle(drawing.points, 5).points);
    std::set<Edge> known;
    ASSERT_TRUE(applyChanges(s.changes(), known));
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> unit(0, 1);
    int windows = 0, edits = 0;
    for (int step = 1; step <= 150; ++step) {
      const std::vector<PointId> live = s.ids();
      const PointId id = live[rng() % live.size()];
      const Point p = s.point(id);
      const double a = 2 * M_PI * unit(rng);
      const double r = 0.2 * drawing.spacing * unit(rng);
      std::string what;
      switch (rng() % 6) {
        case 0:
        case 1:  // a nudge, as a drag moves a point between frames
          s.move(id, {p.x + r * std::cos(a), p.y + r * std::sin(a)}), what = "move";
          break;
        case 2: {  // a point between two joined ones
          const std::vector<Edge> edges = s.result().edges;
          if (edges.empty()) continue;
          const Edge e = edges[rng() % edges.size()];
          const Point q = s.point(e.first), t = s.point(e.second);
          s.insert({{(q.x + t.x) / 2, (q.y + t.y) / 2}});
          what = "insert";
          break;
        }
        case 3:
          s.remove({id}), what = "remove";
          break;
        case 4:  // a drag away from the curve, by a few spacings (then it is no longer clean)
          if (drawing.clean) continue;
          s.move(id, {p.x + 6 * drawing.spacing * std::cos(a),
                      p.y + 6 * drawing.spacing * std::sin(a)});
          what = "drag off";
          break;
        default:  // onto another point
          s.move(id, s.point(live[rng() % live.size()])), what = "onto another";
      }
      ++edits;
      windows += s.lastEdit().incremental && s.lastEdit().recomputedVertices < s.size() / 4;
      ASSERT_TRUE(matchesFromScratch(s)) << "step " << step << " (" << what << ")";
      if (step % 7 == 0) {
        ASSERT_TRUE(applyChanges(s.changes(), known)) << "step " << step;
        ASSERT_EQ(std::vector<Edge>(known.begin(), known.end()), s.result().edges);
      }
    }
    if (drawing.clean) {
      EXPECT_GE(windows, edits * 3 / 4) << windows << " of " << edits;
    }
  }
}

TEST(Session, BadEditsAreErrorsAndChangeNothing) {
  Session s(algorithm("cncur"));
  s.insert({{0, 0}, {1, 0}, {0, 1}});
  s.changes();
  try {
    s.insert({{2, 2}, {NAN, 0}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.index(), 1u);
  }
  EXPECT_THROW(s.insert({{1e200, 0}}), InputError);
  EXPECT_THROW(s.move(7, {0, 0}), Error);
  EXPECT_THROW(s.move(0, {INFINITY, 0}), InputError);
  EXPECT_THROW(s.remove({1, 1}), Error);
  EXPECT_THROW(s.remove({0, 9}), Error);
  EXPECT_THROW(s.point(5), Error);
  EXPECT_THROW(s.setOptions(algorithm("nope")), Error);
  EXPECT_THROW(s.setOptions(algorithm("cncur", {{"delta", 0.5}})), Error);
  EXPECT_THROW(Session(algorithm("nope")), Error);
  EXPECT_EQ(s.options().algorithm, "cncur");
  EXPECT_EQ(s.ids(), (std::vector<PointId>{0, 1, 2}));
  EXPECT_EQ(s.point(0).x, 0);
  const EdgeChanges c = s.changes();
  EXPECT_TRUE(c.added.empty() && c.removed.empty());
  EXPECT_TRUE(matchesFromScratch(s));
}

TEST(Session, IdsAreNeverReused) {
  Session s(algorithm("nn-crust"));
  s.insert({{0, 0}, {1, 0}});
  s.remove({0, 1});
  EXPECT_EQ(s.size(), 0u);
  EXPECT_TRUE(s.result().edges.empty());
  EXPECT_EQ(s.insert({{0, 0}}), std::vector<PointId>{2});
  EXPECT_EQ(s.idBound(), 3u);
  EXPECT_FALSE(s.contains(0));
  EXPECT_TRUE(s.contains(2));
}

// Removing a vertex with many neighbours fills its hole from a triangulation of the hole's
// own vertices; the result must be the triangulation from scratch, also when the hole's
// vertices are exactly co-circular (CGAL's symbolic perturbation decides those ties).
TEST(Session, RemovingAVertexWithManyNeighboursGivesTheTriangulationFromScratch) {
  // The 108 integer points on the circle of radius 1105 = 5 * 13 * 17, a centre joined to
  // all of them, and a few points outside so that the circle is not the convex hull.
  std::vector<Point> points;
  const int r = 1105;
  for (int x = -r; x <= r; ++x) {
    const int y = static_cast<int>(std::lround(std::sqrt(double(r) * r - double(x) * x)));
    if (x * x + y * y != r * r) continue;
    points.push_back({double(x), double(y)});
    if (y != 0) points.push_back({double(x), double(-y)});
  }
  ASSERT_EQ(points.size(), 108u);
  for (const Point& p : {Point{3000, 10}, Point{-2900, 40}, Point{20, 3100}, Point{-30, -3050}})
    points.push_back(p);
  for (const char* id : {"cncur", "nn-crust"}) {
    Session s(algorithm(id));
    s.insert(points);
    const PointId centre = s.insert({{0, 0}}).front();
    std::set<Edge> known;
    ASSERT_TRUE(applyChanges(s.changes(), known));
    s.remove({centre});
    ASSERT_TRUE(applyChanges(s.changes(), known));
    const std::vector<Edge> edges = s.result().edges;
    EXPECT_EQ(known, std::set<Edge>(edges.begin(), edges.end())) << id;
    EXPECT_TRUE(matchesFromScratch(s)) << id << ", exactly co-circular hole";

    // Nearly co-circular: a centre joined to 400 points on a circle, removed again.
    Session t(algorithm(id));
    std::vector<Point> ring;
    for (int k = 0; k < 400; ++k)
      ring.push_back({std::cos(k * M_PI / 200), std::sin(k * M_PI / 200)});
    t.insert(ring);
    const PointId middle = t.insert({{1e-3, -2e-3}}).front();
    t.remove({middle});
    EXPECT_TRUE(matchesFromScratch(t)) << id << ", nearly co-circular hole";
  }
}

// The edit benchmark's removal: a point added just off a densely sampled curve, whose
// Delaunay neighbours can number in the hundreds, and removed again.
TEST(Session, RemovingPointsJustOffADenseCurveMatchesFromScratch) {
  std::vector<Point> curve;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, radius = 1 + 0.25 * std::sin(5 * t);
    curve.push_back({radius * std::cos(t), radius * std::sin(t)});
  }
  Session s(algorithm("cncur"));
  s.insert(curve);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const double spacing = 2 * M_PI * 1.1 / n;
  std::set<Edge> known;
  ASSERT_TRUE(applyChanges(s.changes(), known));
  for (int round = 0; round < 40; ++round) {
    const Point p = curve[pick(rng)];
    const double a = 2 * M_PI * unit(rng), d = 0.3 * spacing * unit(rng);
    const PointId added = s.insert({{p.x + d * std::cos(a), p.y + d * std::sin(a)}}).front();
    ASSERT_TRUE(applyChanges(s.changes(), known));
    s.remove({added});
    ASSERT_TRUE(applyChanges(s.changes(), known));
    if (round % 8 == 7) {
      ASSERT_TRUE(matchesFromScratch(s)) << "round " << round;
    }
  }
  const std::vector<Edge> edges = s.result().edges;
  EXPECT_EQ(known, std::set<Edge>(edges.begin(), edges.end()));
}

}  // namespace
}  // namespace recurve
