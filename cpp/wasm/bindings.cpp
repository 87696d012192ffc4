// embind bindings: conversion between JS values and the C++ API only. Results are plain
// JS objects holding copied typed arrays, so no embind handle ever reaches JS and none
// can leak. Core errors come back as {error, index} for the TS wrapper to throw.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstring>
#include <memory>
#include <unordered_map>

#include "recurve/benchmark.hpp"
#include "recurve/dataset.hpp"
#include "recurve/delaunay_edges.hpp"
#include "recurve/metrics.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"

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

// ---- Ground-truth benchmark: dataset generator and metrics -------------------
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

// ---- Incremental sessions ------------------------------------------------------
// Sessions live in a table here and JS holds only their numeric handles, so no embind
// object reaches JS; the TS wrapper (web/src/core/session.ts) owns each handle and calls
// sessionDelete. Results and changes are over point ids.
namespace {

std::unordered_map<std::uint32_t, std::unique_ptr<recurve::Session>>& sessions() {
  static std::unordered_map<std::uint32_t, std::unique_ptr<recurve::Session>> table;
  return table;
}

recurve::Session& sessionAt(double handle) {
  const auto found = sessions().find(static_cast<std::uint32_t>(handle));
  if (handle < 0 || found == sessions().end())
    throw recurve::Error("no session " + std::to_string(static_cast<long long>(handle)) +
                         " (deleted?)");
  return *found->second;
}

// A Uint32Array (or plain array) of ids.
std::vector<recurve::PointId> idsFromJs(const val& list) {
  const val typed = val::global("Uint32Array").new_(list);
  std::vector<recurve::PointId> ids(typed["length"].as<std::size_t>());
  val(emscripten::typed_memory_view(ids.size(), ids.data())).call<void>("set", typed);
  return ids;
}

val edgesToJs(const std::vector<recurve::Edge>& edges) {
  return copyToJs(reinterpret_cast<const std::uint32_t*>(edges.data()), edges.size() * 2);
}

// A handle (a number), or {error, index}.
val sessionCreateJs(const std::string& algorithm, const val& params) {
  return guarded([&] {
    static std::uint32_t next = 1;
    auto session = std::make_unique<recurve::Session>(optionsFromJs(algorithm, params));
    const std::uint32_t handle = next++;
    sessions().emplace(handle, std::move(session));
    return val(handle);
  });
}

void sessionDeleteJs(double handle) { sessions().erase(static_cast<std::uint32_t>(handle)); }

// The new points' ids (Uint32Array), or {error, index}.
val sessionInsertJs(double handle, const val& xy) {
  return guarded([&] {
    const std::vector<recurve::PointId> ids = sessionAt(handle).insert(pointsFromJs(xy));
    return copyToJs(ids.data(), ids.size());
  });
}

// null, or {error, index}. The hot path of a drag: no allocation on success.
val sessionMoveJs(double handle, double id, double x, double y) {
  return guarded([&] {
    if (!(id >= 0 && id <= 4294967295.0 &&
          id == static_cast<double>(static_cast<std::uint32_t>(id))))
      throw recurve::Error("a point id must be a non-negative integer");
    sessionAt(handle).move(static_cast<recurve::PointId>(id), {x, y});
    return val::null();
  });
}

// Moves ids[k] to (xy[2k], xy[2k+1]) in order; null, or {error, index} (points before the
// failing one have moved).
val sessionMoveManyJs(double handle, const val& ids, const val& xy) {
  return guarded([&] {
    const std::vector<recurve::PointId> which = idsFromJs(ids);
    const std::vector<recurve::Point> to = pointsFromJs(xy);
    if (which.size() != to.size()) throw recurve::Error("ids and coordinates differ in count");
    recurve::Session& session = sessionAt(handle);
    for (std::size_t k = 0; k < which.size(); ++k) session.move(which[k], to[k]);
    return val::null();
  });
}

val sessionRemoveJs(double handle, const val& ids) {
  return guarded([&] {
    sessionAt(handle).remove(idsFromJs(ids));
    return val::null();
  });
}

val sessionSetOptionsJs(double handle, const std::string& algorithm, const val& params) {
  return guarded([&] {
    sessionAt(handle).setOptions(optionsFromJs(algorithm, params));
    return val::null();
  });
}

// Like reconstruct()'s result, over point ids.
val sessionResultJs(double handle) {
  return guarded([&] { return resultToJs(sessionAt(handle).result()); });
}

// {added, removed}: flat id pairs (Uint32Array) since the previous call.
val sessionChangesJs(double handle) {
  return guarded([&] {
    const recurve::EdgeChanges c = sessionAt(handle).changes();
    val out = val::object();
    out.set("added", edgesToJs(c.added));
    out.set("removed", edgesToJs(c.removed));
    return out;
  });
}

val sessionInfoJs(double handle) {
  return guarded([&] {
    const recurve::Session& session = sessionAt(handle);
    const recurve::EditStats& last = session.lastEdit();
    val out = val::object();
    out.set("incremental", session.incremental());
    out.set("points", static_cast<double>(session.size()));
    out.set("idBound", static_cast<double>(session.idBound()));
    out.set("lastEditIncremental", last.incremental);
    out.set("lastEditRecomputed", static_cast<double>(last.recomputedVertices));
    out.set("lastEditMilliseconds", last.milliseconds);
    return out;
  });
}

val sessionDelaunayEdgesJs(double handle) {
  return guarded([&] { return edgesToJs(sessionAt(handle).delaunayEdges()); });
}

val editTimesToJs(const recurve::EditTimes& t) {
  val out = val::object();
  out.set("median", t.median);
  out.set("p99", t.p99);
  out.set("max", t.max);
  out.set("samples", static_cast<double>(t.samples));
  return out;
}

// recurve::benchmarkEdits on benchmarkCurve(n), timed inside the module.
val benchmarkEditsJs(double n, const std::string& algorithm, const val& params, int edits,
                     int repeats) {
  return guarded([&] {
    const auto points = recurve::benchmarkCurve(static_cast<std::size_t>(n));
    const auto t =
        recurve::benchmarkEdits(points, optionsFromJs(algorithm, params), edits, repeats);
    val out = val::object();
    out.set("incremental", t.incremental);
    out.set("loadMilliseconds", t.loadMilliseconds);
    out.set("reconstructMilliseconds", t.reconstructMilliseconds);
    out.set("spacing", t.spacing);
    out.set("move", editTimesToJs(t.move));
    out.set("insert", editTimesToJs(t.insert));
    out.set("remove", editTimesToJs(t.remove));
    return out;
  });
}

}  // namespace
// ---- end of the session block -----------------------------------------------------------

EMSCRIPTEN_BINDINGS(recurve) {
  emscripten::function("reconstruct", &reconstructJs);
  emscripten::function("algorithms", &algorithmsJs);
  emscripten::function("benchmark", &benchmarkJs);
  emscripten::function("delaunayEdges", &delaunayEdgesJs);
  // Ground-truth benchmark.
  emscripten::function("datasetClasses", &datasetClassesJs);
  emscripten::function("generateDataset", &generateDatasetJs);
  emscripten::function("evaluate", &evaluateJs);
  // Incremental sessions.
  emscripten::function("sessionCreate", &sessionCreateJs);
  emscripten::function("sessionDelete", &sessionDeleteJs);
  emscripten::function("sessionInsert", &sessionInsertJs);
  emscripten::function("sessionMove", &sessionMoveJs);
  emscripten::function("sessionMoveMany", &sessionMoveManyJs);
  emscripten::function("sessionRemove", &sessionRemoveJs);
  emscripten::function("sessionSetOptions", &sessionSetOptionsJs);
  emscripten::function("sessionResult", &sessionResultJs);
  emscripten::function("sessionChanges", &sessionChangesJs);
  emscripten::function("sessionInfo", &sessionInfoJs);
  emscripten::function("sessionDelaunayEdges", &sessionDelaunayEdgesJs);
  emscripten::function("benchmarkEdits", &benchmarkEditsJs);
}
