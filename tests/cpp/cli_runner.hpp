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
  int status;       // the exit code, or 128 + the signal that killed it (139: SIGSEGV)
  std::string out;  // what the command wrote to the pipe
};

// Runs `command` with /bin/sh and collects what it writes to standard output.
inline CliRun runShell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  const int status = pclose(pipe);
  // A crash must not pass for exit code 0.
  return {WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status), out};
}

inline std::string cliPath() { return RECURVE_CLI; }

// `recurve ARGS` with standard output and standard error together.
inline CliRun runCli(const std::string& args) { return runShell(cliPath() + " " + args + " 2>&1"); }

// Writes `text` to a file in the test's temporary directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace recurve::test
