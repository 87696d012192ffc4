// embind: incremental sessions. Sessions live in a table here and JS holds only their
// numeric handles, so no embind object reaches JS; the TS wrapper (web/src/core/session.ts)
// owns each handle and calls sessionDelete. Results and changes are over point ids.

#include <memory>
#include <unordered_map>

#include "recurve/benchmark.hpp"
#include "recurve/session.hpp"

#include "convert.hpp"

namespace recurve::wasm {
namespace {

std::unordered_map<std::uint32_t, std::unique_ptr<Session>>& sessions() {
  static std::unordered_map<std::uint32_t, std::unique_ptr<Session>> table;
  return table;
}

Session& sessionAt(double handle) {
  const auto found = sessions().find(static_cast<std::uint32_t>(handle));
  if (handle < 0 || found == sessions().end())
    throw Error("no session " + std::to_string(static_cast<long long>(handle)) + " (deleted?)");
  return *found->second;
}

// A handle (a number), or {error, index}.
val sessionCreateJs(const std::string& algorithm, const val& params) {
  return guarded([&] {
    static std::uint32_t next = 1;
    auto session = std::make_unique<Session>(optionsFromJs(algorithm, params));
    const std::uint32_t handle = next++;
    sessions().emplace(handle, std::move(session));
    return val(handle);
  });
}

void sessionDeleteJs(double handle) { sessions().erase(static_cast<std::uint32_t>(handle)); }

// The new points' ids (Uint32Array), or {error, index}.
val sessionInsertJs(double handle, const val& xy) {
  return guarded([&] {
    const std::vector<PointId> ids = sessionAt(handle).insert(pointsFromJs(xy));
    return copyToJs(ids.data(), ids.size());
  });
}

// null, or {error, index}. The hot path of a drag: no allocation on success.
val sessionMoveJs(double handle, double id, double x, double y) {
  return guarded([&] {
    if (!(id >= 0 && id <= 4294967295.0 &&
          id == static_cast<double>(static_cast<std::uint32_t>(id))))
      throw Error("a point id must be a non-negative integer");
    sessionAt(handle).move(static_cast<PointId>(id), {x, y});
    return val::null();
  });
}

// Moves ids[k] to (xy[2k], xy[2k+1]) in order; null, or {error, index} (points before the
// failing one have moved).
val sessionMoveManyJs(double handle, const val& ids, const val& xy) {
  return guarded([&] {
    const std::vector<PointId> which = idsFromJs(ids);
    const std::vector<Point> to = pointsFromJs(xy);
    if (which.size() != to.size()) throw Error("ids and coordinates differ in count");
    Session& session = sessionAt(handle);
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
    const EdgeChanges c = sessionAt(handle).changes();
    val out = val::object();
    out.set("added", edgesToJs(c.added));
    out.set("removed", edgesToJs(c.removed));
    return out;
  });
}

val sessionInfoJs(double handle) {
  return guarded([&] {
    const Session& session = sessionAt(handle);
    const EditStats& last = session.lastEdit();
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

val editTimesToJs(const EditTimes& t) {
  val out = val::object();
  out.set("median", t.median);
  out.set("p99", t.p99);
  out.set("max", t.max);
  out.set("samples", static_cast<double>(t.samples));
  return out;
}

// benchmarkEdits on benchmarkCurve(n), timed inside the module.
val benchmarkEditsJs(double n, const std::string& algorithm, const val& params, int edits,
                     int repeats) {
  return guarded([&] {
    const auto points = benchmarkCurve(static_cast<std::size_t>(n));
    const auto t = benchmarkEdits(points, optionsFromJs(algorithm, params), edits, repeats);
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
}  // namespace recurve::wasm

EMSCRIPTEN_BINDINGS(recurve_session) {
  using namespace recurve::wasm;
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
