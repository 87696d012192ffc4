// The algorithm registry: the list of algorithms, each one's descriptor (its facts, see
// AlgorithmInfo), and the checks of an algorithm name and its parameters.
#include <algorithm>
#include <cmath>
#include <string>

#include "algorithms/algorithm.hpp"
#include "recurve/reconstruct.hpp"

// Adding an algorithm: one file defining `const Algorithm& <name>Algorithm()`, whose
// descriptor states every fact of AlgorithmInfo (tests/cpp/algorithms_test.cpp refuses one
// left out; a local algorithm also fills Algorithm::localRule, see local_rules.hpp), and
// one entry in this list. The first entry is the default (Options::algorithm).
#define RECURVE_ALGORITHMS(X) \
  X(auto)                     \
  X(cncur)                    \
  X(crust)                    \
  X(nnCrust)                  \
  X(otr)                      \
  X(alpha)                    \
  X(sigdt)                    \
  X(sigConnect2d)

namespace recurve {

#define RECURVE_DECLARE(name) const Algorithm& name##Algorithm();
RECURVE_ALGORITHMS(RECURVE_DECLARE)
#undef RECURVE_DECLARE

namespace {

// Copies of the algorithms' entries, each with info.incremental derived from its rule or
// window reach so the two cannot disagree.
const std::vector<Algorithm>& entries() {
  static const std::vector<Algorithm> all = [] {
#define RECURVE_ENTRY(name) &name##Algorithm(),
    std::vector<Algorithm> out;
    for (const Algorithm* a : {RECURVE_ALGORITHMS(RECURVE_ENTRY)}) {
      out.push_back(*a);
      out.back().info.incremental = a->localRule != nullptr || a->windowReach > 0;
    }
#undef RECURVE_ENTRY
    return out;
  }();
  return all;
}

const Algorithm& findAlgorithm(const std::string& id) {
  for (const Algorithm& a : entries()) {
    if (a.info.id == id) return a;
  }
  std::string known;
  for (const Algorithm& a : entries()) known += (known.empty() ? "" : ", ") + a.info.id;
  throw Error("unknown algorithm '" + id + "' (known: " + known + ")");
}

void checkParams(const AlgorithmInfo& info, const Params& params) {
  for (const auto& entry : params) {
    const std::string& name = entry.first;
    const double value = entry.second;
    auto it = std::find_if(info.params.begin(), info.params.end(),
                           [&](const ParamInfo& p) { return p.name == name; });
    if (it == info.params.end()) {
      throw Error("unknown parameter '" + name + "' for algorithm '" + info.id + "'");
    }
    if (!std::isfinite(value) || value < it->min || value > it->max) {
      throw Error("parameter '" + name + "' of '" + info.id + "' must be within [" +
                  std::to_string(it->min) + ", " + std::to_string(it->max) + "]");
    }
  }
}

}  // namespace

const Algorithm& checkedAlgorithm(const Options& options) {
  const Algorithm& algorithm = findAlgorithm(options.algorithm);
  checkParams(algorithm.info, options.params);
  return algorithm;
}

double paramOr(const Params& params, const std::string& name, double fallback) {
  auto it = params.find(name);
  return it == params.end() ? fallback : it->second;
}

bool hasParam(const Params& params, const std::string& name) { return params.count(name) != 0; }

const std::vector<AlgorithmInfo>& algorithms() {
  static const std::vector<AlgorithmInfo> infos = [] {
    std::vector<AlgorithmInfo> out;
    for (const Algorithm& a : entries()) out.push_back(a.info);
    return out;
  }();
  return infos;
}

}  // namespace recurve
