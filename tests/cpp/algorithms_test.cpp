// Shapes that every registered algorithm runs on, parameterised over the registry's ids,
// so a new algorithm is tested here without new test code. Where an algorithm is meant
// to give something else, its descriptor's capabilities say what, and a comment why.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"
#include "registry_params.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

using test::chainEdges;

Result run(const std::string& id, const std::vector<Point>& points) {
  Options options;
  options.algorithm = id;
  return reconstruct(points, options);
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

// ---- two disjoint circles ---------------------------------------------------------------

enum class TwoCircles {
  exact,          // each circle is its own closed curve through its samples in order
  onePolygon,     // one closed polygon through every point
  anyWellFormed,  // no claim on the shape, only a well-formed result
};

// Every algorithm reconstructs both circles exactly unless its descriptor says otherwise.
TwoCircles twoCirclesExpectation(const std::string& id) {
  const AlgorithmInfo& info = test::infoOf(id);
  // One closed polygon through every point: sig-connect2d bridges the components on purpose.
  if (info.capabilities.closedCurvesOnly) return TwoCircles::onePolygon;
  // Its curves go through a subset of the samples and may bridge close circles: OTR
  // simplifies at a tolerance of a fraction of the diagonal (not a sample spacing), and
  // CGAL's optimal alpha is the smallest that makes the shape one solid component, so at
  // the default the boundary spans both circles.
  if (info.capabilities.simplifies) return TwoCircles::anyWellFormed;
  return TwoCircles::exact;
}

// Circles of radius 1, `n` samples each, centres `gap` apart, shuffled with `seed`.
void expectTwoCircles(const std::string& id, std::size_t n, double gap, unsigned seed) {
  SCOPED_TRACE(id + ": " + std::to_string(n) + " points per circle, centres " +
               std::to_string(gap) + " apart");
  auto pts = test::circle(n, 1.0, 0, 0);
  const auto second = test::circle(n, 1.0, gap, 0);
  pts.insert(pts.end(), second.begin(), second.end());
  const auto s = test::shuffle(pts, seed);
  const Result r = run(id, s.points);
  EXPECT_EQ(r.stats.points, 2 * n);
  EXPECT_EQ(r.stats.edges, r.edges.size());
  for (const Edge& e : r.edges) {
    EXPECT_LT(e.first, e.second);
    EXPECT_LT(e.second, 2 * n);
  }
  switch (twoCirclesExpectation(id)) {
    case TwoCircles::exact: {
      ASSERT_EQ(r.polylines.size(), 2u);
      for (const auto& line : r.polylines) EXPECT_TRUE(line.closed);
      auto expected = chainEdges(n, true);
      const auto other = chainEdges(n, true, static_cast<std::uint32_t>(n));
      expected.insert(other.begin(), other.end());
      EXPECT_EQ(test::unshuffle(r.edges, s), expected);
      break;
    }
    case TwoCircles::onePolygon:
      ASSERT_EQ(r.polylines.size(), 1u);
      EXPECT_TRUE(r.polylines[0].closed);
      EXPECT_EQ(r.polylines[0].indices.size(), 2 * n);
      EXPECT_EQ(r.edges.size(), 2 * n);
      break;
    case TwoCircles::anyWellFormed:
      break;
  }
}

TEST_P(EveryAlgorithm, TwoDisjointCircles) {
  expectTwoCircles(GetParam(), 80, 3.5, 3);
  expectTwoCircles(GetParam(), 120, 2.5, 2);
}

// ---- input order ------------------------------------------------------------------------

TEST_P(EveryAlgorithm, InputOrderDoesNotMatter) {
  for (const auto& ordered :
       {test::blob(300), test::blob(300, 7, 0.3), test::noisyBlob(300, 0.01, 9)}) {
    std::set<Edge> reference;
    for (unsigned seed : {1u, 2u, 3u}) {
      const auto s = test::shuffle(ordered, seed);
      const auto edges = test::unshuffle(run(GetParam(), s.points).edges, s);
      if (seed == 1u) reference = edges;
      EXPECT_EQ(edges, reference) << "shuffle seed " << seed;
    }
  }
}

// ---- locality -----------------------------------------------------------------------------

TEST_P(EveryAlgorithm, SessionIsIncrementalExactlyWhenTheRegistrySaysSo) {
  bool incremental = false;
  for (const AlgorithmInfo& a : algorithms())
    if (a.id == GetParam()) incremental = a.incremental;
  Options options;
  options.algorithm = GetParam();
  Session session(options);
  session.insert(test::circle(20));
  EXPECT_EQ(session.incremental(), incremental);
  EXPECT_EQ(session.lastEdit().incremental, incremental);
}

// The locality of the algorithms that existed when it moved into the registry.
TEST(Registry, CncurAndNnCrustAreLocalAndTheOthersGlobal) {
  const std::map<std::string, bool> expected{
      {"cncur", true},  {"nn-crust", true}, {"crust", false},        {"otr", false},
      {"alpha", false}, {"sigdt", false},   {"sig-connect2d", false}};
  std::size_t found = 0;
  for (const AlgorithmInfo& a : algorithms()) {
    const auto it = expected.find(a.id);
    if (it == expected.end()) continue;
    EXPECT_EQ(a.incremental, it->second) << a.id;
    ++found;
  }
  EXPECT_EQ(found, expected.size());
}

// ---- the descriptor -----------------------------------------------------------------------

// Every fact the app and the CLI read from the registry is stated: none may fall back to a
// default because a descriptor left it out.
TEST_P(EveryAlgorithm, DescriptorStatesEveryFact) {
  const AlgorithmInfo& info = test::infoOf(GetParam());
  EXPECT_FALSE(info.name.empty());
  EXPECT_FALSE(info.description.empty());
  EXPECT_FALSE(info.summary.empty());
  EXPECT_FALSE(info.source.empty());
  EXPECT_GT(info.cost.exponent, 0);
  EXPECT_GT(info.cost.prior, 0);
  EXPECT_EQ(info.pointLimit.points == 0, info.pointLimit.instead.empty());
  for (const ParamInfo& p : info.params) {
    EXPECT_FALSE(p.whenToChange.empty()) << p.name;
    if (p.preset) {
      EXPECT_GE(*p.preset, p.min) << p.name;
      EXPECT_LE(*p.preset, p.max) << p.name;
    }
  }
}

// The app, the package and the CLI start from the registry's first algorithm.
TEST(Registry, ListsTheDefaultAlgorithmFirst) {
  ASSERT_FALSE(algorithms().empty());
  EXPECT_EQ(algorithms().front().id, Options().algorithm);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryAlgorithm, ::testing::ValuesIn(test::registeredIds()),
                         test::testNameOf);

}  // namespace
}  // namespace recurve
