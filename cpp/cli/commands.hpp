// The `recurve` subcommands, one file each, and what they share. Each takes main's argv
// whole (the subcommand's own arguments start at argv[2]) and returns the exit code;
// errors are thrown for main to report.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

namespace recurve::cli {

int runReconstruct(int argc, char** argv);
int runAlgorithms(int argc, char** argv);
int runBench(int argc, char** argv);
int runBenchEdits(int argc, char** argv);
int runDataset(int argc, char** argv);
int runEval(int argc, char** argv);

// `recurve --help`, also shown by every subcommand's --help.
void printHelp(std::ostream& out);

// The most points the command line runs `algorithm` on: the registry's advisory limit
// (AlgorithmInfo::pointLimit), past which it would run for minutes with no progress to
// show; 0 for none, and for an id the registry does not know (reconstruct() reports it).
std::size_t pointLimitOf(const std::string& algorithm);

// Throws Error when `points` is past the algorithm's limit, suggesting what to use
// instead; `what` names the input.
void checkPointLimit(const std::string& algorithm, std::size_t points, const std::string& what);

// Flushes standard output and throws WriteError when anything written to it failed (a
// full disk, /dev/full): the exit status must not claim success.
void checkStdout();

// Writes a command's whole output and checks it at once, while errno still says why.
void emit(const std::string& text);

}  // namespace recurve::cli
