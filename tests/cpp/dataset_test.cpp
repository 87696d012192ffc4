// The ground-truth dataset: deterministic, valid graphs, every promised class and feature,
// and the files `recurve dataset` writes read back to the same cases.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "recurve/dataset.hpp"
#include "recurve/point_io.hpp"

namespace recurve {
namespace {

const std::vector<DatasetCase>& dataset() {
  static const std::vector<DatasetCase> cases = generateDataset(kDefaultDatasetSeed);
  return cases;
}

const DatasetCase& findCase(const std::string& name) {
  for (const DatasetCase& c : dataset()) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no case " + name);
}

std::vector<std::size_t> degrees(const DatasetCase& c) {
  std::vector<std::size_t> degree(c.points.size(), 0);
  for (auto [a, b] : c.truth) ++degree[a], ++degree[b];
  return degree;
}

std::size_t countDegree(const DatasetCase& c, std::size_t d) {
  const auto all = degrees(c);
  return static_cast<std::size_t>(std::count(all.begin(), all.end(), d));
}

bool samePoints(const std::vector<Point>& a, const std::vector<Point>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](auto& p, auto& q) {
           return p.x == q.x && p.y == q.y;
         });
}

TEST(Dataset, SameSeedGivesTheSameCasesAndAnotherSeedDiffers) {
  const auto again = generateDataset(kDefaultDatasetSeed);
  const auto other = generateDataset(kDefaultDatasetSeed + 1);
  ASSERT_EQ(again.size(), dataset().size());
  ASSERT_EQ(other.size(), dataset().size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].name, dataset()[i].name);
    EXPECT_TRUE(samePoints(again[i].points, dataset()[i].points)) << again[i].name;
    EXPECT_EQ(again[i].truth, dataset()[i].truth) << again[i].name;
    EXPECT_EQ(other[i].name, dataset()[i].name);
    if (!samePoints(other[i].points, dataset()[i].points)) ++differing;
  }
  EXPECT_EQ(differing, dataset().size());
}

TEST(Dataset, EveryTruthIsASimpleGraphCoveringEveryPointButTheOutliers) {
  std::set<std::string> names;
  for (const DatasetCase& c : dataset()) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name " << c.name;
    ASSERT_GE(c.points.size(), 3u) << c.name;
    EXPECT_TRUE(std::is_sorted(c.truth.begin(), c.truth.end())) << c.name;
    EXPECT_EQ(std::adjacent_find(c.truth.begin(), c.truth.end()), c.truth.end()) << c.name;
    for (auto [a, b] : c.truth) {
      ASSERT_LT(a, b) << c.name;
      ASSERT_LT(b, c.points.size()) << c.name;
    }
    EXPECT_TRUE(std::is_sorted(c.outliers.begin(), c.outliers.end())) << c.name;
    EXPECT_EQ(c.outliers.empty(), c.featureClass != "outliers") << c.name;
    const std::set<std::uint32_t> stray(c.outliers.begin(), c.outliers.end());
    const auto d = degrees(c);
    for (std::uint32_t i = 0; i < d.size(); ++i) {
      if (stray.count(i))
        EXPECT_EQ(d[i], 0u) << c.name << ": an outlier on a curve";
      else
        EXPECT_GE(d[i], 1u) << c.name << ": a point on no curve";
    }
    std::set<std::pair<double, double>> distinct;
    for (const Point& p : c.points) {
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << c.name;
      distinct.insert({p.x, p.y});
    }
    EXPECT_EQ(distinct.size(), c.points.size()) << c.name << ": duplicate points";
  }
}

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// How many pairs of the truth's edges cross at a point inside both.
std::size_t crossingTruthEdges(const DatasetCase& c) {
  std::size_t count = 0;
  const auto& p = c.points;
  for (std::size_t i = 0; i < c.truth.size(); ++i) {
    for (std::size_t j = i + 1; j < c.truth.size(); ++j) {
      const auto [a, b] = c.truth[i];
      const auto [u, v] = c.truth[j];
      if (a == u || a == v || b == u || b == v) continue;
      // Proper crossings only: rounding makes collinear neighbours look like +-1e-18.
      auto side = [](double c) { return std::abs(c) < 1e-12 ? 0 : c < 0 ? -1 : 1; };
      count += side(cross(p[a], p[b], p[u])) * side(cross(p[a], p[b], p[v])) < 0 &&
               side(cross(p[u], p[v], p[a])) * side(cross(p[u], p[v], p[b])) < 0;
    }
  }
  return count;
}

TEST(Dataset, CrossingsBetweenSamplesHaveTruthEdgesThatCrossAndNoSharedSample) {
  // Each curve is sampled apart (no sample of degree 4 or 3) and the curves pass through
  // each other between samples, so some truth edges cross.
  std::size_t cases = 0;
  for (const DatasetCase& c : dataset()) {
    if (c.featureClass != "crossings-between") continue;
    ++cases;
    EXPECT_GT(crossingTruthEdges(c), 0u) << c.name;
    std::vector<std::size_t> degree(c.points.size(), 0);
    for (const auto& [a, b] : c.truth) ++degree[a], ++degree[b];
    EXPECT_LE(*std::max_element(degree.begin(), degree.end()), 2u) << c.name;
  }
  EXPECT_EQ(cases, 16u);
}

double distanceBetween(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Dataset, UnevenBranchesShareTheirSamplesAtUnequalSteps) {
  // Every case keeps its shared samples (degree 3 or 4), and in most the nearest and
  // farthest neighbours of one differ by more than 10%: they are neither symmetric nor all
  // a spacing away.
  std::size_t cases = 0, uneven = 0;
  for (const DatasetCase& c : dataset()) {
    if (c.featureClass != "crossings-uneven") continue;
    ++cases;
    std::vector<std::vector<std::uint32_t>> around(c.points.size());
    for (const auto& [a, b] : c.truth) around[a].push_back(b), around[b].push_back(a);
    bool shared = false, unequal = false;
    for (std::uint32_t v = 0; v < around.size(); ++v) {
      if (around[v].size() < 3) continue;
      shared = true;
      double nearest = 1e300, farthest = 0;
      for (const std::uint32_t w : around[v]) {
        const double d = distanceBetween(c.points[v], c.points[w]);
        nearest = std::min(nearest, d), farthest = std::max(farthest, d);
      }
      unequal |= farthest > 1.1 * nearest;
    }
    EXPECT_TRUE(shared) << c.name;
    uneven += unequal;
  }
  EXPECT_EQ(cases, 18u);
  EXPECT_GE(uneven, 14u);
}

TEST(Dataset, ShortBranchesEndWithinASpacingOfTheCurveTheyMeet) {
  // No sample is shared (every degree at most 2), and some open end lies within a spacing
  // of another curve's edge, but off it.
  std::size_t cases = 0;
  for (const DatasetCase& c : dataset()) {
    if (c.featureClass != "junctions-short") continue;
    ++cases;
    const double spacing = c.sampling == "dense" ? 1.0 / 50 : 1.0 / 16;
    std::vector<std::size_t> degree(c.points.size(), 0);
    for (const auto& [a, b] : c.truth) ++degree[a], ++degree[b];
    EXPECT_LE(*std::max_element(degree.begin(), degree.end()), 2u) << c.name;
    double closest = 1e300;
    for (std::uint32_t v = 0; v < degree.size(); ++v) {
      if (degree[v] != 1) continue;
      for (const auto& [a, b] : c.truth) {
        if (a == v || b == v) continue;
        // Distance from the end to the segment a-b.
        const Point &p = c.points[v], &s = c.points[a], &e = c.points[b];
        const double ux = e.x - s.x, uy = e.y - s.y;
        const double t =
            std::clamp(((p.x - s.x) * ux + (p.y - s.y) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
        const double d = std::hypot(p.x - s.x - t * ux, p.y - s.y - t * uy);
        // Edges of the end's own curve near it are a spacing or more away along it.
        if (d < spacing * 0.95) closest = std::min(closest, d);
      }
    }
    EXPECT_LT(closest, spacing) << c.name;
    EXPECT_GT(closest, 0.05 * spacing) << c.name;
  }
  EXPECT_EQ(cases, 6u);
}

TEST(Dataset, CleanTruthEdgesNeverCross) {
  // Crossings of curves are shared samples, so the clean truth is a plane graph (and can
  // be a subgraph of the Delaunay triangulation), except in the class drawn to have none.
  for (const DatasetCase& c : dataset()) {
    if (c.noise > 0 || c.featureClass.rfind("crossings-between", 0) == 0) continue;
    EXPECT_EQ(crossingTruthEdges(c), 0u) << c.name;
  }
}

TEST(Dataset, EveryClassHasItsShapesAtTwoDensities) {
  // The classes, and how many shapes each draws: eight or more, but the variations of the
  // crossings (the short junctions have three shapes, the noisy crossings seven and six).
  const std::vector<std::pair<std::string, std::size_t>> expected{{"smooth", 9},
                                                                  {"open", 9},
                                                                  {"components", 9},
                                                                  {"corners", 9},
                                                                  {"crossings", 9},
                                                                  {"density", 9},
                                                                  {"noise", 8},
                                                                  {"outliers", 12},
                                                                  {"crossings-between", 8},
                                                                  {"crossings-uneven", 9},
                                                                  {"junctions-short", 3},
                                                                  {"crossings-noisy", 7},
                                                                  {"crossings-between-noisy", 6}};
  std::vector<std::string> names;
  for (const auto& [name, count] : expected) names.push_back(name);
  EXPECT_EQ(datasetClasses(), names);
  for (const auto& [featureClass, count] : expected) {
    std::map<std::string, std::set<std::pair<std::string, double>>> shapes;
    for (const DatasetCase& c : dataset()) {
      if (c.featureClass == featureClass) shapes[c.shape].insert({c.sampling, c.noise});
    }
    EXPECT_EQ(shapes.size(), count) << featureClass;
    const bool noisyCrossings = featureClass.find("-noisy") != std::string::npos;
    for (const auto& [shape, variants] : shapes) {
      std::set<std::pair<std::string, double>> want;
      for (const char* sampling : {"dense", "sparse"}) {
        if (featureClass == "outliers") {
          // Dense only (four sparse spacings leave no room), clean and lightly noisy.
          if (std::string(sampling) == "dense") want = {{sampling, 0.0}, {sampling, 0.003}};
        } else if (featureClass == "noise") {
          for (double sigma : {0.003, 0.01, 0.03}) want.insert({sampling, sigma});
        } else if (noisyCrossings) {
          for (double sigma : {0.003, 0.01}) want.insert({sampling, sigma});
        } else {
          want.insert({sampling, 0.0});
        }
      }
      EXPECT_EQ(variants, want) << featureClass << " " << shape;
    }
  }
}

TEST(Dataset, DenseSamplingHasMorePointsThanSparse) {
  for (const DatasetCase& c : dataset()) {
    if (c.sampling != "dense" || c.featureClass == "outliers") continue;
    std::string sparse = c.name;
    sparse.replace(sparse.rfind("-dense"), 6, "-sparse");
    EXPECT_GT(c.points.size(), 2 * findCase(sparse).points.size()) << c.name;
  }
}

TEST(Dataset, OutliersAreOneToTenPercentAndFourSpacingsFromEveryCurve) {
  const double spacing = 1.0 / 50;  // dense, as a fraction of the diagonal
  std::size_t cases = 0;
  for (const DatasetCase& c : dataset()) {
    if (c.featureClass != "outliers") continue;
    ++cases;
    const std::size_t curve = c.points.size() - c.outliers.size();
    EXPECT_GE(c.outliers.size(), 1u) << c.name;
    EXPECT_LE(c.outliers.size(), curve / 10 + 1) << c.name;
    double minX = c.points[0].x, maxX = minX, minY = c.points[0].y, maxY = minY;
    for (const Point& p : c.points) {
      minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
      minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
    const double diagonal = std::hypot(maxX - minX, maxY - minY);
    for (const std::uint32_t o : c.outliers)
      for (const auto& [a, b] : c.truth) {
        // Distance to the truth segment; noise moved its ends by far less than a spacing.
        const Point &p = c.points[o], &u = c.points[a], &v = c.points[b];
        const double ux = v.x - u.x, uy = v.y - u.y;
        const double t =
            std::clamp(((p.x - u.x) * ux + (p.y - u.y) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
        const double d = std::hypot(p.x - u.x - t * ux, p.y - u.y - t * uy);
        // The clean box's diagonal is 1; the outliers widen it by up to 10%.
        EXPECT_GT(d, 3.5 * spacing * diagonal / 1.1) << c.name << ": outlier " << o;
      }
  }
  EXPECT_GE(cases, 16u);
}

TEST(Dataset, InputOrderCarriesNoConnectivity) {
  for (const DatasetCase& c : dataset()) {
    std::size_t consecutive = 0;
    for (auto [a, b] : c.truth) consecutive += b == a + 1 ? 1 : 0;
    EXPECT_LT(consecutive, c.truth.size() / 5 + 2) << c.name;
  }
}

TEST(Dataset, CrossingsAndJunctionsAreSharedSamples) {
  for (const char* sampling : {"dense", "sparse"}) {
    const std::string s = sampling;
    const DatasetCase& eight = findCase("crossings-figure-eight-" + s);
    EXPECT_EQ(countDegree(eight, 4), 1u);
    EXPECT_EQ(countDegree(eight, 2), eight.points.size() - 1);
    const DatasetCase& x = findCase("crossings-x-cross-" + s);
    EXPECT_EQ(countDegree(x, 4), 1u);
    EXPECT_EQ(countDegree(x, 1), 4u);
    const DatasetCase& t = findCase("crossings-t-junction-" + s);
    EXPECT_EQ(countDegree(t, 3), 1u);
    EXPECT_EQ(countDegree(t, 1), 3u);
    EXPECT_EQ(countDegree(findCase("crossings-hash-" + s), 4), 4u);
    EXPECT_EQ(countDegree(findCase("crossings-pentagram-" + s), 4), 5u);
    EXPECT_EQ(countDegree(findCase("crossings-theta-" + s), 3), 2u);
    // Smooth closed curves have no ends; open curves two.
    const DatasetCase& circle = findCase("smooth-circle-" + s);
    EXPECT_EQ(countDegree(circle, 2), circle.points.size());
    EXPECT_EQ(countDegree(findCase("open-arc-" + s), 1), 2u);
    EXPECT_EQ(countDegree(findCase("components-circle-line-" + s), 1), 2u);
  }
}

TEST(Dataset, CornersAreSamples) {
  // A square's four corners are samples where the truth turns by 90 degrees.
  const DatasetCase& square = findCase("corners-square-sparse");
  std::vector<std::vector<std::uint32_t>> neighbours(square.points.size());
  for (auto [a, b] : square.truth) neighbours[a].push_back(b), neighbours[b].push_back(a);
  std::size_t rightAngles = 0;
  for (std::size_t v = 0; v < neighbours.size(); ++v) {
    const Point &p = square.points[v], &a = square.points[neighbours[v][0]],
                &b = square.points[neighbours[v][1]];
    const double dot = (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y);
    const double norms = std::hypot(a.x - p.x, a.y - p.y) * std::hypot(b.x - p.x, b.y - p.y);
    if (std::abs(dot / norms) < 1e-9) ++rightAngles;
  }
  EXPECT_EQ(rightAngles, 4u);
}

TEST(Dataset, VariableDensitySpacingVariesThreefold) {
  for (const DatasetCase& c : dataset()) {
    if (c.featureClass != "density" || c.sampling != "dense") continue;
    double shortest = INFINITY, longest = 0;
    for (auto [a, b] : c.truth) {
      const double d = std::hypot(c.points[a].x - c.points[b].x, c.points[a].y - c.points[b].y);
      shortest = std::min(shortest, d), longest = std::max(longest, d);
    }
    EXPECT_GT(longest / shortest, 2.5) << c.name;
    EXPECT_LT(longest / shortest, 3.5) << c.name;
  }
}

TEST(Dataset, NoiseSigmaIsAFractionOfTheDiagonal) {
  // The clean circle has radius 1 / (2 sqrt 2) about the origin and diagonal 1, so the
  // radial deviations of the noisy samples have standard deviation sigma.
  for (const char* level : {"low", "mid", "high"}) {
    const DatasetCase& c = findCase(std::string("noise-") + level + "-circle-dense");
    double sum = 0, squares = 0;
    for (const Point& p : c.points) {
      const double deviation = std::hypot(p.x, p.y) - 1 / std::sqrt(8.0);
      sum += deviation, squares += deviation * deviation;
    }
    const double n = static_cast<double>(c.points.size());
    const double sd = std::sqrt(squares / n - (sum / n) * (sum / n));
    EXPECT_GT(sd, 0.75 * c.noise) << c.name;
    EXPECT_LT(sd, 1.25 * c.noise) << c.name;
  }
}

TEST(Dataset, IndexParsesBackAndRejectsGarbage) {
  std::stringstream text;
  writeDatasetIndex(text, dataset(), kDefaultDatasetSeed);
  const auto entries = parseDatasetIndex(text);
  ASSERT_EQ(entries.size(), dataset().size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].name, dataset()[i].name);
    EXPECT_EQ(entries[i].featureClass, dataset()[i].featureClass);
    EXPECT_EQ(entries[i].shape, dataset()[i].shape);
    EXPECT_EQ(entries[i].sampling, dataset()[i].sampling);
    EXPECT_EQ(entries[i].noise, dataset()[i].noise);
  }
  std::stringstream broken("{\"cases\": [ {\"name\": ");
  EXPECT_THROW(parseDatasetIndex(broken), Error);
  std::stringstream noCases("{\"seed\": 1}");
  EXPECT_THROW(parseDatasetIndex(noCases), Error);
  std::stringstream badName("{\"cases\": [{\"name\": \"../x\", \"class\": \"smooth\"}]}");
  EXPECT_THROW(parseDatasetIndex(badName), Error);
}

// The message parseDatasetIndex gives for `text`, or "" when it parses.
std::string indexFailure(const std::string& text) {
  std::istringstream in(text);
  try {
    parseDatasetIndex(in);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Dataset, IndexFieldsOfTheWrongKindAreRefusedByName) {
  const std::string head = "{\"cases\": [{\"name\": \"a\", \"class\": \"smooth\"}, {";
  EXPECT_EQ(indexFailure(head + "\"name\": \"b\", \"class\": \"c\", \"noise\": 0.01}]}"), "");
  // Boost reads a value it cannot convert as the default, 0, unless told otherwise.
  EXPECT_EQ(indexFailure(head + "\"name\": \"b\", \"class\": \"c\", \"noise\": \"abc\"}]}"),
            "index.json: cases[1].noise must be a number, got 'abc'");
  EXPECT_EQ(indexFailure(head + "\"name\": \"b\", \"class\": \"c\", \"noise\": 1e999}]}"),
            "index.json: cases[1].noise must be a finite number of at least 0, got '1e999'");
  EXPECT_NE(indexFailure(head + "\"name\": \"b\", \"class\": \"c\", \"noise\": \"0x1\"}]}"), "");
  EXPECT_NE(indexFailure(head + "\"name\": \"b\", \"class\": \"c\", \"noise\": [1]}]}"), "");
  // A NUL would cut the file name short: "b\0x" would open b.xy.
  EXPECT_EQ(indexFailure(head + "\"name\": \"b\\u0000x\", \"class\": \"c\"}]}"),
            "index.json: cases[1].name holds a control character: 'b\\x00x'");
  EXPECT_EQ(indexFailure(head + "\"class\": \"c\"}]}"), "index.json: cases[1].name is missing");
  EXPECT_EQ(indexFailure(head + "\"name\": {\"x\": 1}, \"class\": \"c\"}]}"),
            "index.json: cases[1].name must be a string");
  EXPECT_EQ(indexFailure("{\"cases\": \"x\"}"),
            "index.json: \"cases\" must be a non-empty array of cases, got 'x'");
  EXPECT_EQ(indexFailure("{\"cases\": []}"),
            "index.json: \"cases\" must be a non-empty array of cases, got an empty array");
  EXPECT_EQ(indexFailure("{\"cases\": {\"a\": {\"name\": \"a\", \"class\": \"c\"}}}"),
            "index.json: \"cases\" must be a non-empty array of cases, got an object");
  EXPECT_EQ(indexFailure("{\"cases\": [\"a\"]}"), "index.json: cases[0] must be an object");
}

int runCli(const std::string& args) {
  const int status = std::system((std::string(RECURVE_CLI) + " " + args + " 2>/dev/null").c_str());
  return WEXITSTATUS(status);
}

TEST(DatasetCli, WritesFilesThatParseBackToTheSameCases) {
  const std::string dir = testing::TempDir() + "recurve-dataset-seed3";
  ASSERT_EQ(runCli("dataset " + dir + " --seed 3 --force"), 0);
  const auto expected = generateDataset(3);
  std::ifstream indexFile(dir + "/index.json");
  ASSERT_TRUE(indexFile) << dir;
  const auto entries = parseDatasetIndex(indexFile);
  ASSERT_EQ(entries.size(), expected.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    ASSERT_EQ(entries[i].name, expected[i].name);
    EXPECT_EQ(entries[i].noise, expected[i].noise);
    std::ifstream xy(dir + "/" + entries[i].name + ".xy"), gt(dir + "/" + entries[i].name + ".gt");
    ASSERT_TRUE(xy && gt) << entries[i].name;
    EXPECT_TRUE(samePoints(parsePoints(xy).points, expected[i].points)) << entries[i].name;
    EXPECT_EQ(parseEdges(gt), expected[i].truth) << entries[i].name;
  }
}

TEST(DatasetCli, ConcurrentRunsIntoOneFolderNeverMixSeeds) {
  namespace fs = std::filesystem;
  const std::string parent = testing::TempDir() + "recurve-dataset-race";
  for (int round = 0; round < 3; ++round) {
    fs::remove_all(parent);
    fs::create_directories(parent);
    const std::string dir = parent + "/out";
    const std::string cli = RECURVE_CLI;
    // Both started at once; each writes its exit status to a file of its own.
    const std::string command = "(" + cli + " dataset " + dir + " --seed 1; echo $? >" + parent +
                                "/status1) 2>/dev/null & (" + cli + " dataset " + dir +
                                " --seed 2; echo $? >" + parent + "/status2) 2>/dev/null & wait";
    ASSERT_EQ(std::system(command.c_str()), 0);
    int status1 = -1, status2 = -1;
    std::ifstream(parent + "/status1") >> status1;
    std::ifstream(parent + "/status2") >> status2;
    // Exactly one lands; the other is refused (exit 2) and leaves nothing behind.
    ASSERT_EQ((status1 == 0) + (status2 == 0), 1) << status1 << " " << status2;
    EXPECT_EQ(status1 + status2, 2);
    const std::uint64_t seed = status1 == 0 ? 1 : 2;
    std::ifstream indexFile(dir + "/index.json");
    std::stringstream index;
    index << indexFile.rdbuf();
    EXPECT_NE(index.str().find("\"seed\": " + std::to_string(seed) + ","), std::string::npos);
    const auto expected = generateDataset(seed);
    for (const DatasetCase& c : expected) {
      std::ifstream xy(dir + "/" + c.name + ".xy");
      ASSERT_TRUE(xy) << c.name;
      ASSERT_TRUE(samePoints(parsePoints(xy).points, c.points)) << c.name << " round " << round;
    }
    std::size_t entries = 0;
    for (const auto& entry : fs::directory_iterator(parent)) entries += entry.is_directory();
    EXPECT_EQ(entries, 1u) << "a temporary folder was left beside " << dir;
  }
}

TEST(DatasetCli, ForcedRunsTakeALockAndLeaveNoneBehind) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir() + "recurve-dataset-lock";
  fs::remove_all(dir);
  ASSERT_EQ(runCli("dataset " + dir + " --seed 5 --force"), 0);
  EXPECT_FALSE(fs::exists(dir + "/" + kDatasetLockName));
  std::ofstream(dir + "/" + kDatasetLockName) << "";  // another run is writing
  EXPECT_EQ(runCli("dataset " + dir + " --seed 6 --force"), 2);
  std::ifstream indexFile(dir + "/index.json");
  std::stringstream index;
  index << indexFile.rdbuf();
  EXPECT_NE(index.str().find("\"seed\": 5,"), std::string::npos);
}

TEST(DatasetCli, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(runCli("dataset"), 64);
  EXPECT_EQ(runCli("dataset " + testing::TempDir() + "x --seed minus"), 64);
}

}  // namespace
}  // namespace recurve
