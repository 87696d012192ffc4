// `recurve algorithms`: the registry, one algorithm per line, tab-separated (id, name,
// description, incremental or global), each followed by its parameters, one per line
// starting with a tab (the option, its label, its description, and its default or
// "off when absent", and its range).
#include <iostream>

#include "commands.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

int runAlgorithms() {
  for (const auto& a : algorithms()) {
    std::cout << a.id << "\t" << a.name << "\t" << a.description << "\t"
              << (a.incremental ? "incremental" : "global") << "\n";
    for (const ParamInfo& p : a.params) {
      std::cout << "\t--" << p.name << "\t" << p.label << "\t" << p.description << "\t";
      if (p.optional)
        std::cout << "off when absent";
      else
        std::cout << "default " << p.defaultValue;
      std::cout << ", " << p.min << " to " << p.max << "\n";
    }
  }
  return 0;
}

}  // namespace recurve::cli
