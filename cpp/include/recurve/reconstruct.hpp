// The single entry point: reconstruct(points, options), dispatched by algorithm name.
#pragma once

#include <cstddef>
#include <optional>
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
  // What it means and when to change it, for a person choosing (empty in the wasm build,
  // whose page reads it from its generated list).
  std::string whenToChange;
  // The value the app starts with, which turns an optional parameter on (CNCUR's delta);
  // nullopt, the app starts at the default (an optional one off). Stated in every
  // descriptor, as the facts of AlgorithmInfo are.
  std::optional<double> preset;
};

// How an algorithm's time grows with the number of points n: about prior * n^exponent
// milliseconds, a prior at or above the wasm benchmark's figures. The app estimates a run
// from it until it has timed the algorithm itself, and asks before a slow one.
struct CostGrowth {
  double exponent;
  double prior;
};

// Advisory: past this many points the algorithm would run for minutes with no progress to
// show, so the command line refuses it and suggests `instead`. 0: no limit.
struct PointLimit {
  std::size_t points;
  std::string instead;
};

struct Capabilities {
  // Its result can depend on an order other than the points' own: CGAL's OTR decides
  // ties in memory order, so two builds (native, wasm) can give different curves.
  bool dependsOnOrder;
  // Always one closed curve through every point, whatever the samples (open curves and
  // several curves come out joined).
  bool closedCurvesOnly;
  // Its curves may pass through a subset of the points (the others get no edge).
  bool simplifies;
};

// An algorithm's facts: what the app, the CLI and the tests know of it, all here. Its
// descriptor states every one: the fields after `params` have no defaults, so that the
// build warns (and CI, with -Werror, fails) at a descriptor that leaves one out.
struct AlgorithmInfo {
  std::string id;           // e.g. "cncur"
  std::string name;         // e.g. "CNCUR"
  std::string description;  // one sentence for the UI and --help
  std::vector<ParamInfo> params;
  // Two or three sentences on the method, and the paper (or document) it comes from, for a
  // person choosing (empty in the wasm build, whose page reads them from its generated list).
  std::string summary;
  std::string source;
  CostGrowth cost;
  PointLimit pointLimit;
  Capabilities capabilities;
  // True for a local algorithm, whose Session updates the result in place after an edit
  // (see session.hpp); false for a global one, recomputed from scratch. The registry sets
  // it from the algorithm's rule.
  bool incremental = false;
};

// All registered algorithms, in display order; the first is the default (Options::algorithm).
const std::vector<AlgorithmInfo>& algorithms();

// Throws InputError for bad points (naming the first bad index) and Error for an
// unknown algorithm or an out-of-range parameter. Never aborts.
Result reconstruct(const std::vector<Point>& points, const Options& options);

}  // namespace recurve
