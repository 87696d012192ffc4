// embind: reconstruct(), the algorithm registry, the Delaunay edges, the speed benchmark
// and a heap warm-up.
#include "recurve/benchmark.hpp"
#include "recurve/delaunay_edges.hpp"
#include "recurve/reconstruct.hpp"

#include "convert.hpp"

#include <algorithm>
#include <cstdlib>

namespace recurve::wasm {
namespace {

val reconstructJs(const val& xy, const std::string& algorithm, const val& params) {
  return guarded(
      [&] { return resultToJs(reconstruct(pointsFromJs(xy), optionsFromJs(algorithm, params))); });
}

// reconstruct() with Options::stages set: the result also carries its stages.
val reconstructWithStagesJs(const val& xy, const std::string& algorithm, const val& params) {
  return guarded([&] {
    Options options = optionsFromJs(algorithm, params);
    options.stages = true;
    return resultToJs(reconstruct(pointsFromJs(xy), options));
  });
}

// The descriptors without their About texts, which the wasm build leaves out (see
// RECURVE_ABOUT); `recurve algorithms --format json` lists them with the same fields.
val algorithmsJs() {
  val list = val::array();
  for (const auto& a : algorithms()) {
    val info = val::object();
    info.set("id", a.id);
    info.set("name", a.name);
    info.set("description", a.description);
    info.set("incremental", a.incremental);
    val params = val::array();
    for (const auto& p : a.params) {
      val param = val::object();
      param.set("name", p.name);
      param.set("label", p.label);
      param.set("description", p.description);
      param.set("defaultValue", p.defaultValue);
      param.set("min", p.min);
      param.set("max", p.max);
      param.set("optional", p.optional);
      if (p.preset) param.set("preset", *p.preset);
      params.call<void>("push", param);
    }
    info.set("params", params);
    val cost = val::object();
    cost.set("exponent", a.cost.exponent);
    cost.set("prior", a.cost.prior);
    info.set("cost", cost);
    val limit = val::object();
    limit.set("points", static_cast<double>(a.pointLimit.points));
    limit.set("instead", a.pointLimit.instead);
    info.set("pointLimit", limit);
    val capabilities = val::object();
    capabilities.set("dependsOnOrder", a.capabilities.dependsOnOrder);
    capabilities.set("closedCurvesOnly", a.capabilities.closedCurvesOnly);
    capabilities.set("simplifies", a.capabilities.simplifies);
    info.set("capabilities", capabilities);
    list.call<void>("push", info);
  }
  return list;
}

val benchmarkShapeJs(const std::string& shape, double n, const std::string& algorithm,
                     const val& params, int repeats) {
  return guarded([&] {
    const auto points = benchmarkPoints(shape, static_cast<std::size_t>(n));
    const auto t = benchmarkAlgorithm(points, optionsFromJs(algorithm, params), repeats);
    val out = val::object();
    out.set("delaunayMilliseconds", t.delaunayMilliseconds);
    out.set("reconstructMilliseconds", t.reconstructMilliseconds);
    out.set("edges", static_cast<double>(t.edges));
    return out;
  });
}

val benchmarkJs(double n, const std::string& algorithm, const val& params, int repeats) {
  return benchmarkShapeJs("curve", n, algorithm, params, repeats);
}

// The Delaunay edges as flat pairs of caller indices, or {error, index}.
val delaunayEdgesJs(const val& xy) {
  return guarded([&] {
    const auto edges = delaunayEdges(pointsFromJs(xy));
    return edgesToJs(edges);
  });
}

// Touches `megabytes` of fresh heap once and frees it. Wasm memory never shrinks, so its
// pages stay committed and a later large run does not fault on each new one.
void prefaultHeapJs(double megabytes) {
  const double clamped = std::clamp(megabytes, 0.0, 1024.0);
  const auto bytes = static_cast<std::size_t>(clamped * 1048576.0);
  auto* block = static_cast<volatile unsigned char*>(std::malloc(bytes));
  if (block == nullptr) return;
  for (std::size_t k = 0; k < bytes; k += 4096) block[k] = 1;
  std::free(const_cast<unsigned char*>(block));
}

}  // namespace
}  // namespace recurve::wasm

EMSCRIPTEN_BINDINGS(recurve_reconstruct) {
  using namespace recurve::wasm;
  emscripten::function("reconstruct", &reconstructJs);
  emscripten::function("reconstructWithStages", &reconstructWithStagesJs);
  emscripten::function("algorithms", &algorithmsJs);
  emscripten::function("benchmark", &benchmarkJs);
  emscripten::function("benchmarkShape", &benchmarkShapeJs);
  emscripten::function("delaunayEdges", &delaunayEdgesJs);
  emscripten::function("prefaultHeap", &prefaultHeapJs);
}
