// NN-crust (Dey, Kumar 1999): each sample keeps the edge to its nearest neighbour and the
// shortest edge to a "half neighbour", a neighbour at least 90 degrees away from the
// first edge. Both are Delaunay edges, so only Delaunay neighbours are searched. Made for
// closed curves: at an open curve's end the half neighbour is some sample across the gap.
#include "algorithms/local_rules.hpp"

namespace recurve {
namespace {

AlgorithmOutput runNnCrust(const DelaunayGraph& g, const Params& params) {
  return local::runLocal(g, local::NnCrustRule(params));
}

}  // namespace

const Algorithm& nnCrustAlgorithm() {
  static const Algorithm algorithm{
      {"nn-crust",
       "NN-crust",
       "Dey-Kumar NN-crust: each point's nearest neighbour plus its nearest neighbour on the "
       "other side; for closed, densely sampled curves.",
       {}},
      false,
      runNnCrust};
  return algorithm;
}

}  // namespace recurve
