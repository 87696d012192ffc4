// CNCUR: keep each point's two shortest Delaunay edges; with delta set, drop the longer
// one when it is at least delta times the shorter (open curve ends).
#include "algorithms/local_rules.hpp"

namespace recurve {
namespace {

AlgorithmOutput runCncur(const DelaunayGraph& g, const Params& params) {
  return local::runLocal(g, local::CncurRule(params));
}

}  // namespace

const Algorithm& cncurAlgorithm() {
  static const Algorithm algorithm{
      {"cncur",
       "CNCUR",
       "Keeps each point's two shortest Delaunay edges; delta drops the longer one at open "
       "curve ends.",
       {{"delta", "δ (open curves)",
         "Drop a point's second edge when it is at least δ times its first; unset = closed "
         "curves only.",
         1.8, 1.0, 10.0, true}}},
      false,
      runCncur};
  return algorithm;
}

}  // namespace recurve
