#include "convert.hpp"

namespace recurve::wasm {

std::vector<Point> pointsFromJs(const val& xy) {
  const std::size_t length = xy["length"].as<std::size_t>();
  std::vector<Point> points(length / 2);
  static_assert(sizeof(Point) == 2 * sizeof(double), "Point must be two packed doubles");
  val view(
      emscripten::typed_memory_view(points.size() * 2, reinterpret_cast<double*>(points.data())));
  view.call<void>("set", xy.call<val>("subarray", 0, points.size() * 2));
  return points;
}

val edgesToJs(const std::vector<Edge>& edges) {
  static_assert(sizeof(Edge) == 2 * sizeof(std::uint32_t), "Edge must be two packed ints");
  return copyToJs(reinterpret_cast<const std::uint32_t*>(edges.data()), edges.size() * 2);
}

std::vector<Edge> edgesFromJs(const val& flat) {
  const val typed = val::global("Uint32Array").new_(flat);
  std::vector<Edge> edges(typed["length"].as<std::size_t>() / 2);
  val view(emscripten::typed_memory_view(edges.size() * 2,
                                         reinterpret_cast<std::uint32_t*>(edges.data())));
  view.call<void>("set", typed.call<val>("subarray", 0, edges.size() * 2));
  return edges;
}

std::vector<PointId> idsFromJs(const val& list) {
  const val typed = val::global("Uint32Array").new_(list);
  std::vector<PointId> ids(typed["length"].as<std::size_t>());
  val(emscripten::typed_memory_view(ids.size(), ids.data())).call<void>("set", typed);
  return ids;
}

Options optionsFromJs(const std::string& algorithm, const val& params) {
  Options options;
  options.algorithm = algorithm;
  const val keys = val::global("Object").call<val>("keys", params);
  const std::size_t count = keys["length"].as<std::size_t>();
  for (std::size_t i = 0; i < count; ++i) {
    const std::string key = keys[i].as<std::string>();
    options.params[key] = params[key].as<double>();
  }
  return options;
}

val resultToJs(const Result& r) {
  val out = val::object();
  out.set("edges", edgesToJs(r.edges));
  std::vector<std::uint32_t> offsets{0}, indices;
  std::vector<std::uint8_t> closed;
  for (const auto& line : r.polylines) {
    indices.insert(indices.end(), line.indices.begin(), line.indices.end());
    offsets.push_back(static_cast<std::uint32_t>(indices.size()));
    closed.push_back(line.closed ? 1 : 0);
  }
  if (!r.graphEdges.empty()) {
    out.set("graphEdges", edgesToJs(r.graphEdges));
  }
  if (!r.outliers.empty()) out.set("outliers", copyToJs(r.outliers.data(), r.outliers.size()));
  if (!r.proxyPoints.empty()) {
    std::vector<double> xy;
    xy.reserve(2 * r.proxyPoints.size());
    for (const Point& p : r.proxyPoints) xy.push_back(p.x), xy.push_back(p.y);
    out.set("proxyPoints", copyToJs(xy.data(), xy.size()));
    out.set("proxyEdges", edgesToJs(r.proxyEdges));
  }
  if (!r.stages.empty()) {
    val stages = val::array();
    for (const Stage& stage : r.stages) {
      val item = val::object();
      item.set("id", stage.id);
      item.set("caption", stage.caption);
      item.set("edges", edgesToJs(stage.edges));
      std::vector<double> circles;
      circles.reserve(3 * stage.circles.size());
      for (const Circle& c : stage.circles)
        circles.push_back(c.centre.x), circles.push_back(c.centre.y), circles.push_back(c.radius);
      item.set("circles", copyToJs(circles.data(), circles.size()));
      std::vector<double> xy;
      xy.reserve(2 * stage.points.size());
      for (const Point& p : stage.points) xy.push_back(p.x), xy.push_back(p.y);
      item.set("points", copyToJs(xy.data(), xy.size()));
      stages.call<void>("push", item);
    }
    out.set("stages", stages);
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

val errorToJs(const std::string& message, double index) {
  val out = val::object();
  out.set("error", message);
  out.set("index", index);
  return out;
}

}  // namespace recurve::wasm
