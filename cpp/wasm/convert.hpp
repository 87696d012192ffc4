// Conversion between JS values and the C++ API, shared by the binding files. Results are
// plain JS objects holding copied typed arrays, so no embind handle ever reaches JS and
// none can leak. Core errors come back as {error, index} for the TS wrapper to throw.
#pragma once

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <vector>

#include "recurve/session.hpp"
#include "recurve/types.hpp"

namespace recurve::wasm {

using emscripten::val;

template <typename T>
val copyToJs(const T* data, std::size_t count) {
  return val(emscripten::typed_memory_view(count, data)).call<val>("slice");
}

// Copies an interleaved Float64Array [x0, y0, x1, y1, ...] into points in one bulk set().
std::vector<Point> pointsFromJs(const val& xy);

// Edges as flat pairs [i0, j0, i1, j1, ...] in a Uint32Array, and back (from a Uint32Array
// or a plain array).
val edgesToJs(const std::vector<Edge>& edges);
std::vector<Edge> edgesFromJs(const val& flat);

// A Uint32Array (or plain array) of ids.
std::vector<PointId> idsFromJs(const val& list);

// An algorithm id and a {name: value} object of parameters.
Options optionsFromJs(const std::string& algorithm, const val& params);

// {edges, graphEdges?, proxyPoints?, proxyEdges?, stages?, polylineOffsets, polylineIndices,
// polylineClosed, stats, warnings}; each stage is {id, caption, edges (flat pairs), circles
// (flat x, y, r), points (flat x, y)}.
val resultToJs(const Result& r);

val errorToJs(const std::string& message, double index);

// Runs `body` and turns every exception into an {error, index} object, so nothing thrown
// in the core crosses into JS as a bare wasm exception.
template <typename Body>
val guarded(Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    return errorToJs(e.what(),
                     e.index() == InputError::kNoIndex ? -1.0 : static_cast<double>(e.index()));
  } catch (const std::bad_alloc&) {
    return errorToJs("out of memory: the input is too large for this browser tab", -1);
  } catch (const std::exception& e) {
    return errorToJs(e.what(), -1);
  }
}

}  // namespace recurve::wasm
