// recurve: the native command-line tool. main only picks the subcommand and turns what it
// throws into a message and an exit code; each subcommand parses its arguments and formats
// its output in a file of its own, and all reconstruction logic lives in the core library.
#include <exception>
#include <iostream>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "recurve/point_io.hpp"
#include "recurve/types.hpp"

namespace {

using namespace recurve::cli;

int runCommand(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "--help" || command == "-h" || command == "help") {
    printHelp(std::cout);
    return 0;
  }
  if (command == "reconstruct") return runReconstruct(argc, argv);
  if (command == "algorithms") return runAlgorithms(argc, argv);
  if (command == "bench") return runBench(argc, argv);
  if (command == "bench-edits") return runBenchEdits(argc, argv);
  if (command == "dataset") return runDataset(argc, argv);
  if (command == "eval") return runEval(argc, argv);
  throw UsageError(command.empty() ? "missing command" : "unknown command '" + command + "'");
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  try {
    const int status = runCommand(argc, argv);
    checkStdout();
    return status;
  } catch (const UsageError& e) {
    std::cerr << "recurve: " << e.what() << "\nTry 'recurve --help'.\n";
    return 64;
  } catch (const recurve::WriteError& e) {
    std::cerr << "recurve: " << e.what() << "\n";
    return 1;
  } catch (const recurve::Error& e) {  // e.g. unknown algorithm or parameter out of range
    std::cerr << "recurve: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "recurve: " << e.what() << "\n";
    return 1;
  }
}
