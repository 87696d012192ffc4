#include "recurve/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "io/shortest_decimal.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

// Sizes in pixels of the picture, whose larger side is 1000 pixels across.
constexpr double kSidePixels = 1000, kMarginPixels = 20, kStrokePixels = 2, kDotPixels = 2;
constexpr double kFontPixels = 13, kLinePixels = 18;
// A generous average advance of a sans-serif character, to keep the legend inside.
constexpr double kCharPixels = 0.6 * kFontPixels;

// `value` as the fewest digits that read back, but all of its integer part: 210, not
// 2.1e+02 (%g turns to an exponent when it has fewer digits than that).
void number(std::string& out, double value) {
  int precision = shortestPrecision(value);
  double limit = 1;  // 10^precision, exact as a double
  for (int k = 0; k < precision; ++k) limit *= 10;
  for (; precision < 17 && std::fabs(value) >= limit; ++precision) limit *= 10;
  char text[32];
  const int length = std::snprintf(text, sizeof text, "%.*g", precision, value);
  out.append(text, static_cast<std::size_t>(length));
}

// Appends `pattern` with each % replaced by the next of `numbers` (number()). Every
// element goes through here, which keeps the writer small (it is in the wasm, under a
// size budget).
void put(std::string& out, const char* pattern, std::initializer_list<double> numbers = {}) {
  const double* next = numbers.begin();
  for (const char* c = pattern; *c != '\0'; ++c) {
    if (*c == '%')
      number(out, *next++);
    else
      out += *c;
  }
}

// Text as XML character data or an attribute value: markup characters as entities, the
// control characters XML cannot hold as U+FFFD.
void escaped(std::string& out, const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if ((byte < 0x20 && c != '\t' && c != '\n' && c != '\r') || byte == 0x7f)
      out += "\xEF\xBF\xBD";
    else
      out += c;
  }
}

void count(std::string& out, std::size_t n, const char* noun) {
  out += std::to_string(n);
  out += ' ';
  out += noun;
  if (n != 1) out += 's';
}

// The legend, one line each: what ran on what, its parameters, and the score.
std::string legendText(const SvgLegend& legend, std::size_t points,
                       const std::vector<Polyline>& polylines) {
  const AlgorithmInfo* info = nullptr;
  for (const AlgorithmInfo& a : algorithms())
    if (a.id == legend.algorithm) info = &a;
  std::size_t closed = 0;
  for (const Polyline& p : polylines) closed += p.closed ? 1 : 0;
  std::string out = "Recurve: ";
  if (info) {
    out += info->name;
    out += " (";
    out += info->id;
    out += ')';
  } else {
    out += legend.algorithm;
  }
  out += " on ";
  count(out, points, "point");
  out += ", ";
  count(out, polylines.size(), "curve");
  put(out, " (% closed, % open)\nParameters:", {double(closed), double(polylines.size() - closed)});

  // Every parameter of the algorithm, as given or at its default, then any others given.
  bool any = false;
  auto item = [&](const std::string& name) -> std::string& {
    out += any ? ", " : " ";
    any = true;
    return out += name;
  };
  for (std::size_t k = 0; info && k < info->params.size(); ++k) {
    const ParamInfo& p = info->params[k];
    const auto found = legend.params.find(p.name);
    if (found != legend.params.end())
      put(item(p.name), " = %", {found->second});
    else if (p.optional)
      item(p.name) += " off";
    else
      put(item(p.name), " = % (default)", {p.defaultValue});
  }
  for (const auto& given : legend.params) {
    bool listed = false;
    for (std::size_t k = 0; info && k < info->params.size(); ++k)
      listed = listed || info->params[k].name == given.first;
    if (!listed) put(item(given.first), " = %", {given.second});
  }
  if (!any) out += " none";

  if (legend.score) {
    const Metrics& m = *legend.score;
    char score[160];
    std::snprintf(score, sizeof score,
                  "\nScore against the truth: %s, F1 %.3f, Hausdorff %.2f %% of the diagonal, "
                  "topology %s",
                  m.exact ? "exact" : "not exact", m.f1, 100 * m.hausdorff,
                  m.topologyCorrect ? "right" : "wrong");
    out += score;
  }
  return out;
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
        throw InputError("polyline " + std::to_string(k) + " names a point past the last one");

  const double side = std::max(maxX - minX, maxY - minY);
  const double unit = (side > 0 ? side : 1) / kSidePixels;  // data units per pixel
  const double margin = kMarginPixels * unit;
  const std::string text = legend ? legendText(*legend, points.size(), polylines) : "";
  const bool shown = legend && legend->visible;
  double width = maxX - minX + 2 * margin;
  double height = maxY - minY + 2 * margin;
  if (shown) {
    std::size_t lines = 1, longest = 0, length = 0;
    for (const char c : text) {
      length = c == '\n' ? 0 : length + 1;
      lines += c == '\n' ? 1 : 0;
      longest = std::max(longest, length);
    }
    width = std::max(width, (2 * kMarginPixels + kCharPixels * double(longest)) * unit);
    height += kLinePixels * double(lines) * unit;
  }

  std::string out;
  out.reserve(256 + 64 * points.size());
  // Whole pixels; the flipped group puts a point (x, y) at (x, -y) in the view box.
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  out += std::to_string(static_cast<unsigned long>(width / unit + 0.5));
  out += "\" height=\"";
  out += std::to_string(static_cast<unsigned long>(height / unit + 0.5));
  put(out, "\" viewBox=\"% % % %\">\n", {minX - margin, -(maxY + margin), width, height});
  if (legend) {
    out += "<desc>";
    escaped(out, text);
    out += "</desc>\n";
  }
  put(out,
      "<g transform=\"scale(1 -1)\">\n<g fill=\"none\" stroke-width=\"%\" "
      "stroke-linejoin=\"round\" stroke-linecap=\"round\">\n",
      {kStrokePixels * unit});
  // The light theme's first closed and open curve colours and its point colour, so that a
  // file looks as the app does on white whichever theme it was exported from.
  for (const Polyline& line : polylines) {
    out += line.closed ? "<polygon stroke=\"#2563eb\" points=\""
                       : "<polyline stroke=\"#ea580c\" points=\"";
    for (std::size_t k = 0; k < line.indices.size(); ++k) {
      const Point& p = points[line.indices[k]];
      put(out, k ? " %,%" : "%,%", {p.x, p.y});
    }
    out += "\"/>\n";
  }
  out += "</g>\n<g fill=\"#1f2430\">\n";
  for (const Point& p : points)
    put(out, "<circle cx=\"%\" cy=\"%\" r=\"%\"/>\n", {p.x, p.y, kDotPixels * unit});
  out += "</g>\n</g>\n";
  if (shown) {
    put(out, "<g font-family=\"sans-serif\" font-size=\"%\" fill=\"#1f2430\">\n",
        {kFontPixels * unit});
    // Baselines below the drawing's margin, one line apart.
    double baseline = -minY + margin + kFontPixels * unit;
    for (std::size_t at = 0; at <= text.size(); baseline += kLinePixels * unit) {
      std::size_t end = text.find('\n', at);
      if (end == std::string::npos) end = text.size();
      put(out, "<text x=\"%\" y=\"%\">", {minX, baseline});
      escaped(out, text.substr(at, end - at));
      out += "</text>\n";
      at = end + 1;
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace recurve
