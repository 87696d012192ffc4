#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "recurve/polylines.hpp"

namespace recurve {
namespace {

TEST(ExtractPolylines, OpenChainRunsEndToEnd) {
  const auto lines = extractPolylines(4, {{0, 1}, {1, 2}, {2, 3}});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  EXPECT_EQ(lines[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(ExtractPolylines, CycleIsClosedWithoutRepeatingItsStart) {
  const auto lines = extractPolylines(3, {{0, 1}, {1, 2}, {0, 2}});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  EXPECT_EQ(lines[0].indices.size(), 3u);
}

TEST(ExtractPolylines, JunctionsEndChains) {
  // A T: centre 0 joined to 1, 2 and 3 -> three chains, each edge once.
  const auto lines = extractPolylines(4, {{0, 1}, {0, 2}, {0, 3}});
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& l : lines) {
    EXPECT_FALSE(l.closed);
    EXPECT_EQ(l.indices.size(), 2u);
    EXPECT_EQ(l.indices.front(), 0u);
  }
}

TEST(ExtractPolylines, LoopThroughAJunctionIsClosed) {
  // A lollipop: 0-1-2-0 loop with a tail 0-3.
  const auto lines = extractPolylines(4, {{0, 1}, {1, 2}, {0, 2}, {0, 3}});
  ASSERT_EQ(lines.size(), 2u);
  int closed = 0;
  std::size_t edges = 0;
  for (const auto& l : lines) {
    closed += l.closed;
    edges += l.closed ? l.indices.size() : l.indices.size() - 1;
  }
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(edges, 4u);
}

TEST(ExtractPolylines, IsolatedVerticesAreNoCurves) {
  EXPECT_TRUE(extractPolylines(5, {}).empty());
}

TEST(ExtractPolylines, CanonicalOrderOverSortedEdges) {
  // Lollipop 5-1-9-5 with tail 0-5, a path 2-7-3 and a cycle 4-8-6: chains by their
  // smallest end (vertex, then neighbour), cycles last from their smallest vertex, each
  // towards the smaller neighbour.
  const auto lines = extractPolylines(
      10, {{0, 5}, {1, 5}, {1, 9}, {2, 7}, {3, 7}, {4, 6}, {4, 8}, {5, 9}, {6, 8}});
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].indices, (std::vector<std::uint32_t>{0, 5}));
  EXPECT_EQ(lines[1].indices, (std::vector<std::uint32_t>{2, 7, 3}));
  EXPECT_EQ(lines[2].indices, (std::vector<std::uint32_t>{5, 1, 9}));
  EXPECT_TRUE(lines[2].closed);
  EXPECT_EQ(lines[3].indices, (std::vector<std::uint32_t>{4, 6, 8}));
  EXPECT_TRUE(lines[3].closed);
}

TEST(ExtractPolylines, RelabelledWalkMatchesTheWalkOverLabels) {
  std::mt19937 rng(5);
  for (int round = 0; round < 300; ++round) {
    const std::uint32_t n = 1 + rng() % 60;
    std::vector<Edge> edges;
    // Paths and cycles over a random vertex order, then random extra edges (junctions),
    // repeated edges and loops, which the labelled version drops like reconstruct() does.
    std::vector<std::uint32_t> walk(n);
    std::iota(walk.begin(), walk.end(), 0u);
    std::shuffle(walk.begin(), walk.end(), rng);
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
      if (rng() % 6 == 0) {
        continue;  // break the path
      }
      edges.emplace_back(walk[i], walk[i + 1]);
      if (rng() % 9 == 0 && i >= 2) edges.emplace_back(walk[i + 1], walk[i - 2]);  // close
    }
    const int extra = static_cast<int>(rng() % 6);
    for (int k = 0; k < extra; ++k) edges.emplace_back(rng() % n, rng() % n);
    if (!edges.empty() && rng() % 3 == 0) edges.push_back(edges[rng() % edges.size()]);
    for (auto& e : edges) {
      if (rng() % 2) std::swap(e.first, e.second);
    }
    std::shuffle(edges.begin(), edges.end(), rng);
    // Injective labels into a larger range.
    const std::uint32_t range = n + rng() % 40;
    std::vector<std::uint32_t> all(range);
    std::iota(all.begin(), all.end(), 0u);
    std::shuffle(all.begin(), all.end(), rng);
    const std::vector<std::uint32_t> label(all.begin(), all.begin() + n);

    std::vector<Edge> labelled;
    for (const auto& [a, b] : edges) {
      if (a == b) continue;
      labelled.emplace_back(std::min(label[a], label[b]), std::max(label[a], label[b]));
    }
    std::sort(labelled.begin(), labelled.end());
    labelled.erase(std::unique(labelled.begin(), labelled.end()), labelled.end());
    const auto expected = extractPolylines(range, labelled);
    const auto actual = extractPolylines(n, edges, label);
    ASSERT_EQ(actual.size(), expected.size()) << "round " << round;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(actual[i].closed, expected[i].closed) << "round " << round << " line " << i;
      EXPECT_EQ(actual[i].indices, expected[i].indices) << "round " << round << " line " << i;
    }
  }
}

}  // namespace
}  // namespace recurve
