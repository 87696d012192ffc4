// sigdt: the SIG-based initial graph (Delaunay edges whose spheres of influence touch,
// leaf elimination, degree reduction; the steps are in sig_graph.cpp). It reconstructs
// open curves and several curves.
#include "algorithms/algorithm.hpp"
#include "algorithms/sig/sig_graph.hpp"

namespace recurve {
namespace {

// Chosen by measurement on open arcs and unevenly sampled closed curves (see
// eliminateLeaves in sig_graph.hpp): smaller values open more ends.
constexpr double kDefaultRho = 4.0;

AlgorithmOutput runSigdt(const DelaunayGraph& g, const Params& params, StageRecorder* stages) {
  const double rho = paramOr(params, "rho", kDefaultRho);
  const sig::Lengths lengths = sig::measure(g);
  AlgorithmOutput out;
  out.edges = sig::initialGraph(g, lengths, rho, stages).edges(g);
  return out;
}

}  // namespace

const Algorithm& sigdtAlgorithm() {
  static const Algorithm algorithm{
      {
          "sigdt",
          "SIG ∩ Delaunay",
          "Delaunay edges whose spheres of influence touch, with leaf elimination and degree "
          "reduction; reconstructs open curves and several curves.",
          {{"rho", "ρ (open ends)",
            "A curve end is joined on only by an edge within ρ times the sum of both points' "
            "nearest-neighbour distances; smaller ρ leaves more curves open.",
            kDefaultRho, 1.0, 20.0, false,
            RECURVE_ABOUT("ρ decides which leaves are joined: only by an edge within ρ times the "
                          "sum of both points’ nearest-neighbour distances. Lower ρ leaves more "
                          "curves open; raise it when gaps in sparse or noisy samples stay open "
                          "that should close."),
            std::nullopt}},
          RECURVE_ABOUT("Keeps the Delaunay edges whose two points’ spheres of influence (discs "
                        "as wide as each point’s nearest-neighbour distance) overlap, then joins "
                        "every leaf to a neighbour by its shortest Delaunay edge and cuts points "
                        "of degree above two back to two. It reconstructs open curves and several "
                        "curves, and keeps sharp corners."),
          RECURVE_ABOUT("“SIG-based Curve Reconstruction” (the spheres-of-influence graph is from "
                        "Toussaint’s “A graph-theoretical primal sketch”, 1988)."),
          // Cost: near-linear (Delaunay plus local work): the wasm bench has it at about 0.2 s
          // for 1e5 points and 2.3-2.8 s for 1e6 on a curve (this prior: 0.24 s and 3 s);
          // n^1.1 so that extrapolating up from small drawings errs on the slow side.
          {1.1, 7.5e-4},
          {0, ""},               // no point limit
          {false, false, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      runSigdt};
  return algorithm;
}

}  // namespace recurve
