// What an algorithm file provides to the registry.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "algorithms/stages.hpp"
#include "core/delaunay.hpp"
#include "recurve/reconstruct.hpp"

// A descriptor's About texts (AlgorithmInfo::summary and source, ParamInfo::whenToChange)
// are for a person choosing an algorithm: the page reads them from its generated algorithm
// list, which .ci/algorithm-list.mjs writes from the native CLI, so the wasm build leaves
// them out (RECURVE_WITHOUT_ABOUT_TEXT, about 2 KB gzipped) and holds empty strings there.
#ifdef RECURVE_WITHOUT_ABOUT_TEXT
#define RECURVE_ABOUT(text) ""
#else
#define RECURVE_ABOUT(text) text
#endif

namespace recurve {

struct AlgorithmOutput {
  std::vector<Edge> edges;  // over vertex ids of the DelaunayGraph, any order, first < second
  std::vector<std::string> warnings;
  // Optional: the algorithm's intermediate graph (e.g. the SIG initial graph that
  // sig-connect2d inflates and sculpts), over vertex ids, for display.
  std::vector<Edge> graphEdges;
  // Optional: the denoised proxy (its own points, edges over them), for display.
  std::vector<Point> proxyPoints;
  std::vector<Edge> proxyEdges;
  // Optional: vertex ids left out as stray points (they have no edge).
  std::vector<std::uint32_t> outliers;
  // Set by an algorithm with a window reach (Algorithm::windowReach) when some decision
  // read more than a neighbourhood: a whole piece's median, or a count over all samples.
  // A Session then cannot take a window's result for the whole one, and recomputes all.
  bool readsWholePieces = false;
};

namespace local {
class Rule;
}

struct Algorithm {
  AlgorithmInfo info;  // the registry sets info.incremental from localRule and windowReach
  bool needsTriangles = false;
  // `stages` is null unless the caller asked for stages; an algorithm that records its own
  // ends with the stage whose edges are its output (the registry records the Delaunay
  // stage before, and a result stage for algorithms that record none).
  AlgorithmOutput (*run)(const DelaunayGraph& graph, const Params& params,
                         StageRecorder* stages) = nullptr;
  // For a local algorithm (local_rules.hpp), its per-vertex rule, which lets a Session
  // update the result in place after an edit; null for a global algorithm.
  std::unique_ptr<const local::Rule> (*localRule)(const Params& params) = nullptr;
  // The smallest spacing, as a fraction of the bounding box's larger side, that the
  // algorithm's floating-point arithmetic resolves; 0 when its decisions stay right at any
  // spread of scales (scaled comparisons, exact predicates). reconstruct() refuses input
  // whose closest pair is closer than that instead of returning wrong curves. Even in its
  // power-of-two frame, a k-th power of a spacing below 2^(-1022/k) of the box underflows:
  // squared distances (k = 2) are resolved to 1e-150, CGAL's squared circumradii (k = 6)
  // to 1e-50, each a margin of 1e8 above where the products leave the normal range.
  double resolves = 1e-150;
  // For an algorithm whose decisions, but for those it flags (readsWholePieces), look no
  // further than a few local spacings: how many spacings from an edit its result can
  // change. A Session then recomputes only a window of about this radius around an edit
  // (session.cpp says how it checks the window was wide enough); 0 for the others.
  double windowReach = 0;
};

// reconstruct() (recurve/reconstruct.hpp), also saying whether the algorithm flagged a
// decision that read whole pieces (AlgorithmOutput::readsWholePieces).
Result reconstructFlagged(const std::vector<Point>& points, const Options& options,
                          bool& readsWholePieces);

// The algorithm's run (no stages) on a part of a Delaunay triangulation that a Session
// keeps: `points` (valid, distinct, not all on a line) and the triangulation's `edges`
// among them (first < second), in the power-of-two frame reconstruct() would use for
// these points. Output over indices into `points`, proxy points in their frame.
AlgorithmOutput runOnPart(const std::vector<Point>& points, std::vector<Edge> edges,
                          const Options& options);

// The registered algorithm named by options.algorithm, after checking its parameters.
// Throws Error for an unknown algorithm or a bad parameter, as reconstruct() does.
const Algorithm& checkedAlgorithm(const Options& options);

// A parameter's value, or the fallback when absent.
double paramOr(const Params& params, const std::string& name, double fallback);
bool hasParam(const Params& params, const std::string& name);

}  // namespace recurve
