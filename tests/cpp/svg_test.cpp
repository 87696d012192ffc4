// The one SVG writer (svg.hpp): its elements, the points' own coordinates read back
// exactly, a picture that does not depend on scale, the legend and its escaping, and the
// CLI's --format svg --legend --truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "io/shortest_decimal.hpp"
#include "recurve/svg.hpp"

namespace {

using recurve::Point;
using recurve::Polyline;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The values of attribute `name` on every `tag` element, in document order.
std::vector<std::string> attributes(const std::string& svg, const std::string& tag,
                                    const std::string& name) {
  std::vector<std::string> out;
  const std::regex element("<" + tag + "\\b[^>]*>");
  const std::regex value("\\s" + name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element);
       it != std::sregex_iterator(); ++it) {
    std::smatch m;
    const std::string text = it->str();
    if (std::regex_search(text, m, value)) out.push_back(m[1]);
  }
  return out;
}

double read(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  return v;
}

// A unit square (closed), a three-point open stroke beside it, and a stray point.
const std::vector<Point> kPoints{{0, 0}, {1, 0},   {1, 1},     {0, 1},
                                 {2, 0}, {2.5, 1}, {3, 0.125}, {1.5, 2}};
const std::vector<Polyline> kCurves{{{0, 1, 2, 3}, true}, {{4, 5, 6}, false}};

TEST(Svg, ClosedCurvesArePolygonsOpenOnesPolylinesAndEveryPointACircle) {
  const std::string svg = recurve::curvesSvg(kPoints, kCurves);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u) << svg;
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<polygon "), 1u);
  EXPECT_EQ(count(svg, "<polyline "), 1u);
  EXPECT_EQ(count(svg, "<circle "), kPoints.size());
  // Every element that opens is closed, or ends in "/>".
  EXPECT_EQ(count(svg, "<g"), count(svg, "</g>"));
  EXPECT_EQ(attributes(svg, "polygon", "points"), std::vector<std::string>{"0,0 1,0 1,1 0,1"});
  EXPECT_EQ(attributes(svg, "polyline", "points"), std::vector<std::string>{"2,0 2.5,1 3,0.125"});
  // Without a legend there is nothing to describe.
  EXPECT_EQ(count(svg, "<desc>"), 0u);
  EXPECT_EQ(count(svg, "<text"), 0u);
}

TEST(Svg, CoordinatesAreThePointsOwnAndReadBackExactly) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> spread(-1e6, 1e6);
  std::vector<Point> points{{0.1, -0.3}, {1e-7, 123456.789}, {-3.0000000000000004, 1e5}};
  for (int k = 0; k < 200; ++k) points.push_back({spread(random), spread(random) * 1e-9});
  const std::string svg = recurve::curvesSvg(points, {{{0, 1, 2}, false}});
  const auto cx = attributes(svg, "circle", "cx"), cy = attributes(svg, "circle", "cy");
  ASSERT_EQ(cx.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(read(cx[i]), points[i].x) << i;
    EXPECT_EQ(read(cy[i]), points[i].y) << i;
  }
  EXPECT_EQ(cx[0], "0.1");  // the shortest text, not 0.10000000000000001
  EXPECT_EQ(attributes(svg, "polyline", "points")[0],
            "0.1,-0.3 1e-07,123456.789 -3.0000000000000004,100000");
  // y points up: the drawing is flipped, and the view box spans the flipped y.
  EXPECT_EQ(attributes(svg, "g", "transform"), std::vector<std::string>{"scale(1 -1)"});
}

TEST(Svg, ThePictureIsTheSameAtAnyScaleAndPlace) {
  auto scaled = [](double factor, double shift) {
    std::vector<Point> out;
    for (const Point& p : kPoints) out.push_back({p.x * factor + shift, p.y * factor - shift});
    return out;
  };
  const std::string unit = recurve::curvesSvg(scaled(1, 0), kCurves);
  const std::string big = recurve::curvesSvg(scaled(1024, 4096), kCurves);
  // Pixel size, and line width, dot and view box in proportion to the drawing.
  EXPECT_EQ(attributes(unit, "svg", "width"), attributes(big, "svg", "width"));
  EXPECT_EQ(attributes(unit, "svg", "height"), attributes(big, "svg", "height"));
  EXPECT_EQ(attributes(unit, "svg", "width")[0], "1040");  // 1000 across the larger side
  EXPECT_EQ(read(attributes(big, "g", "stroke-width")[0]),
            1024 * read(attributes(unit, "g", "stroke-width")[0]));
  EXPECT_EQ(read(attributes(big, "circle", "r")[0]),
            1024 * read(attributes(unit, "circle", "r")[0]));
  const auto box = [](const std::string& svg) {
    std::vector<double> v;
    std::istringstream in(attributes(svg, "svg", "viewBox")[0]);
    for (double d; in >> d;) v.push_back(d);
    return v;
  };
  const auto small = box(unit), large = box(big);
  ASSERT_EQ(small.size(), 4u);
  ASSERT_EQ(large.size(), 4u);
  EXPECT_DOUBLE_EQ(large[0], small[0] * 1024 + 4096);
  EXPECT_DOUBLE_EQ(large[1], small[1] * 1024 + 4096);  // the top edge is -(max y + margin)
  EXPECT_DOUBLE_EQ(large[2], small[2] * 1024);
  EXPECT_DOUBLE_EQ(large[3], small[3] * 1024);
  // The view box holds every point: x from the left edge, y up from its lower edge.
  for (const Point& p : kPoints) {
    EXPECT_GT(p.x, small[0]);
    EXPECT_LT(p.x, small[0] + small[2]);
    EXPECT_GT(-p.y, small[1]);
    EXPECT_LT(-p.y, small[1] + small[3]);
  }
}

TEST(Svg, OnePointOrNoneIsAPictureOfTheUnitSize) {
  const std::string one = recurve::curvesSvg({{3, 4}}, {});
  EXPECT_EQ(attributes(one, "svg", "width"), std::vector<std::string>{"40"});
  EXPECT_EQ(attributes(one, "svg", "height"), std::vector<std::string>{"40"});
  EXPECT_EQ(attributes(one, "svg", "viewBox"), std::vector<std::string>{"2.98 -4.02 0.04 0.04"});
  EXPECT_EQ(attributes(one, "circle", "cx"), std::vector<std::string>{"3"});
  const std::string none = recurve::curvesSvg({}, {});
  EXPECT_EQ(count(none, "<circle"), 0u);
  EXPECT_EQ(attributes(none, "svg", "viewBox"), std::vector<std::string>{"-0.02 -1.02 1.04 1.04"});
}

TEST(Svg, LegendNamesAlgorithmParametersAndScore) {
  recurve::SvgLegend legend{"cncur", {{"delta", 1.8}}, std::nullopt, true};
  recurve::Metrics score;
  score.exact = false;
  score.f1 = 0.98765;
  score.hausdorff = 0.0123;
  score.topologyCorrect = true;
  legend.score = score;
  const std::string svg = recurve::curvesSvg(kPoints, kCurves, &legend);
  const std::regex text("<text[^>]*>([^<]*)</text>");
  std::vector<std::string> lines;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
       ++it)
    lines.push_back((*it)[1]);
  ASSERT_EQ(lines.size(), 3u) << svg;
  EXPECT_EQ(lines[0], "Recurve: CNCUR (cncur) on 8 points, 2 curves (1 closed, 1 open)");
  EXPECT_EQ(lines[1], "Parameters: delta = 1.8");
  EXPECT_EQ(lines[2],
            "Score against the truth: not exact, F1 0.988, Hausdorff 1.23 % of the diagonal, "
            "topology right");
  // The same lines are the picture's description.
  EXPECT_NE(svg.find("<desc>" + lines[0] + "\n" + lines[1] + "\n" + lines[2] + "</desc>"),
            std::string::npos);
  // The legend sits below the drawing: its baselines are past the lowest point (-y).
  for (const auto& y : attributes(svg, "text", "y")) EXPECT_GT(read(y), 0.0);

  // Parameters not given show what the algorithm uses; an optional one is off.
  recurve::SvgLegend defaults{"cncur", {}, std::nullopt, true};
  EXPECT_NE(recurve::curvesSvg(kPoints, kCurves, &defaults).find(">Parameters: delta off<"),
            std::string::npos);
  recurve::SvgLegend none{"crust", {}, std::nullopt, true};
  EXPECT_NE(recurve::curvesSvg(kPoints, kCurves, &none).find(">Parameters: none<"),
            std::string::npos);
}

TEST(Svg, AnInvisibleLegendIsOnlyTheDescription) {
  recurve::SvgLegend legend{"crust", {}, std::nullopt, false};
  const std::string svg = recurve::curvesSvg(kPoints, kCurves, &legend);
  EXPECT_EQ(count(svg, "<desc>"), 1u);
  EXPECT_EQ(count(svg, "<text"), 0u);
  const std::string plain = recurve::curvesSvg(kPoints, kCurves);
  EXPECT_EQ(attributes(svg, "svg", "height"), attributes(plain, "svg", "height"));
}

TEST(Svg, LegendTextIsEscaped) {
  recurve::SvgLegend legend{"<b>&\"x\"\x01", {{"a<b", 2}}, std::nullopt, true};
  const std::string svg = recurve::curvesSvg(kPoints, kCurves, &legend);
  EXPECT_NE(svg.find(">Recurve: &lt;b&gt;&amp;&quot;x&quot;\xEF\xBF\xBD on 8 points"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("Parameters: a&lt;b = 2<"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos);
}

TEST(Svg, BadInputIsRefusedNamingWhatAndWhere) {
  std::vector<Point> points = kPoints;
  points[5].y = std::nan("");
  try {
    recurve::curvesSvg(points, kCurves);
    FAIL() << "a NaN point was written";
  } catch (const recurve::InputError& e) {
    EXPECT_EQ(e.index(), 5u);
    EXPECT_STREQ(e.what(), "point 5 is not finite");
  }
  try {
    recurve::curvesSvg(kPoints, {{{0, 1, 8}, false}});
    FAIL() << "an index past the points was written";
  } catch (const recurve::InputError& e) {
    EXPECT_STREQ(e.what(), "polyline 0 names a point past the last one");
  }
}

TEST(ShortestDecimal, FewestDigitsThatReadBack) {
  EXPECT_EQ(recurve::shortestDecimal(0.1), "0.1");
  EXPECT_EQ(recurve::shortestDecimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(recurve::shortestDecimal(1e5), "1e+05");
  EXPECT_EQ(recurve::shortestDecimal(-0.0), "-0");
  EXPECT_EQ(recurve::shortestDecimal(123456), "123456");
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> mantissa(1, 10);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int k = 0; k < 2000; ++k) {
    const double v = mantissa(random) * std::pow(10.0, exponent(random));
    const std::string text = recurve::shortestDecimal(v);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    // No fewer digits read back.
    char shorter[400];  // %g of a double is short; the compiler allows for 309 digits
    int digits = 0;     // significant ones: from the first that is not 0
    for (const char c : text.substr(0, text.find('e')))
      if ((c >= '1' && c <= '9') || (c == '0' && digits > 0)) ++digits;
    if (digits > 1) {
      std::snprintf(shorter, sizeof shorter, "%.*g", digits - 1, v);
      EXPECT_NE(std::strtod(shorter, nullptr), v) << text << " " << shorter;
    }
  }
}

TEST(SvgCli, FormatSvgWithLegendAndTruthDrawsTheScore) {
  const auto points = recurve::test::writeTemp("svg-square.xy", "0 0\n1 0\n1 1\n0 1\n");
  const auto truth = recurve::test::writeTemp("svg-square.gt", "0 1\n1 2\n2 3\n0 3\n");
  const auto r =
      recurve::test::runCli("reconstruct --format svg --legend --truth " + truth + " " + points);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(">Recurve: Auto (auto) on 4 points, 1 curve (1 closed, 0 open)</text>"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(">Score against the truth: exact, F1 1.000, Hausdorff 0.00 % of the "
                       "diagonal, topology right</text>"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(attributes(r.out, "polygon", "points"), std::vector<std::string>{"0,0 1,0 1,1 0,1"});

  // Without --legend the picture only carries the description.
  const auto plain = recurve::test::runCli("reconstruct --format svg " + points);
  EXPECT_EQ(plain.status, 0);
  EXPECT_NE(plain.out.find("<desc>Recurve: Auto (auto)"), std::string::npos) << plain.out;
  EXPECT_EQ(count(plain.out, "<text"), 0u);

  EXPECT_EQ(recurve::test::runCli("reconstruct --legend " + points).status, 64);
  EXPECT_EQ(
      recurve::test::runCli("reconstruct --format svg --truth " + truth + " " + points).status, 64);
  // SVG is not an input of the CLI, and it says so rather than misreading the markup.
  const auto markup = recurve::test::writeTemp("svg-input.svg", r.out);
  const auto asInput = recurve::test::runCli("reconstruct " + markup);
  EXPECT_EQ(asInput.status, 2);
  EXPECT_NE(asInput.out.find(markup + ":1: this is SVG or other XML/HTML markup, not a point list"),
            std::string::npos)
      << asInput.out;
  const auto wrong = recurve::test::writeTemp("svg-wrong.gt", "0 9\n");
  const auto refused =
      recurve::test::runCli("reconstruct --format svg --legend --truth " + wrong + " " + points);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.out.find(wrong + ": "), std::string::npos) << refused.out;
}

}  // namespace
