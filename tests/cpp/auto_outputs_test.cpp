// The benchmark and auto's output on it are published figures: docs/benchmark.md reports
// them, `recurve dataset --seed S` writes the same cases for anyone, and auto is what
// people see by default. Each case of both seeds is pinned here by a hash of its points
// and of auto's edges, so a change that moves a sample (a shape drawn mirrored) or changes
// an output (a window one sample longer, a join test left out) fails a test instead of
// slipping through the floors, which only count exact cases and topologies. After an
// intended change, rewrite the file and rerun `npm run eval`:
//   RECURVE_WRITE_OUTPUTS=1 build/native/recurve_tests --gtest_filter='AutoOutputs.*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "recurve/dataset.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

const std::string kFile = std::string(RECURVE_REAL_DATA) + "/../auto-benchmark.txt";

// FNV-1a, 64 bits, over 32-bit words.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void mix(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) h = (h ^ ((v >> (8 * k)) & 0xff)) * 1099511628211ull;
  }
  void mix(double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    mix(static_cast<std::uint32_t>(bits)), mix(static_cast<std::uint32_t>(bits >> 32));
  }
  std::string text() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
  }
};

// Every coordinate to the bit, in the case's order.
std::string pointHash(const std::vector<Point>& points) {
  Fnv f;
  for (const Point& p : points) f.mix(p.x), f.mix(p.y);
  return f.text();
}

// Identical edges, identical hash.
std::string edgeHash(std::vector<Edge> edges) {
  std::sort(edges.begin(), edges.end());
  Fnv f;
  for (const auto& [a, b] : edges) f.mix(a), f.mix(b);
  return f.text();
}

// "seed case points pointHash edges edgeHash" per line, in the dataset's order.
std::vector<std::string> currentOutputs() {
  std::vector<std::string> lines;
  Options options;
  options.algorithm = "auto";
  for (const std::uint64_t seed : {1u, 2u}) {
    for (const DatasetCase& c : generateDataset(seed)) {
      const Result r = reconstruct(c.points, options);
      lines.push_back(std::to_string(seed) + " " + c.name + " " + std::to_string(c.points.size()) +
                      " " + pointHash(c.points) + " " + std::to_string(r.edges.size()) + " " +
                      edgeHash(r.edges));
    }
  }
  return lines;
}

TEST(AutoOutputs, EveryBenchmarkCaseOfBothSeedsHasThePinnedPointsAndEdges) {
  const std::vector<std::string> now = currentOutputs();
  if (std::getenv("RECURVE_WRITE_OUTPUTS")) {
    std::ofstream out(kFile);
    out << "# Per benchmark case: seed, case, point count, FNV-1a of the coordinates, auto's "
           "edge count, FNV-1a of its sorted edges.\n# Written by "
           "tests/cpp/auto_outputs_test.cpp (see there to rewrite it).\n";
    for (const auto& line : now) out << line << "\n";
    GTEST_SKIP() << "wrote " << kFile;
  }
  std::ifstream in(kFile);
  ASSERT_TRUE(in) << kFile;
  std::vector<std::string> pinned;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') pinned.push_back(line);
  ASSERT_EQ(pinned.size(), now.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_EQ(now[i], pinned[i]);
    changed += now[i] != pinned[i];
  }
  EXPECT_EQ(changed, 0u) << "cases whose points or auto edges changed";
}

}  // namespace
}  // namespace recurve
