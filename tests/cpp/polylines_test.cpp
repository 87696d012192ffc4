#include <gtest/gtest.h>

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

}  // namespace
}  // namespace recurve
