// embind bindings: conversion between JS values and the C++ API only. Results are plain
// JS objects holding copied typed arrays, so no embind handle ever reaches JS and none
// can leak. Core errors come back as {error, index} for the TS wrapper to throw.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstring>

#include "recurve/benchmark.hpp"
#include "recurve/dataset.hpp"
#include "recurve/delaunay_edges.hpp"
#include "recurve/metrics.hpp"
#include "recurve/reconstruct.hpp"

using emscripten::val;

namespace {

template <typename T>
val copyToJs(const T* data, std::size_t count) {
  return val(emscripten::typed_memory_view(count, data)).call<val>("slice");
}

// Copies an interleaved Float64Array [x0, y0, x1, y1, ...] into points in one bulk set().
std::vector<recurve::Point> pointsFromJs(const val& xy) {
  const std::size_t length = xy["length"].as<std::size_t>();
  std::vector<recurve::Point> points(length / 2);
  static_assert(sizeof(recurve::Point) == 2 * sizeof(double), "Point must be two packed doubles");
  val view(
      emscripten::typed_memory_view(points.size() * 2, reinterpret_cast<double*>(points.data())));
  view.call<void>("set", xy.call<val>("subarray", 0, points.size() * 2));
  return points;
}

recurve::Options optionsFromJs(const std::string& algorithm, const val& params) {
  recurve::Options options;
  options.algorithm = algorithm;
  const val keys = val::global("Object").call<val>("keys", params);
  const std::size_t count = keys["length"].as<std::size_t>();
  for (std::size_t i = 0; i < count; ++i) {
    const std::string key = keys[i].as<std::string>();
    options.params[key] = params[key].as<double>();
  }
  return options;
}

val errorToJs(const std::string& message, double index) {
  val out = val::object();
  out.set("error", message);
  out.set("index", index);
  return out;
}

// Runs `body` and turns every exception into an {error, index} object, so nothing thrown
// in the core crosses into JS as a bare wasm exception.
template <typename Body>
val guarded(Body&& body) {
  try {
    return body();
  } catch (const recurve::InputError& e) {
    return errorToJs(e.what(), e.index() == recurve::InputError::kNoIndex
                                   ? -1.0
                                   : static_cast<double>(e.index()));
  } catch (const std::bad_alloc&) {
    return errorToJs("out of memory: the input is too large for this browser tab", -1);
  } catch (const std::exception& e) {
    return errorToJs(e.what(), -1);
  }
}

val resultToJs(const recurve::Result& r) {
  val out = val::object();
  out.set("edges",
          copyToJs(reinterpret_cast<const std::uint32_t*>(r.edges.data()), r.edges.size() * 2));
  std::vector<std::uint32_t> offsets{0}, indices;
  std::vector<std::uint8_t> closed;
  for (const auto& line : r.polylines) {
    indices.insert(indices.end(), line.indices.begin(), line.indices.end());
    offsets.push_back(static_cast<std::uint32_t>(indices.size()));
    closed.push_back(line.closed ? 1 : 0);
  }
  if (!r.graphEdges.empty()) {
    out.set("graphEdges", copyToJs(reinterpret_cast<const std::uint32_t*>(r.graphEdges.data()),
                                   r.graphEdges.size() * 2));
  }
  out.set("polylineOffsets", copyToJs(offsets.data(), offsets.size()));
  out.set("polylineIndices", copyToJs(indices.data(), indices.size()));
  out.set("polylineClosed", copyToJs(closed.data(), closed.size()));
  val stats = val::object();
  stats.set("points", static_cast<double>(r.stats.points));
  stats.set("duplicatesMerged", static_cast<double>(r.stats.duplicatesMerged));
  stats.set("edges", static_cast<double>(r.stats.edges));
  stats.set("curves", static_cast<double>(r.stats.curves));
  stats.set("milliseconds", r.stats.milliseconds);
  out.set("stats", stats);
  val warnings = val::array();
  for (const auto& w : r.warnings) warnings.call<void>("push", w);
  out.set("warnings", warnings);
  return out;
}

val reconstructJs(const val& xy, const std::string& algorithm, const val& params) {
  return guarded([&] {
    return resultToJs(recurve::reconstruct(pointsFromJs(xy), optionsFromJs(algorithm, params)));
  });
}

val algorithmsJs() {
  val list = val::array();
  for (const auto& a : recurve::algorithms()) {
    val info = val::object();
    info.set("id", a.id);
    info.set("name", a.name);
    info.set("description", a.description);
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
      params.call<void>("push", param);
    }
    info.set("params", params);
    list.call<void>("push", info);
  }
  return list;
}

val benchmarkJs(double n, const std::string& algorithm, const val& params, int repeats) {
  return guarded([&] {
    const auto points = recurve::benchmarkCurve(static_cast<std::size_t>(n));
    const auto t = recurve::benchmarkAlgorithm(points, optionsFromJs(algorithm, params), repeats);
    val out = val::object();
    out.set("delaunayMilliseconds", t.delaunayMilliseconds);
    out.set("reconstructMilliseconds", t.reconstructMilliseconds);
    out.set("edges", static_cast<double>(t.edges));
    return out;
  });
}

// The Delaunay edges as flat pairs of caller indices, or {error, index}.
val delaunayEdgesJs(const val& xy) {
  return guarded([&] {
    const auto edges = recurve::delaunayEdges(pointsFromJs(xy));
    return copyToJs(reinterpret_cast<const std::uint32_t*>(edges.data()), edges.size() * 2);
  });
}

}  // namespace

// ---- Ground-truth benchmark: dataset generator and metrics (issue 4) -------------------
namespace {

// Flat pairs [i0, j0, i1, j1, ...] (a Uint32Array or a plain array) as edges.
std::vector<recurve::Edge> edgesFromJs(const val& flat) {
  const val typed = val::global("Uint32Array").new_(flat);
  std::vector<recurve::Edge> edges(typed["length"].as<std::size_t>() / 2);
  static_assert(sizeof(recurve::Edge) == 2 * sizeof(std::uint32_t), "Edge must be two packed ints");
  val view(emscripten::typed_memory_view(edges.size() * 2,
                                         reinterpret_cast<std::uint32_t*>(edges.data())));
  view.call<void>("set", typed.call<val>("subarray", 0, edges.size() * 2));
  return edges;
}

val datasetClassesJs() {
  val list = val::array();
  for (const auto& name : recurve::datasetClasses()) list.call<void>("push", name);
  return list;
}

// [{name, featureClass, shape, sampling, noise, xy: Float64Array, truth: Uint32Array}].
val generateDatasetJs(double seed) {
  if (!(seed >= 0 && seed <= 9007199254740991.0 &&
        seed == static_cast<double>(static_cast<std::uint64_t>(seed))))
    return errorToJs("the dataset seed must be a non-negative integer", -1);
  return guarded([&] {
    val list = val::array();
    for (const auto& c : recurve::generateDataset(static_cast<std::uint64_t>(seed))) {
      val item = val::object();
      item.set("name", c.name);
      item.set("featureClass", c.featureClass);
      item.set("shape", c.shape);
      item.set("sampling", c.sampling);
      item.set("noise", c.noise);
      item.set("xy",
               copyToJs(reinterpret_cast<const double*>(c.points.data()), c.points.size() * 2));
      item.set("truth", copyToJs(reinterpret_cast<const std::uint32_t*>(c.truth.data()),
                                 c.truth.size() * 2));
      list.call<void>("push", item);
    }
    return list;
  });
}

// Metrics of `edges` against `truthEdges` (both flat pairs) over the points `xy`.
val evaluateJs(const val& xy, const val& edges, const val& truthEdges) {
  return guarded([&] {
    const recurve::Metrics m = recurve::evaluateReconstruction(pointsFromJs(xy), edgesFromJs(edges),
                                                               edgesFromJs(truthEdges));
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
    return out;
  });
}

}  // namespace
// ---- end of the ground-truth benchmark block -------------------------------------------

EMSCRIPTEN_BINDINGS(recurve) {
  emscripten::function("reconstruct", &reconstructJs);
  emscripten::function("algorithms", &algorithmsJs);
  emscripten::function("benchmark", &benchmarkJs);
  emscripten::function("delaunayEdges", &delaunayEdgesJs);
  // Ground-truth benchmark (issue 4).
  emscripten::function("datasetClasses", &datasetClassesJs);
  emscripten::function("generateDataset", &generateDatasetJs);
  emscripten::function("evaluate", &evaluateJs);
}
