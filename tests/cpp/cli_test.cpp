// The CLI as a person runs it: real process, real files, exit codes and messages.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace {

using recurve::test::CliRun;
using recurve::test::writeTemp;
const auto run = recurve::test::runCli;

TEST(Cli, SquareEdgesInInputOrder) {
  const auto path = writeTemp("square.xy", "# a square\n0 0\n1,0\n\n1 1\n0 1\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "0 1\n0 3\n1 2\n2 3\n");
}

TEST(Cli, NonFiniteCoordinateNamesFileAndLine) {
  const auto path = writeTemp("bad.xy", "0 0\n# comment\n1 nan\n1 1\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3:"), std::string::npos) << r.out;
}

TEST(Cli, UnparsableLineNamesFileAndLine) {
  const auto path = writeTemp("junk.xy", "0 0\n1 0\nhello world\n");
  const CliRun r = run("reconstruct " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3:"), std::string::npos) << r.out;
}

TEST(Cli, JsonAndPolylinesFormats) {
  const auto path = writeTemp("tri.xy", "0 0\n2 0\n1 2\n");
  const CliRun json = run("reconstruct --format json " + path);
  EXPECT_EQ(json.status, 0);
  EXPECT_NE(json.out.find("\"edges\":[[0,1],[0,2],[1,2]]"), std::string::npos) << json.out;
  const CliRun lines = run("reconstruct --format polylines " + path);
  EXPECT_EQ(lines.out, "closed 0 1 2\n");
}

TEST(Cli, UnknownAlgorithmIsReported) {
  const auto path = writeTemp("two.xy", "0 0\n1 0\n");
  const CliRun r = run("reconstruct --algorithm nope " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown algorithm 'nope'"), std::string::npos);
}

TEST(Cli, BenchCountsAreCheckedAndNamed) {
  for (const std::string& args :
       {std::string("bench --sizes 1000,abc"), std::string("bench --sizes -5"),
        std::string("bench --sizes 2.5"), std::string("bench --repeats x"),
        std::string("bench --repeats 0"), std::string("bench-edits --edits 3x")}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    const std::string option =
        args.substr(args.find("--"), args.find(' ', args.find("--")) - args.find("--"));
    const std::string value = args.substr(args.rfind(' ') + 1);
    const std::string bad = option == "--sizes" ? value.substr(value.rfind(',') + 1) : value;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << ": " << r.out;
    EXPECT_NE(r.out.find("'" + bad + "'"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Cli, AlgorithmsSaysWhichAreIncremental) {
  const CliRun r = run("algorithms");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("cncur\tCNCUR\t"), std::string::npos);
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const std::string last = line.substr(line.rfind('\t') + 1);
    const bool local = line.rfind("cncur\t", 0) == 0 || line.rfind("nn-crust\t", 0) == 0;
    EXPECT_EQ(last, local ? "incremental" : "global") << line;
  }
}

TEST(Cli, HelpListsFormatsAndAlgorithms) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--format"), std::string::npos);
  EXPECT_NE(r.out.find("cncur"), std::string::npos);
}

}  // namespace
