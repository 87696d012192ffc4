// The CLI as a person runs it: real process, real files, exit codes and messages.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

struct CliRun {
  int status;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(RECURVE_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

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

TEST(Cli, HelpListsFormatsAndAlgorithms) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--format"), std::string::npos);
  EXPECT_NE(r.out.find("cncur"), std::string::npos);
}

}  // namespace
