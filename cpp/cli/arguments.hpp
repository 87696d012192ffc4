// The one argument parser behind every `recurve` subcommand: a subcommand lists its
// options, each taking one value, its flags, taking none, and how many positional
// arguments it accepts. An option or flag given twice is an Error (exit code 2), as a
// parameter given twice in an `eval --algorithms` spec is: no silent "last one wins".
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace recurve::cli {

// A malformed command line: reported with a pointer to --help, exit code 64.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Command {
  std::string name;  // in messages: "unknown NAME option '--x'"
  // `--NAME VALUE` handlers by option name, dashes included.
  std::vector<std::pair<std::string, std::function<void(const std::string& value)>>> options;
  // When set, `--NAME VALUE` for any other NAME goes here (reconstruct's parameters), and
  // a bare `--` is a positional argument; otherwise an unknown option is a UsageError.
  std::function<void(const std::string& name, const std::string& value)> anyOption;
  // Positional arguments in order; more than these is a UsageError.
  std::vector<std::string*> positional;
  // `--NAME` flags without a value, by name, dashes included.
  std::vector<std::pair<std::string, std::function<void()>>> flags{};
};

// Parses argv[first..argc) for `command`. Returns false when --help or -h came first
// (the caller prints the help), true otherwise.
bool parseArguments(const Command& command, int argc, char** argv, int first = 2);

// Items of a comma-separated list, empty items skipped.
std::vector<std::string> splitList(const std::string& text);

// The whole of `text` as a number (strtod syntax); false when it is not one.
bool toNumber(const std::string& text, double& value);

// Checked counts from option values; each throws recurve::Error naming the option and
// the value (exit code 2).
std::size_t parseCount(const std::string& option, const std::string& text);
int parsePositive(const std::string& option, const std::string& text);
// Decimal digits only, 0 to 2^64 - 1: other text is a UsageError, digits past the range
// an Error naming the option and the value.
std::uint64_t parseUnsigned64(const std::string& option, const std::string& text);

}  // namespace recurve::cli
