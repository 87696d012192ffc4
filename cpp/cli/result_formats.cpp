#include "result_formats.hpp"

#include <iomanip>

#include "io/json.hpp"
#include "recurve/svg.hpp"

namespace recurve::cli {

namespace {

// `[[i,j],...]`
void writeEdges(std::ostream& out, const std::vector<Edge>& edges) {
  json::ArrayWriter array(out);
  for (const auto& [a, b] : edges) json::ArrayWriter(array.item()).value(a).value(b).close();
  array.close();
}

// `[[x,y],...]`
void writePoints(std::ostream& out, const std::vector<Point>& points) {
  json::ArrayWriter array(out);
  for (const Point& p : points) json::ArrayWriter(array.item()).value(p.x).value(p.y).close();
  array.close();
}

void writeJson(std::ostream& out, const Result& r) {
  json::ObjectWriter result(out);
  writeEdges(result.key("edges"), r.edges);
  json::ArrayWriter polylines(result.key("polylines"));
  for (const Polyline& line : r.polylines) {
    json::ObjectWriter item(polylines.item());
    item.field("closed", line.closed);
    json::writeArray(item.key("indices"), line.indices);
    item.close();
  }
  polylines.close();
  // The points left out as stray, by index (always present, so readers need no default).
  json::writeArray(result.key("outliers"), r.outliers);
  json::ObjectWriter stats(result.key("stats"));
  stats.field("points", r.stats.points)
      .field("duplicatesMerged", r.stats.duplicatesMerged)
      .field("edges", r.stats.edges)
      .field("curves", r.stats.curves)
      .field("milliseconds", r.stats.milliseconds)
      .close();
  // Coordinates from here on to a double's full precision; the stats keep the default.
  out << std::setprecision(17);
  if (!r.proxyPoints.empty()) {
    // The denoised proxy: its own points, and edges over their indices.
    json::ObjectWriter proxy(result.key("proxy"));
    writePoints(proxy.key("points"), r.proxyPoints);
    writeEdges(proxy.key("edges"), r.proxyEdges);
    proxy.close();
  }
  if (!r.stages.empty()) {
    json::ArrayWriter stages(result.key("stages"));
    for (const Stage& stage : r.stages) {
      json::ObjectWriter item(stages.item());
      item.field("id", stage.id).field("caption", stage.caption);
      writeEdges(item.key("edges"), stage.edges);
      json::ArrayWriter circles(item.key("circles"));
      for (const Circle& c : stage.circles)
        json::ArrayWriter(circles.item())
            .value(c.centre.x)
            .value(c.centre.y)
            .value(c.radius)
            .close();
      circles.close();
      writePoints(item.key("points"), stage.points);
      item.close();
    }
    stages.close();
  }
  json::writeArray(result.key("warnings"), r.warnings);
  result.close();
  out << "\n";
}

}  // namespace

bool isResultFormat(const std::string& format) {
  return format == "edges" || format == "polylines" || format == "json" || format == "svg";
}

void writeResult(std::ostream& out, const std::string& format, const std::vector<Point>& points,
                 const Result& result, const SvgLegend& legend) {
  if (format == "edges") {
    for (const auto& [a, b] : result.edges) out << a << " " << b << "\n";
  } else if (format == "polylines") {
    for (const auto& line : result.polylines) {
      out << (line.closed ? "closed" : "open");
      for (auto v : line.indices) out << " " << v;
      out << "\n";
    }
  } else if (format == "json") {
    writeJson(out, result);
  } else {
    out << curvesSvg(points, result.polylines, &legend);
  }
}

}  // namespace recurve::cli
