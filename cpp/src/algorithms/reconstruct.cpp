// reconstruct(), the pipeline every algorithm shares: check the name and the parameters,
// validate the points, triangulate in the unit frame, run the algorithm, map back to
// caller indices, extract polylines, fill stats.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "algorithms/algorithm.hpp"
#include "core/scaled_length.hpp"
#include "core/unit_frame.hpp"
#include "core/validation.hpp"
#include "recurve/polylines.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

// Sorts edges by (first, second) in linear time: bucket by first, then sort each small
// bucket. Removes duplicates.
void sortEdges(std::size_t n, std::vector<Edge>& edges) {
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const auto& e : edges) ++start[e.first + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Edge> sorted(edges.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& e : edges) sorted[fill[e.first]++] = e;
  }
  for (std::size_t v = 0; v < n; ++v)
    std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1]);
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  edges = std::move(sorted);
}

// The power of two that brings the bounding box's larger side into [1, 2), or 0 when that
// scaling would not be exact. Squared distances of a drawing 1e-160 across underflow (and
// products of them sooner), which silently changed the curves; in this frame every
// algorithm works at one scale. A power of two changes no bit of any coordinate's
// significand, so exact predicates, ties, duplicates and the lexicographic order are all
// kept. Scaling down could only lose bits of coordinates tiny beside the bounding box
// (flushed towards zero); then the input stays as it is, which is safe up to ±1e150.
int unitExponent(const std::vector<Point>& points) {
  if (points.empty()) return 0;
  const Bounds b(points);
  const double side = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  if (!(side > 0)) return 0;
  const int e = -std::ilogb(side);
  if (e < 0) {
    for (const Point& p : points) {
      if (std::ldexp(std::ldexp(p.x, e), -e) != p.x || std::ldexp(std::ldexp(p.y, e), -e) != p.y)
        return 0;
    }
  }
  return e;
}

std::vector<Point> scaled(const std::vector<Point>& points, int e) {
  std::vector<Point> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out[i] = {std::ldexp(points[i].x, e), std::ldexp(points[i].y, e)};
  return out;
}

// Refuses input whose closest pair is too small beside the bounding box for the
// algorithm's arithmetic (Algorithm::resolves), where the curves would come out wrong
// without a word. The closest
// pair is a Delaunay edge, so the graph's edges are enough. Depends on the point set alone.
void checkScaleSpread(const Algorithm& algorithm, const DelaunayGraph& graph) {
  if (!(algorithm.resolves > 0) || graph.edges.empty()) return;
  const Bounds b(graph.points);
  const double side = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  const double limit = algorithm.resolves;
  const double floor = side * limit;
  // Plain squares first: they decide at once unless some edge is near the limit.
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& [u, v] : graph.edges)
    shortest = std::min(shortest, squaredDistance(graph.points[u], graph.points[v]));
  if (shortest >= 4 * floor * floor) return;
  const Edge* closest = nullptr;
  ScaledSquare best;
  for (const Edge& e : graph.edges) {
    const ScaledSquare d = scaledSquaredDistance(graph.points[e.first], graph.points[e.second]);
    if (!closest || compare(d, best) < 0) closest = &e, best = d;
  }
  const double distance = length(best);
  if (distance >= floor) return;
  std::uint32_t i = graph.inputIndex[closest->first], j = graph.inputIndex[closest->second];
  if (i > j) std::swap(i, j);
  // One formatted message: string concatenations cost the wasm budget more.
  char message[400];
  std::snprintf(message, sizeof message,
                "points %u and %u are %.3g of the bounding box's larger side apart; %s "
                "resolves features down to %.3g of it (its arithmetic loses smaller ones). "
                "Reconstruct the small feature on its own, or use crust, cncur or nn-crust, "
                "which resolve any spread of scales",
                i, j, distance / side, algorithm.info.id.c_str(), limit);
  throw InputError(message, j);
}

}  // namespace

AlgorithmOutput runOnPart(const std::vector<Point>& points, std::vector<Edge> edges,
                          const Options& options) {
  const Algorithm& algorithm = checkedAlgorithm(options);
  const int e = unitExponent(points);
  const DelaunayGraph graph = graphOfEdges(e == 0 ? points : scaled(points, e), std::move(edges));
  AlgorithmOutput out = algorithm.run(graph, options.params, nullptr);
  if (e != 0) out.proxyPoints = scaled(out.proxyPoints, -e);
  return out;
}

Result reconstruct(const std::vector<Point>& points, const Options& options) {
  bool readsWholePieces = false;
  return reconstructFlagged(points, options, readsWholePieces);
}

Result reconstructFlagged(const std::vector<Point>& points, const Options& options,
                          bool& readsWholePieces) {
  const auto started = std::chrono::steady_clock::now();
  const Algorithm& algorithm = checkedAlgorithm(options);
  validatePoints(points);

  // Every algorithm runs in the power-of-two frame (see unitExponent), so results do not
  // depend on the input's scale.
  const int e = unitExponent(points);
  std::vector<Point> unitPoints;
  if (e != 0) unitPoints = scaled(points, e);
  // Every pass after the triangulation runs over spatially numbered vertices, so that at a
  // million points it works in cache; caller indices come back only in the output.
  const DelaunayGraph graph =
      triangulate(e == 0 ? points : unitPoints, algorithm.needsTriangles, VertexOrder::spatial);
  checkScaleSpread(algorithm, graph);
  std::optional<StageRecorder> recorder;
  if (options.stages) {
    recorder.emplace();
    recorder->record("delaunay",
                     "Delaunay triangulation: the edges every algorithm here chooses from",
                     graph.edges);
  }
  StageRecorder* stages = recorder ? &*recorder : nullptr;
  AlgorithmOutput out = algorithm.run(graph, options.params, stages);
  if (stages && stages->size() == 1)
    stages->record("result", algorithm.info.name + ": " + algorithm.info.description, out.edges);

  // Vertex ids back to caller indices, sorted and unique.
  auto toCallerEdges = [&](const std::vector<Edge>& edges) {
    std::vector<Edge> out;
    out.reserve(edges.size());
    for (auto [a, b] : edges) {
      a = graph.inputIndex[a];
      b = graph.inputIndex[b];
      if (a != b) out.emplace_back(std::min(a, b), std::max(a, b));
    }
    sortEdges(points.size(), out);
    return out;
  };
  Result result;
  result.edges = toCallerEdges(out.edges);
  result.graphEdges = toCallerEdges(out.graphEdges);
  result.proxyPoints = scaled(out.proxyPoints, -e);
  result.proxyEdges = std::move(out.proxyEdges);
  for (const std::uint32_t v : out.outliers) result.outliers.push_back(graph.inputIndex[v]);
  std::sort(result.outliers.begin(), result.outliers.end());
  // Walked over the vertex ids, in the order extractPolylines gives over result.edges.
  result.polylines = extractPolylines(graph.vertexCount(), out.edges, graph.inputIndex);
  result.warnings = std::move(out.warnings);
  readsWholePieces = out.readsWholePieces;
  if (stages) {
    for (Stage& stage : stages->stages()) {
      stage.edges = toCallerEdges(stage.edges);
      stage.points = scaled(stage.points, -e);
      for (Circle& c : stage.circles)
        c = {{std::ldexp(c.centre.x, -e), std::ldexp(c.centre.y, -e)}, std::ldexp(c.radius, -e)};
    }
    result.stages = std::move(stages->stages());
  }
  result.stats.points = points.size();
  result.stats.duplicatesMerged = graph.duplicates;
  result.stats.edges = result.edges.size();
  result.stats.curves = result.polylines.size();
  result.stats.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace recurve
