// Runs the real `recurve` CLI from tests: exit status and combined output.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

namespace recurve::test {

struct CliRun {
  int status;
  std::string out;  // standard output and standard error together
};

inline CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(RECURVE_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

// Writes `text` to a file in the test's temporary directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace recurve::test
