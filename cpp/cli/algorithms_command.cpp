// `recurve algorithms`: the registry, one algorithm per line, tab-separated.
#include <iostream>

#include "commands.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

int runAlgorithms() {
  for (const auto& a : algorithms()) {
    std::cout << a.id << "\t" << a.name << "\t" << a.description << "\t"
              << (a.incremental ? "incremental" : "global") << "\n";
  }
  return 0;
}

}  // namespace recurve::cli
