// The single entry point: reconstruct(points, options), dispatched by algorithm name.
#pragma once

#include <string>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

struct ParamInfo {
  std::string name;         // key in Options::params
  std::string label;        // short text for a UI control
  std::string description;  // one sentence
  double defaultValue = 0;  // used when the key is absent, unless optional is set
  double min = 0;
  double max = 0;
  bool optional = false;  // absent means "off" (e.g. CNCUR's delta)
};

struct AlgorithmInfo {
  std::string id;           // e.g. "cncur"
  std::string name;         // e.g. "CNCUR"
  std::string description;  // one sentence for the UI and --help
  std::vector<ParamInfo> params;
  // True for a local algorithm, whose Session updates the result in place after an edit
  // (see session.hpp); false for a global one, recomputed from scratch.
  bool incremental = false;
};

// All registered algorithms, in display order.
const std::vector<AlgorithmInfo>& algorithms();

// Throws InputError for bad points (naming the first bad index) and Error for an
// unknown algorithm or an out-of-range parameter. Never aborts.
Result reconstruct(const std::vector<Point>& points, const Options& options);

}  // namespace recurve
