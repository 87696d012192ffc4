// embind: the ground-truth benchmark, its dataset generator and metrics.
#include <cstdint>

#include "recurve/dataset.hpp"
#include "recurve/metrics.hpp"

#include "convert.hpp"

namespace recurve::wasm {
namespace {

val datasetClassesJs() {
  val list = val::array();
  for (const auto& name : datasetClasses()) list.call<void>("push", name);
  return list;
}

// [{name, featureClass, shape, sampling, noise, xy: Float64Array, truth: Uint32Array,
//   outliers: Uint32Array}].
val generateDatasetJs(double seed) {
  if (!(seed >= 0 && seed <= 9007199254740991.0 &&
        seed == static_cast<double>(static_cast<std::uint64_t>(seed))))
    return errorToJs("the dataset seed must be a non-negative integer", -1);
  return guarded([&] {
    val list = val::array();
    for (const auto& c : generateDataset(static_cast<std::uint64_t>(seed))) {
      val item = val::object();
      item.set("name", c.name);
      item.set("featureClass", c.featureClass);
      item.set("shape", c.shape);
      item.set("sampling", c.sampling);
      item.set("noise", c.noise);
      item.set("xy",
               copyToJs(reinterpret_cast<const double*>(c.points.data()), c.points.size() * 2));
      item.set("truth", edgesToJs(c.truth));
      item.set("outliers", copyToJs(c.outliers.data(), c.outliers.size()));
      list.call<void>("push", item);
    }
    return list;
  });
}

// Metrics of `edges` against `truthEdges` (both flat pairs) over the points `xy`.
val evaluateJs(const val& xy, const val& edges, const val& truthEdges) {
  return guarded([&] {
    const std::vector<Point> points = pointsFromJs(xy);
    const std::vector<Edge> truth = edgesFromJs(truthEdges);
    const Metrics m =
        evaluateReconstruction(points, edgesFromJs(edges), truth, truthOutliers(points, truth));
    val out = val::object();
    out.set("exact", m.exact);
    out.set("edges", static_cast<double>(m.edges));
    out.set("truthEdges", static_cast<double>(m.truthEdges));
    out.set("matchedEdges", static_cast<double>(m.matchedEdges));
    out.set("precision", m.precision);
    out.set("recall", m.recall);
    out.set("f1", m.f1);
    out.set("hausdorff", m.hausdorff);
    out.set("rms", m.rms);
    out.set("curves", static_cast<double>(m.curves));
    out.set("truthCurves", static_cast<double>(m.truthCurves));
    out.set("openEnds", static_cast<double>(m.openEnds));
    out.set("truthOpenEnds", static_cast<double>(m.truthOpenEnds));
    out.set("manifold", m.manifold);
    out.set("components", static_cast<double>(m.components));
    out.set("truthComponents", static_cast<double>(m.truthComponents));
    out.set("cycles", static_cast<double>(m.cycles));
    out.set("truthCycles", static_cast<double>(m.truthCycles));
    out.set("topologyCorrect", m.topologyCorrect);
    out.set("truthOutliers", static_cast<double>(m.truthOutliers));
    out.set("outliersLeftOut", static_cast<double>(m.outliersLeftOut));
    out.set("outlierPrecision", m.outlierPrecision);
    return out;
  });
}

}  // namespace
}  // namespace recurve::wasm

EMSCRIPTEN_BINDINGS(recurve_dataset) {
  using namespace recurve::wasm;
  emscripten::function("datasetClasses", &datasetClassesJs);
  emscripten::function("generateDataset", &generateDatasetJs);
  emscripten::function("evaluate", &evaluateJs);
}
