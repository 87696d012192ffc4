#include "recurve/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/shortest_decimal.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

// The light theme's first closed and open curve colours and its point colour, so that a
// file looks as the app does on white whichever theme it was exported from.
constexpr const char* kClosedColour = "#2563eb";
constexpr const char* kOpenColour = "#ea580c";
constexpr const char* kInkColour = "#1f2430";

// Sizes in pixels of the picture, whose larger side is 1000 pixels across.
constexpr double kSidePixels = 1000, kMarginPixels = 20, kStrokePixels = 2, kDotPixels = 2;
constexpr double kFontPixels = 13, kLinePixels = 18;
// A generous average advance of a sans-serif character, to keep the legend inside.
constexpr double kCharPixels = 0.6 * kFontPixels;

void number(std::string& out, double v) { appendShortestDecimal(out, v); }

// `value` with `decimals` digits after the point.
void fixed(std::string& out, double value, int decimals) {
  char text[48];
  const int length = std::snprintf(text, sizeof text, "%.*f", decimals, value);
  out.append(text, static_cast<std::size_t>(length));
}

// Text as XML character data or an attribute value: markup characters as entities, the
// control characters XML cannot hold as U+FFFD.
void escaped(std::string& out, const std::string& text) {
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\t':
      case '\n':
      case '\r':
        out += c;
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  }
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The legend, one line of text each: what ran on what, its parameters, and the score.
std::vector<std::string> legendLines(const SvgLegend& legend, std::size_t points,
                                     const std::vector<Polyline>& polylines) {
  const auto& all = algorithms();
  const auto info = std::find_if(all.begin(), all.end(),
                                 [&](const AlgorithmInfo& a) { return a.id == legend.algorithm; });
  const std::size_t closed = static_cast<std::size_t>(std::count_if(
      polylines.begin(), polylines.end(), [](const Polyline& p) { return p.closed; }));
  std::string what = "Recurve: ";
  what += info == all.end() ? legend.algorithm : info->name + " (" + info->id + ")";
  what += " on " + plural(points, "point", "points") + ", " +
          plural(polylines.size(), "curve", "curves") + " (" + std::to_string(closed) +
          " closed, " + std::to_string(polylines.size() - closed) + " open)";

  // Every parameter of the algorithm, as given or at its default, then any others given.
  std::vector<std::string> items;
  auto given = [&](const std::string& name, double value) {
    std::string item = name + " = ";
    number(item, value);
    items.push_back(item);
  };
  if (info != all.end()) {
    for (const ParamInfo& p : info->params) {
      const auto found = legend.params.find(p.name);
      if (found != legend.params.end()) {
        given(p.name, found->second);
      } else if (p.optional) {
        items.push_back(p.name + " off");
      } else {
        std::string item = p.name + " = ";
        number(item, p.defaultValue);
        items.push_back(item + " (default)");
      }
    }
  }
  for (const auto& entry : legend.params) {
    const bool listed =
        info != all.end() && std::any_of(info->params.begin(), info->params.end(),
                                         [&](const ParamInfo& p) { return p.name == entry.first; });
    if (!listed) given(entry.first, entry.second);
  }
  std::string parameters = "Parameters: ";
  if (items.empty()) parameters += "none";
  for (std::size_t k = 0; k < items.size(); ++k) parameters += (k ? ", " : "") + items[k];

  std::vector<std::string> lines{what, parameters};
  if (legend.score) {
    const Metrics& m = *legend.score;
    std::string score = "Score against the truth: ";
    score += m.exact ? "exact" : "not exact";
    score += ", F1 ";
    fixed(score, m.f1, 3);
    score += ", Hausdorff ";
    fixed(score, 100 * m.hausdorff, 2);
    score += " % of the diagonal, topology ";
    score += m.topologyCorrect ? "right" : "wrong";
    lines.push_back(score);
  }
  return lines;
}

void attribute(std::string& out, const char* name, double value) {
  out += ' ';
  out += name;
  out += "=\"";
  number(out, value);
  out += '"';
}

}  // namespace

std::string curvesSvg(const std::vector<Point>& points, const std::vector<Polyline>& polylines,
                      const SvgLegend* legend) {
  double minX = 0, minY = 0, maxX = 1, maxY = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError("point " + std::to_string(i) + " is not finite", i);
    if (i == 0) minX = maxX = p.x, minY = maxY = p.y;
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  }
  for (std::size_t k = 0; k < polylines.size(); ++k)
    for (const auto i : polylines[k].indices)
      if (i >= points.size())
        throw InputError("polyline " + std::to_string(k) + " names point " + std::to_string(i) +
                         ", past the last of " + std::to_string(points.size()) + " points");

  const double side = std::max(maxX - minX, maxY - minY);
  const double unit = (side > 0 ? side : 1) / kSidePixels;  // data units per pixel
  const double margin = kMarginPixels * unit;
  const std::vector<std::string> lines =
      legend ? legendLines(*legend, points.size(), polylines) : std::vector<std::string>{};
  double width = maxX - minX + 2 * margin;
  double height = maxY - minY + 2 * margin;
  if (legend && legend->visible) {
    std::size_t longest = 0;
    for (const auto& line : lines) longest = std::max(longest, line.size());
    width = std::max(width, (2 * kMarginPixels + kCharPixels * longest) * unit);
    height += kLinePixels * lines.size() * unit;
  }

  std::string out;
  out.reserve(128 + 64 * points.size());
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  out += " width=\"" + std::to_string(std::lround(width / unit)) + "\" height=\"" +
         std::to_string(std::lround(height / unit)) + '"';
  out += " viewBox=\"";
  // The flipped group puts a point (x, y) at (x, -y) in the viewBox.
  number(out, minX - margin);
  out += ' ';
  number(out, -(maxY + margin));
  out += ' ';
  number(out, width);
  out += ' ';
  number(out, height);
  out += "\">\n";
  if (legend) {
    out += "<desc>";
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (k) out += '\n';
      escaped(out, lines[k]);
    }
    out += "</desc>\n";
  }
  out += "<g transform=\"scale(1 -1)\">\n<g fill=\"none\"";
  attribute(out, "stroke-width", kStrokePixels * unit);
  out += " stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  for (const Polyline& line : polylines) {
    out += line.closed ? "<polygon stroke=\"" : "<polyline stroke=\"";
    out += line.closed ? kClosedColour : kOpenColour;
    out += "\" points=\"";
    for (std::size_t k = 0; k < line.indices.size(); ++k) {
      if (k) out += ' ';
      const Point& p = points[line.indices[k]];
      number(out, p.x);
      out += ',';
      number(out, p.y);
    }
    out += "\"/>\n";
  }
  out += "</g>\n<g fill=\"";
  out += kInkColour;
  out += "\">\n";
  for (const Point& p : points) {
    out += "<circle";
    attribute(out, "cx", p.x);
    attribute(out, "cy", p.y);
    attribute(out, "r", kDotPixels * unit);
    out += "/>\n";
  }
  out += "</g>\n</g>\n";
  if (legend && legend->visible) {
    out += "<g font-family=\"sans-serif\"";
    attribute(out, "font-size", kFontPixels * unit);
    out += " fill=\"";
    out += kInkColour;
    out += "\">\n";
    for (std::size_t k = 0; k < lines.size(); ++k) {
      out += "<text";
      attribute(out, "x", minX);
      // Baselines below the drawing's margin, one line apart.
      attribute(out, "y", -minY + margin + (kLinePixels * k + kFontPixels) * unit);
      out += '>';
      escaped(out, lines[k]);
      out += "</text>\n";
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace recurve
