// `recurve eval` and evaluateDataset: the per-class table, the single-case mode, and the
// regression floors on exact reconstruction that may only ever rise.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "recurve/evaluation.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

using test::CliRun;
using test::writeTemp;
const auto run = test::runCli;

bool registered(const std::string& id) {
  const auto& all = algorithms();
  return std::any_of(all.begin(), all.end(), [&](const AlgorithmInfo& a) { return a.id == id; });
}

TEST(EvalCli, DatasetTableHasARowPerClassAndNoiseLevel) {
  const std::string dir = testing::TempDir() + "recurve-eval-dataset";
  ASSERT_EQ(run("dataset " + dir + " --seed 2 --force").status, 0);
  const CliRun r = run("eval " + dir + " --algorithms cncur --format csv");
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("algorithm,class,noise,cases,exact,", 0), 0u) << line;
  std::vector<std::string> labels;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string algorithm, featureClass, noise;
    std::getline(fields, algorithm, ',');
    std::getline(fields, featureClass, ',');
    std::getline(fields, noise, ',');
    EXPECT_EQ(algorithm, "cncur");
    labels.push_back(featureClass + "@" + noise);
  }
  const std::vector<std::string> expected{"smooth@0",
                                          "open@0",
                                          "components@0",
                                          "corners@0",
                                          "crossings@0",
                                          "density@0",
                                          "noise@0.003",
                                          "noise@0.01",
                                          "noise@0.03",
                                          "outliers@0",
                                          "outliers@0.003",
                                          "crossings-between@0",
                                          "crossings-uneven@0",
                                          "junctions-short@0",
                                          "crossings-noisy@0.003",
                                          "crossings-noisy@0.01",
                                          "crossings-between-noisy@0.003",
                                          "crossings-between-noisy@0.01",
                                          "all clean@0",
                                          "all noisy@0",
                                          "all with outliers@0"};
  EXPECT_EQ(labels, expected);
}

TEST(EvalCli, OutliersAreRecordedInTheIndexAndScoredApart) {
  const std::string dir = testing::TempDir() + "recurve-eval-outliers";
  ASSERT_EQ(run("dataset " + dir + " --seed 3 --force").status, 0);
  std::ifstream index(dir + "/index.json");
  const std::string text((std::istreambuf_iterator<char>(index)), {});
  EXPECT_NE(text.find("\"outliers\": ["), std::string::npos);
  const CliRun r = run("eval " + dir + " --algorithms auto,auto:outliers=0 --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  // With the rule on (the default), every point left without an edge is an outlier and
  // most outliers are left so; off, every outlier is joined to a curve.
  const auto on = r.out.find("\"algorithm\":\"auto\",\"class\":\"all with outliers\"");
  const auto off =
      r.out.find("\"algorithm\":\"auto (outliers=0)\",\"class\":\"all with outliers\"");
  ASSERT_NE(on, std::string::npos) << r.out.substr(0, 400);
  ASSERT_NE(off, std::string::npos);
  auto field = [&](std::size_t from, const std::string& name) {
    const auto at = r.out.find("\"" + name + "\":", from) + name.size() + 3;
    return std::stod(r.out.substr(at, r.out.find_first_of(",}", at) - at));
  };
  EXPECT_EQ(field(on, "outlierPrecision"), 1.0);
  EXPECT_GE(field(on, "outlierRecall"), 0.7);  // measured 0.76 at seed 3
  EXPECT_EQ(field(off, "outlierRecall"), 0.0);
}

TEST(EvalCli, SingleCaseWithTruthReportsExactness) {
  // A unit square: CNCUR finds its four sides.
  const auto points = writeTemp("eval-square.xy", "0 0\n1 0\n1 1\n0 1\n");
  const auto truth = writeTemp("eval-square.gt", "0 1\n1 2\n2 3\n0 3\n");
  const CliRun exact = run("eval --truth " + truth + " --algorithm cncur --format csv " + points);
  ASSERT_EQ(exact.status, 0) << exact.out;
  EXPECT_NE(exact.out.find("\ncncur,1,1,1,1,1,0,0,1,1,1,1,1,1,0,0,1,"), std::string::npos)
      << exact.out;

  const auto wrong = writeTemp("eval-square-diagonal.gt", "0 1\n1 2\n2 3\n0 2\n");
  const CliRun miss = run("eval --truth " + wrong + " --algorithm cncur --format json " + points);
  ASSERT_EQ(miss.status, 0) << miss.out;
  EXPECT_NE(miss.out.find("\"exact\":false"), std::string::npos) << miss.out;
  EXPECT_NE(miss.out.find("\"precision\":0.75"), std::string::npos) << miss.out;
}

TEST(EvalCli, BadTruthIsReportedWithFileAndLine) {
  const auto points = writeTemp("eval-tri.xy", "0 0\n1 0\n0 1\n");
  const auto junk = writeTemp("eval-junk.gt", "0 1\n1 x\n");
  const CliRun parse = run("eval --truth " + junk + " " + points);
  EXPECT_EQ(parse.status, 2);
  EXPECT_NE(parse.out.find(junk + ":2:"), std::string::npos) << parse.out;
  const auto past = writeTemp("eval-past.gt", "0 1\n1 7\n");
  const CliRun range = run("eval --truth " + past + " " + points);
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.out.find("refers past the last of 3 points"), std::string::npos) << range.out;
  EXPECT_EQ(run("eval " + testing::TempDir() + "no-such-dataset").status, 2);
  EXPECT_EQ(run("eval --truth " + past + " --algorithm nope " + points).status, 2);
  EXPECT_EQ(run("eval --format xml " + points).status, 64);
}

TEST(EvalCli, DirectoriesAreRefusedWhereFilesBelong) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir() + "recurve-eval-somedir";
  fs::create_directories(dir);
  const auto points = writeTemp("eval-dir.xy", "0 0\n1 0\n0 1\n");
  const auto truth = writeTemp("eval-dir.gt", "0 1\n1 2\n0 2\n");
  const CliRun asTruth = run("eval --truth " + dir + "/ " + points);
  EXPECT_EQ(asTruth.status, 2);
  EXPECT_EQ(asTruth.out, dir + "/: is a directory\n");
  const CliRun asPoints = run("eval --truth " + truth + " " + dir);
  EXPECT_EQ(asPoints.status, 2);
  EXPECT_EQ(asPoints.out, dir + ": is a directory\n");
  const CliRun fileAsDataset = run("eval " + points);
  EXPECT_EQ(fileAsDataset.status, 2);
  EXPECT_NE(fileAsDataset.out.find(points + ": not a directory"), std::string::npos)
      << fileAsDataset.out;
  const std::string indexDir = testing::TempDir() + "recurve-eval-index-dir";
  fs::create_directories(indexDir + "/index.json");
  EXPECT_NE(run("eval " + indexDir).out.find(indexDir + "/index.json: is a directory"),
            std::string::npos);
}

TEST(EvalCli, DeeplyNestedIndexIsRefusedNamingTheFile) {
  const std::string dir = testing::TempDir() + "recurve-eval-deep";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/index.json") << "{\"seed\":1,\"cases\":" << std::string(50'000, '[');
  const CliRun r = run("eval " + dir);
  EXPECT_EQ(r.status, 2) << r.out;  // was SIGSEGV in Boost's recursive parser
  EXPECT_EQ(r.out, dir + "/index.json: line 1: nested deeper than 32 levels\n");
  // Brackets inside strings are text, not nesting.
  std::ofstream(dir + "/index.json")
      << "{\"seed\":1,\"note\":\"" << std::string(100, '[') << "\",\"cases\":[]}";
  const CliRun strings = run("eval " + dir + " --format csv");
  EXPECT_EQ(
      strings.out,
      dir + "/index.json: \"cases\" must be a non-empty array of cases, got an empty array\n");
  std::ofstream(dir + "/index.json") << std::string(2'000'000, ' ') << "{}";
  EXPECT_NE(run("eval " + dir).out.find("index.json: larger than 1 MiB"), std::string::npos);
}

TEST(EvalCli, DefaultAlgorithmsSkipOtrOverItsLimitWithANote) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir() + "recurve-eval-otr-limit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A 5001-point circle (over otr's 5000) and a 12-point one, each with its truth.
  for (const auto& [name, n] : {std::pair<std::string, int>{"big", 5001}, {"small", 12}}) {
    std::ofstream xy(dir + "/" + name + ".xy"), gt(dir + "/" + name + ".gt");
    xy.precision(17);
    for (int k = 0; k < n; ++k) {
      xy << std::cos(2 * M_PI * k / n) << " " << std::sin(2 * M_PI * k / n) << "\n";
      gt << std::min(k, (k + 1) % n) << " " << std::max(k, (k + 1) % n) << "\n";
    }
  }
  std::ofstream(dir + "/index.json") << "{\"cases\": [{\"name\": \"big\", \"class\": \"c\"}, "
                                        "{\"name\": \"small\", \"class\": \"c\"}]}";
  const CliRun r = run("eval " + dir + " --format csv");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("note: otr skipped on 1 of 2 cases, over the 5000 points it takes on the "
                       "command line: big (5001 points)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\notr,c,0,1,"), std::string::npos) << r.out;  // scored on the small one
  EXPECT_NE(r.out.find("\ncncur,c,0,2,"), std::string::npos) << r.out;
  // Named, otr over its limit still stops the run before anything runs.
  const CliRun named = run("eval " + dir + " --algorithms cncur,otr");
  EXPECT_EQ(named.status, 2) << named.out;
  EXPECT_NE(named.out.find("case big: 5001 points, more than the 5000 otr takes"),
            std::string::npos)
      << named.out;
}

TEST(EvalCli, WriteErrorIsReported) {
  const auto points = writeTemp("eval-full.xy", "0 0\n1 0\n0 1\n");
  const auto truth = writeTemp("eval-full.gt", "0 1\n1 2\n0 2\n");
  const CliRun r = test::runShell(test::cliPath() + " eval --truth " + truth +
                                  " --algorithm cncur " + points + " 2>&1 >/dev/full");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out, "recurve: write error: standard output: No space left on device\n");
}

// An open arc of 7 points: plain CNCUR (delta unset, closed curves only) joins its ends,
// with delta=1.8 it is exact. Written as `ID:NAME=VALUE`, each is a row of its own.
TEST(EvalCli, AlgorithmSpecCarriesParametersAndLabelsTheRow) {
  const auto points = writeTemp("eval-arc.xy",
                                "5 0\n4.844562 1.237018\n4.387913 2.397128\n3.658444 3.408220\n"
                                "2.701512 4.207355\n1.575807 4.745200\n0.353686 4.987475\n");
  const auto truth = writeTemp("eval-arc.gt", "0 1\n1 2\n2 3\n3 4\n4 5\n5 6\n");
  const CliRun r = run("eval --truth " + truth +
                       " --algorithms cncur,cncur:delta=1.8,otr:tolerance=0.05:relevance=2"
                       " --format csv " +
                       points);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\ncncur,0,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\ncncur (delta=1.8),1,1,1,1,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\notr (tolerance=0.05; relevance=2),"), std::string::npos) << r.out;
}

TEST(EvalCli, MalformedAlgorithmSpecNamesTheToken) {
  const auto points = writeTemp("eval-spec.xy", "0 0\n1 0\n0 1\n");
  const auto truth = writeTemp("eval-spec.gt", "0 1\n1 2\n0 2\n");
  const auto eval = [&](const std::string& spec) {
    return run("eval --truth " + truth + " --algorithms '" + spec + "' " + points);
  };
  const std::pair<const char*, const char*> bad[] = {
      {"cncur:delta", "bad parameter 'delta' in algorithm spec 'cncur:delta': expected NAME=VALUE"},
      {"cncur:=1.8", "bad parameter '=1.8'"},
      {"cncur:delta=", "bad parameter 'delta='"},
      {"cncur:delta=abc",
       "bad parameter 'delta=abc' in algorithm spec 'cncur:delta=abc': 'abc' "
       "is not a number"},
      {"cncur:delta=1.8x", "'1.8x' is not a number"},
      {":delta=1.8", "algorithm spec ':delta=1.8' has no algorithm id"},
      {"cncur:delta=2:delta=3", "parameter 'delta' given twice"},
      // Checked by the core before anything runs, not as a failure on every case.
      {"cncur:delt=1.8", "unknown parameter 'delt' for algorithm 'cncur'"},
      {"cncur:delta=0.5", "parameter 'delta' of 'cncur' must be within"},
      {"nope:delta=1.8", "unknown algorithm 'nope'"},
  };
  for (const auto& [spec, message] : bad) {
    const CliRun r = eval(spec);
    EXPECT_EQ(r.status, 2) << spec << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << spec << "\n" << r.out;
    EXPECT_EQ(r.out.find("warning:"), std::string::npos) << spec << "\n" << r.out;
  }
}

TEST(Evaluation, RunsCarryParametersAndLabels) {
  DatasetCase arc;
  arc.name = "arc";
  arc.featureClass = "open";
  for (int k = 0; k < 7; ++k)
    arc.points.push_back({5 * std::cos(0.25 * k), 5 * std::sin(0.25 * k)});
  for (std::uint32_t k = 0; k < 6; ++k) arc.truth.emplace_back(k, k + 1);
  EvaluationRun plain{"cncur", {}}, open{"cncur (delta=1.8)", {}};
  plain.options.algorithm = open.options.algorithm = "cncur";
  open.options.params["delta"] = 1.8;
  const auto results = evaluateDataset({arc}, {plain, open});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].algorithm, "cncur");
  EXPECT_FALSE(results[0].metrics.exact);
  EXPECT_EQ(results[1].algorithm, "cncur (delta=1.8)");
  EXPECT_TRUE(results[1].metrics.exact);
  EvaluationRun bad{"bad", {}};
  bad.options.algorithm = "cncur";
  bad.options.params["delta"] = 0.5;
  EXPECT_THROW(evaluateDataset({arc}, {plain, bad}), Error);
}

TEST(Evaluation, AlgorithmFailuresAreRecordedNotThrown) {
  DatasetCase tiny;
  tiny.name = "two-points";
  tiny.featureClass = "open";
  tiny.points = {{0, 0}, {1, 0}};
  tiny.truth = {{0, 1}};
  const auto results = evaluateDataset({tiny}, {"cncur"});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].error.empty());
  EXPECT_TRUE(results[0].metrics.exact);
  EXPECT_THROW(evaluateDataset({tiny}, {"no-such-algorithm"}), Error);
}

// Floors on the percentage of exactly reconstructed cases per class (and noise level) on
// a fixed-seed dataset, a few points below what was measured when they were set. Raise
// them when an algorithm improves; never lower them. Classes without a floor scored 0.
const std::map<std::string, double> kCncurFloors{
    {"smooth@0", 96},  {"components@0", 34}, {"corners@0", 40},  {"crossings@0", 23},
    {"density@0", 62}, {"noise@0.003", 52},  {"noise@0.01", 21},
};
const std::map<std::string, double> kSigConnectFloors{
    {"smooth@0", 96}, {"corners@0", 84}, {"density@0", 62}, {"noise@0.003", 58}, {"noise@0.01", 27},
};
constexpr std::uint64_t kFloorSeed = 11;

std::map<std::string, double> exactRates(const std::string& id) {
  const auto cases = generateDataset(kFloorSeed);
  std::map<std::string, double> out;
  for (const EvaluationSummary& row : summariseEvaluation(cases, evaluateDataset(cases, {id}))) {
    std::ostringstream key;
    key << row.featureClass << "@" << row.noise;
    out[key.str()] = row.exactPercent;
  }
  return out;
}

void expectFloors(const std::string& id, const std::map<std::string, double>& floors) {
  const auto rates = exactRates(id);
  for (const auto& [key, floor] : floors) {
    ASSERT_TRUE(rates.count(key)) << key;
    EXPECT_GE(rates.at(key), floor) << id << " " << key;
  }
}

TEST(EvalRegression, CncurExactRatesStayAboveFloors) { expectFloors("cncur", kCncurFloors); }

TEST(EvalRegression, SigConnect2dExactRatesStayAboveFloors) {
  if (!registered("sig-connect2d")) GTEST_SKIP() << "sig-connect2d is not registered yet";
  expectFloors("sig-connect2d", kSigConnectFloors);
}

}  // namespace
}  // namespace recurve
