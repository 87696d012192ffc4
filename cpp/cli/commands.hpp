// The `recurve` subcommands, one file each, and what they share. Each takes main's argv
// whole (the subcommand's own arguments start at argv[2]) and returns the exit code;
// errors are thrown for main to report.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

namespace recurve::cli {

int runReconstruct(int argc, char** argv);
int runAlgorithms();
int runBench(int argc, char** argv);
int runBenchEdits(int argc, char** argv);
int runDataset(int argc, char** argv);
int runEval(int argc, char** argv);

// `recurve --help`, also shown by every subcommand's --help.
void printHelp(std::ostream& out);

// OTR's cost grows with about the square of the point count (a 45 x 45 grid takes 9 s, a
// 100 x 100 one 145 s, with no progress to show), so the CLI refuses it past this.
constexpr std::size_t kOtrMaxPoints = 5000;

// Throws Error when `algorithm` is otr and `points` is past kOtrMaxPoints; `what` names
// the input.
void checkOtrSize(const std::string& algorithm, std::size_t points, const std::string& what);

// Flushes standard output and throws WriteError when anything written to it failed (a
// full disk, /dev/full): the exit status must not claim success.
void checkStdout();

// Writes a command's whole output and checks it at once, while errno still says why.
void emit(const std::string& text);

}  // namespace recurve::cli
