// `recurve dataset`: writes the generated ground-truth benchmark into a folder.
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "recurve/dataset.hpp"

namespace recurve::cli {

int runDataset(int argc, char** argv) {
  std::string outdir;
  std::uint64_t seed = kDefaultDatasetSeed;
  bool force = false;
  Command command{"dataset",
                  {{"--seed", [&](const std::string& v) { seed = parseUnsigned64("--seed", v); }}},
                  nullptr,
                  {&outdir}};
  command.flags.emplace_back("--force", [&] { force = true; });
  if (!parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (outdir.empty()) throw UsageError("missing OUTDIR");
  // An earlier dataset (or anything else) in OUTDIR is not written over unasked; an empty
  // folder, such as one from mktemp -d, is fine.
  namespace fs = std::filesystem;
  std::error_code failure;
  const fs::file_status status = fs::status(outdir, failure);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw Error(outdir + ": exists and is not a directory");
    if (!force && !fs::is_empty(outdir, failure))
      throw Error(outdir + ": not empty; pass --force to write the dataset over it");
  }
  const std::vector<DatasetCase> cases = generateDataset(seed);
  writeDatasetFiles(outdir, cases, seed, force ? DatasetWrite::overwrite : DatasetWrite::fresh);
  std::cerr << "recurve: wrote " << cases.size() << " cases to " << outdir << "\n";
  return 0;
}

}  // namespace recurve::cli
