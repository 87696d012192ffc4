// Features far smaller than the drawing beside them, and order-independent circumcentres:
// every algorithm either reconstructs a tiny circle beside a unit circle as it does each
// alone, or refuses the input naming the closest pair; never wrong curves without a word.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "recurve/dataset.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"
#include "registry_params.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

std::vector<Point> ring(std::size_t n, double cx, double r, double phase) {
  std::vector<Point> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n) + phase;
    pts.push_back({cx + r * std::cos(t), r * std::sin(t)});
  }
  return pts;
}

std::set<Edge> edgesOf(const std::string& id, const std::vector<Point>& points) {
  Options options;
  options.algorithm = id;
  const Result r = reconstruct(points, options);
  return {r.edges.begin(), r.edges.end()};
}

// The edges among indices [from, from + n), renumbered from 0.
std::set<Edge> within(const std::set<Edge>& edges, std::uint32_t from, std::uint32_t n) {
  std::set<Edge> out;
  for (auto [a, b] : edges)
    if (a >= from && b >= from && a < from + n && b < from + n) out.insert({a - from, b - from});
  return out;
}

// A unit circle (60 points) centred at (3, 0) and a 40-point circle of the given radius at
// the origin, where its coordinates keep every bit.
std::vector<Point> tinyBesideUnit(double radius) {
  std::vector<Point> pts = ring(60, 3, 1, 0);
  for (const Point& p : ring(40, 0, radius, 0.1)) pts.push_back(p);
  return pts;
}

// The algorithms whose decisions are scaled comparisons or exact predicates.
bool resolvesAnySpread(const std::string& id) {
  return id == "cncur" || id == "nn-crust" || id == "crust";
}

class ScaleSpread : public ::testing::TestWithParam<std::string> {};

TEST_P(ScaleSpread, TinyCircleBesideAUnitCircleIsRightOrRefused) {
  const std::string id = GetParam();
  const std::set<Edge> unit = edgesOf(id, ring(60, 3, 1, 0));
  for (const double radius : {1e-170, 1e-200, 1e-300}) {
    const std::vector<Point> pts = tinyBesideUnit(radius);
    const std::set<Edge> tiny = edgesOf(id, ring(40, 0, radius, 0.1));
    try {
      const std::set<Edge> both = edgesOf(id, pts);
      EXPECT_EQ(within(both, 0, 60), unit) << "radius " << radius;
      EXPECT_EQ(within(both, 60, 40), tiny) << "radius " << radius;
      EXPECT_EQ(within(both, 0, 60).size() + within(both, 60, 40).size(), both.size());
    } catch (const InputError& e) {
      EXPECT_FALSE(resolvesAnySpread(id)) << e.what();
      const std::string message = e.what();
      EXPECT_NE(message.find("bounding box's larger side"), std::string::npos) << message;
      // The closest pair lies in the tiny circle.
      EXPECT_GE(e.index(), 60u) << message;
      EXPECT_LT(e.index(), 100u) << message;
    }
  }
}

// At a spread every algorithm resolves, none refuses.
TEST_P(ScaleSpread, ModerateSpreadIsNotRefused) {
  EXPECT_NO_THROW(edgesOf(GetParam(), tinyBesideUnit(1e-12)));
}

// The Session gives what reconstruct() gives on the same points: the same edges, or the
// same refusal.
TEST_P(ScaleSpread, SessionAgreesWithReconstructOnATinyFeature) {
  const std::vector<Point> pts = tinyBesideUnit(1e-170);
  Options options;
  options.algorithm = GetParam();
  Session session(options);
  // Inserted one at a time in a shuffled order, as edits would add them.
  const test::Shuffled s = test::shuffle(pts, 5);
  for (const Point& p : s.points) session.insert({p});
  std::string batchError, sessionError;
  std::set<Edge> batch, live;
  try {
    batch = test::unshuffle(reconstruct(s.points, options).edges, s);
  } catch (const InputError& e) {
    batchError = e.what();
  }
  try {
    live = test::unshuffle(session.result().edges, s);
  } catch (const InputError& e) {
    sessionError = e.what();
  }
  EXPECT_EQ(sessionError, batchError);
  EXPECT_EQ(live, batch);
}

// Random edits inside and around the tiny circle: moves at its scale, removals and
// re-insertions; after each, the Session and reconstruct() agree.
TEST_P(ScaleSpread, SessionFollowsRandomEditsOfATinyFeature) {
  Options options;
  options.algorithm = GetParam();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const std::vector<Point> start = tinyBesideUnit(1e-200);
    Session session(options);
    session.insert(start);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-1e-200, 1e-200);
    for (int step = 0; step < 10; ++step) {
      const std::vector<PointId> ids = session.ids();
      const PointId id = ids[60 + rng() % (ids.size() - 60)];
      if (step % 3 == 2) {
        session.remove({id});
        session.insert({{offset(rng), offset(rng)}});
      } else {
        const Point p = session.point(id);
        session.move(id, {p.x + offset(rng) / 8, p.y + offset(rng) / 8});
      }
      std::vector<Point> points;
      for (const PointId i : session.ids()) points.push_back(session.point(i));
      std::string batchError, sessionError;
      std::vector<Edge> batch, live;
      try {
        for (const auto& [a, b] : reconstruct(points, options).edges)
          batch.push_back({session.ids()[a], session.ids()[b]});
      } catch (const InputError& e) {
        batchError = e.what();
      }
      try {
        live = session.result().edges;
      } catch (const InputError& e) {
        sessionError = e.what();
      }
      ASSERT_EQ(sessionError.empty(), batchError.empty()) << "seed " << seed << ", step " << step;
      ASSERT_EQ(live, batch) << "seed " << seed << ", step " << step;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, ScaleSpread, ::testing::ValuesIn(test::registeredIds()),
                         test::testNameOf);

// A figure eight at three decimals (co-circular and near co-circular samples): crust's
// Voronoi vertices were computed from each triangle's first vertex, which follows the
// input order, and a shuffle changed its edges (38 against 40).
TEST(Crust, FigureEightDoesNotDependOnInputOrder) {
  std::vector<Point> eight;
  for (int i = 0; i < 40; ++i) {
    const double t = 2 * M_PI * i / 40;
    const double x = std::round(std::sin(t) * 1000) / 1000;
    const double y = std::round(std::sin(t) * std::cos(t) * 1000) / 1000;
    if (std::find_if(eight.begin(), eight.end(),
                     [&](const Point& p) { return p.x == x && p.y == y; }) == eight.end())
      eight.push_back({x, y});
  }
  Options options;
  options.algorithm = "crust";
  const std::set<Edge> reference =
      test::unshuffle(reconstruct(eight, options).edges,
                      test::Shuffled{eight, [&] {
                                       std::vector<std::uint32_t> id(eight.size());
                                       for (std::uint32_t i = 0; i < id.size(); ++i) id[i] = i;
                                       return id;
                                     }()});
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const test::Shuffled s = test::shuffle(eight, seed);
    EXPECT_EQ(test::unshuffle(reconstruct(s.points, options).edges, s), reference)
        << "seed " << seed;
  }
}

// Nearly collinear samples have ill-conditioned circumradii: the alpha values CGAL computed
// from a face's vertices in their storage rotation rounded differently with the input
// order (30 edges in the generated order, 10 to 26 shuffled) and between the native and
// wasm builds.
TEST(Alpha, NearlyCollinearCasesDoNotDependOnInputOrder) {
  Options options;
  options.algorithm = "alpha";
  std::size_t checked = 0;
  for (const DatasetCase& c : generateDataset(1)) {
    if (c.name != "open-segment-dense" && c.name != "components-lines-dense") continue;
    ++checked;
    const std::set<Edge> reference =
        test::unshuffle(reconstruct(c.points, options).edges,
                        test::Shuffled{c.points, [&] {
                                         std::vector<std::uint32_t> id(c.points.size());
                                         for (std::uint32_t i = 0; i < id.size(); ++i) id[i] = i;
                                         return id;
                                       }()});
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const test::Shuffled s = test::shuffle(c.points, seed);
      EXPECT_EQ(test::unshuffle(reconstruct(s.points, options).edges, s), reference)
          << c.name << ", seed " << seed;
    }
  }
  EXPECT_EQ(checked, 2u);
}

}  // namespace
}  // namespace recurve
