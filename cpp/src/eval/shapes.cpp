#include "eval/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve::datagen {
namespace {

Point polar(double radius, double angle) {
  const SinCos a = sinCos(angle);
  return {radius * a.cos, radius * a.sin};
}

Point lerp(const Point& a, const Point& b, double f) {
  return {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
}

double degrees(double d) { return d * kPi / 180; }

// A closed star-shaped curve r(theta), theta = 2 pi t.
Curve polarCurve(std::function<double(double)> radius, std::vector<double> pins = {}) {
  return {[radius](double t) {
            const double theta = 2 * kPi * t;
            return polar(radius(theta), theta);
          },
          true, std::move(pins)};
}

Curve ellipseCurve(Point centre, double rx, double ry, std::vector<double> pins = {}) {
  return {[=](double t) {
            const SinCos a = sinCos(2 * kPi * t);
            return Point{centre.x + rx * a.cos, centre.y + ry * a.sin};
          },
          true, std::move(pins)};
}

Curve circleCurve(Point centre, double r, std::vector<double> pins = {}) {
  return ellipseCurve(centre, r, r, std::move(pins));
}

// An open arc from angle `from` to `to` (radians, either direction).
Curve arcCurve(Point centre, double r, double from, double to) {
  return {[=](double t) {
            const Point p = polar(r, from + (to - from) * t);
            return Point{centre.x + p.x, centre.y + p.y};
          },
          false,
          {}};
}

// A straight chain through `vertices`, vertex k at t = k / sides, every vertex pinned
// (corners are samples). `sidePins` adds pins at fractions along given sides.
Curve polylineCurve(std::vector<Point> vertices, bool closed,
                    std::vector<std::pair<std::size_t, double>> sidePins = {}) {
  const std::size_t sides = closed ? vertices.size() : vertices.size() - 1;
  Curve curve;
  curve.closed = closed;
  for (std::size_t k = 0; k < sides; ++k) curve.pins.push_back(static_cast<double>(k) / sides);
  for (const auto& [side, fraction] : sidePins) curve.pins.push_back((side + fraction) / sides);
  curve.at = [vertices, sides](double t) {
    const double u = t * static_cast<double>(sides);
    const double nearest = std::floor(u + 0.5);
    if (std::abs(u - nearest) < 1e-12) {  // exactly on a corner
      return vertices[static_cast<std::size_t>(nearest) % vertices.size()];
    }
    const std::size_t k = std::min(static_cast<std::size_t>(u), sides - 1);
    return lerp(vertices[k], vertices[(k + 1) % vertices.size()], u - static_cast<double>(k));
  };
  return curve;
}

Curve segmentCurve(Point a, Point b, std::vector<double> pins = {}) {
  Curve curve{[=](double t) { return lerp(a, b, t); }, false, std::move(pins)};
  return curve;
}

// An open graph y = f(x) for x in [x0, x1].
Curve graphCurve(std::function<double(double)> f, double x0, double x1) {
  return {[=](double t) {
            const double x = x0 + (x1 - x0) * t;
            return Point{x, f(x)};
          },
          false,
          {}};
}

// Sides of a regular polygon or star through `count` vertices on radius 1 (and `inner`
// between them for a star).
std::vector<Point> regularVertices(std::size_t count, double inner = 0) {
  std::vector<Point> out;
  for (std::size_t k = 0; k < count; ++k) {
    const double angle = kPi / 2 + 2 * kPi * static_cast<double>(k) / count;
    out.push_back(polar(1, angle));
    if (inner > 0) out.push_back(polar(inner, angle + kPi / count));
  }
  return out;
}

Shape circleShape(Random&) { return {circleCurve({0, 0}, 1)}; }
Shape ellipseShape(Random& r) { return {ellipseCurve({0, 0}, r.uniform(1.8, 2.6), 1)}; }
Shape blob3Shape(Random& r) {
  const double a = r.uniform(0.15, 0.3);
  return {polarCurve([a](double th) { return 1 + a * sinCos(3 * th).sin; })};
}
Shape blob5Shape(Random& r) {
  const double a = r.uniform(0.12, 0.22);
  return {polarCurve([a](double th) { return 1 + a * sinCos(5 * th).sin; })};
}
// |x/a|^4 + |y|^4 = 1, a rounded rectangle, in polar form (an even-speed parametrisation).
Shape superellipseShape(Random& r) {
  const double a = r.uniform(1.0, 1.5);
  return {{[a](double t) {
             const SinCos s = sinCos(2 * kPi * t);
             const double c2 = s.cos * s.cos, s2 = s.sin * s.sin;
             const double radius = 1 / std::sqrt(std::sqrt(c2 * c2 + s2 * s2));
             return Point{a * radius * s.cos, radius * s.sin};
           },
           true,
           {}}};
}
// A dimpled limacon r = b + cos(theta), b < 2.
Shape limaconShape(Random& r) {
  const double b = r.uniform(1.5, 1.9);
  return {polarCurve([b](double th) { return b + sinCos(th).cos; })};
}
Shape peanutShape(Random& r) {
  const double a = r.uniform(0.35, 0.5);
  return {polarCurve([a](double th) { return 1 + a * sinCos(2 * th).cos; })};
}
// A random star-shaped blob: r = 1 + low-order Fourier terms (r stays above 0.6).
Shape fourierShape(Random& r) {
  std::vector<std::pair<double, double>> terms;
  for (int k = 2; k <= 5; ++k) {
    // Two statements: the order of evaluation of function arguments differs by compiler.
    const double scale = 0.15 / k;
    const double cosine = r.uniform(-scale, scale);
    const double sine = r.uniform(-scale, scale);
    terms.emplace_back(cosine, sine);
  }
  return {polarCurve([terms](double th) {
    double radius = 1;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const SinCos a = sinCos(static_cast<double>(i + 2) * th);
      radius += terms[i].first * a.cos + terms[i].second * a.sin;
    }
    return radius;
  })};
}
Shape gearShape(Random& r) {
  const double teeth = static_cast<double>(9 + r.below(4));
  return {polarCurve([teeth](double th) { return 1 + 0.05 * sinCos(teeth * th).sin; })};
}

Shape segmentShape(Random&) { return {segmentCurve({0, 0}, {1, 0})}; }
Shape arcShape(Random& r) { return {arcCurve({0, 0}, 1, 0, degrees(r.uniform(100, 150)))}; }
Shape bigArcShape(Random& r) { return {arcCurve({0, 0}, 1, 0, degrees(r.uniform(250, 290)))}; }
Shape sineShape(Random& r) {
  const double a = r.uniform(0.4, 0.6);
  return {graphCurve([a](double x) { return a * sinCos(kPi * x).sin; }, 0, 4)};
}
// Two turns of an Archimedean spiral, 0.5 between turns.
Shape spiralShape(Random&) {
  return {{[](double t) {
             const double theta = 4 * kPi * t;
             return polar(0.3 + theta / (4 * kPi), theta);
           },
           false,
           {}}};
}
Shape parabolaShape(Random& r) {
  const double c = r.uniform(0.8, 1.5);
  return {graphCurve([c](double x) { return c * x * x; }, -1, 1)};
}
// Two half-turn arcs joined with a common tangent.
Shape sCurveShape(Random&) {
  return {{[](double t) {
             if (t <= 0.5) {
               const Point p = polar(0.5, degrees(270) * (2 * t));
               return Point{p.x, 0.5 + p.y};
             }
             const Point p = polar(0.5, degrees(90) - degrees(270) * (2 * t - 1));
             return Point{p.x, p.y - 0.5};
           },
           false,
           {}}};
}
// A straight shank ending in a half circle.
Shape hookShape(Random&) {
  return {{[](double t) {
             if (t <= 0.5) return Point{0, 1 - 2 * t};
             const Point p = polar(0.4, -kPi * (2 * t - 1));
             return Point{p.x - 0.4, p.y};
           },
           false,
           {}}};
}
Shape bellShape(Random& r) {
  const double w = r.uniform(0.5, 0.8);
  return {graphCurve([w](double x) { return 1 / (1 + (x / w) * (x / w)); }, -3, 3)};
}

Shape annulusShape(Random& r) {
  return {circleCurve({0, 0}, 1), circleCurve({0, 0}, r.uniform(0.55, 0.7))};
}
Shape ringsShape(Random&) {
  return {circleCurve({0, 0}, 1), circleCurve({0, 0}, 0.7), circleCurve({0, 0}, 0.4)};
}
Shape pairShape(Random& r) {
  const double half = 1 + r.uniform(0.2, 0.4);
  return {circleCurve({-half, 0}, 1), circleCurve({half, 0}, 1)};
}
Shape trioShape(Random& r) {
  Shape shape;
  for (int k = -1; k <= 1; ++k) shape.push_back(ellipseCurve({1.5 * k, 0}, 0.6, r.uniform(0.5, 1)));
  return shape;
}
Shape circleLineShape(Random&) {
  return {circleCurve({0, 0}, 1), segmentCurve({1.5, -1}, {1.5, 1})};
}
Shape smileyShape(Random&) {
  return {circleCurve({0, 0}, 1), circleCurve({-0.35, 0.3}, 0.15), circleCurve({0.35, 0.3}, 0.15),
          arcCurve({0, 0}, 0.55, degrees(200), degrees(340))};
}
Shape linesShape(Random& r) {
  const double gap = r.uniform(0.4, 0.6);
  Shape shape;
  for (int k = 0; k < 3; ++k) shape.push_back(segmentCurve({0, gap * k}, {2, gap * k}));
  return shape;
}
Shape arcInEllipseShape(Random&) {
  return {ellipseCurve({0, 0}, 1.6, 1), arcCurve({0, 0}, 0.5, 0, kPi)};
}
Shape blobAndWaveShape(Random& r) {
  Shape shape = blob5Shape(r);
  shape.push_back(
      graphCurve([](double x) { return -1.6 + 0.2 * sinCos(2 * kPi * x / 1.5).sin; }, -1.5, 1.5));
  return shape;
}

Shape triangleShape(Random&) { return {polylineCurve(regularVertices(3), true)}; }
Shape squareShape(Random&) { return {polylineCurve(regularVertices(4), true)}; }
Shape hexagonShape(Random&) { return {polylineCurve(regularVertices(6), true)}; }
Shape star5Shape(Random& r) {
  return {polylineCurve(regularVertices(5, r.uniform(0.4, 0.5)), true)};
}
Shape star7Shape(Random& r) {
  return {polylineCurve(regularVertices(7, r.uniform(0.5, 0.6)), true)};
}
Shape lShape(Random& r) {
  const double w = r.uniform(0.35, 0.5);
  return {polylineCurve({{0, 0}, {1.2, 0}, {1.2, w}, {w, w}, {w, 1.6}, {0, 1.6}}, true)};
}
Shape rectangleShape(Random& r) {
  const double length = r.uniform(2.5, 3.5);
  return {polylineCurve({{0, 0}, {length, 0}, {length, 1}, {0, 1}}, true)};
}
Shape arrowShape(Random&) {
  return {polylineCurve({{0, 0.2}, {1, 0.2}, {1, 0.5}, {1.6, 0}, {1, -0.5}, {1, -0.2}, {0, -0.2}},
                        true)};
}
Shape zigzagShape(Random&) {
  std::vector<Point> vertices;
  for (int k = 0; k < 6; ++k) vertices.push_back({0.5 * k, (k % 2) * 0.6});
  return {polylineCurve(vertices, false)};
}

// Crossing and junction points are pins on every curve through them, so they become one
// shared sample (see mergeJunctions).
Shape figureEightShape(Random& r) {
  const double a = r.uniform(0.8, 1.2);
  return {{[a](double t) {
             const SinCos s = sinCos(2 * kPi * t);
             return Point{s.cos, a * s.sin * s.cos};
           },
           true,
           {0.25, 0.75}}};
}
Shape crossShape(Random& r) {
  const double half = degrees(r.uniform(50, 90)) / 2;
  const Point a = polar(1, half), b = polar(1, -half);
  return {segmentCurve({-a.x, -a.y}, a, {0.5}), segmentCurve({-b.x, -b.y}, b, {0.5})};
}
// An X at a shallow angle: the branches run within a spacing of each other for several
// samples.
Shape shallowCrossShape(Random& r) {
  const double half = degrees(r.uniform(15, 45)) / 2;
  const Point a = polar(1, half), b = polar(1, -half);
  return {segmentCurve({-a.x, -a.y}, a, {0.5}), segmentCurve({-b.x, -b.y}, b, {0.5})};
}
// Hatching: four short strokes across a long one, each at its own angle and place.
Shape hatchShape(Random& r) {
  Shape shape{segmentCurve({-1, 0}, {1, 0})};
  for (int k = 0; k < 4; ++k) {
    const double x = -0.75 + 0.5 * k + r.uniform(-0.1, 0.1);
    // One draw per statement: the order of evaluation of arguments is the compiler's.
    const double half = r.uniform(0.25, 0.35), angle = degrees(r.uniform(55, 125));
    const Point d = polar(half, angle);
    shape.back().pins.push_back((x + 1) / 2);
    shape.push_back(segmentCurve({x - d.x, -d.y}, {x + d.x, d.y}, {0.5}));
  }
  return shape;
}
// Two waves that cross each other four times, at 40 to 90 degrees.
Shape crossingWavesShape(Random& r) {
  const double a = r.uniform(0.25, 0.35);
  // y = a sin(pi x) and y = -a sin(pi x) cross where sin(pi x) = 0: x = 0, 1, 2, 3, 4.
  Shape shape{graphCurve([a](double x) { return a * sinCos(kPi * x).sin; }, -0.5, 4.5),
              graphCurve([a](double x) { return -a * sinCos(kPi * x).sin; }, -0.5, 4.5)};
  for (Curve& curve : shape) curve.pins = {0.1, 0.3, 0.5, 0.7, 0.9};
  return shape;
}
Shape tJunctionShape(Random& r) {
  const double at = r.uniform(0.35, 0.65), height = r.uniform(0.8, 1.2);
  const Point foot{-1 + 2 * at, 0};
  return {segmentCurve({-1, 0}, {1, 0}, {at}), segmentCurve(foot, {foot.x, -height})};
}
// The junctions with the branch that meets another curve stopping short of it.
Shape tShortShape(Random& r) {
  const double at = r.uniform(0.35, 0.65), height = r.uniform(0.8, 1.2);
  const Point foot{-1 + 2 * at, 0};
  Shape shape{segmentCurve({-1, 0}, {1, 0}), segmentCurve(foot, {foot.x, -height})};
  shape.back().startsShort = true;
  return shape;
}
// An oblique T: the branch meets the bar at 40 to 70 degrees.
Shape yShortShape(Random& r) {
  const double at = r.uniform(0.35, 0.65), angle = r.uniform(40, 70);
  const Point foot{-1 + 2 * at, 0};
  const Point tip = polar(1, degrees(-angle));
  Shape shape{segmentCurve({-1, 0}, {1, 0}), segmentCurve(foot, {foot.x + tip.x, tip.y})};
  shape.back().startsShort = true;
  return shape;
}
Shape thetaShortShape(Random&) {
  Shape shape{circleCurve({0, 0}, 1), segmentCurve({1, 0}, {-1, 0})};
  shape.back().startsShort = shape.back().endsShort = true;
  return shape;
}
Shape thetaShape(Random&) {
  return {circleCurve({0, 0}, 1, {0, 0.5}), segmentCurve({1, 0}, {-1, 0})};
}
Shape yJunctionShape(Random&) {
  Shape shape;
  for (double angle : {90.0, 210.0, 330.0})
    shape.push_back(segmentCurve({0, 0}, polar(1, degrees(angle))));
  return shape;
}
// r = 1/2 + cos(theta) passes through the origin at theta = 2pi/3 and 4pi/3.
Shape limaconLoopShape(Random&) {
  return {polarCurve([](double th) { return 0.5 + sinCos(th).cos; }, {1.0 / 3, 2.0 / 3})};
}
// Unit circles at (-1/2, 0) and (1/2, 0) cross at (0, +-sqrt(3)/2).
Shape twoCirclesShape(Random&) {
  return {circleCurve({-0.5, 0}, 1, {1.0 / 6, 5.0 / 6}),
          circleCurve({0.5, 0}, 1, {1.0 / 3, 2.0 / 3})};
}
Shape hashShape(Random& r) {
  const double c = r.uniform(0.3, 0.4);
  const double lo = (1 - c) / 2, hi = (1 + c) / 2;  // where the other lines cross, along [-1, 1]
  return {segmentCurve({-1, -c}, {1, -c}, {lo, hi}), segmentCurve({-1, c}, {1, c}, {lo, hi}),
          segmentCurve({-c, -1}, {-c, 1}, {lo, hi}), segmentCurve({c, -1}, {c, 1}, {lo, hi})};
}
// The star polygon {5/2}: each side is crossed by two others, dividing it in the golden
// ratio (outer : middle = phi : 1).
Shape pentagramShape(Random&) {
  const std::vector<Point> ring = regularVertices(5);
  std::vector<Point> vertices;
  for (std::size_t k = 0; k < 5; ++k) vertices.push_back(ring[(2 * k) % 5]);
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double first = phi / (2 * phi + 1), second = (phi + 1) / (2 * phi + 1);
  std::vector<std::pair<std::size_t, double>> crossings;
  for (std::size_t side = 0; side < 5; ++side) {
    crossings.emplace_back(side, first);
    crossings.emplace_back(side, second);
  }
  return {polylineCurve(vertices, true, crossings)};
}

}  // namespace

const ShapeMaker& shapeNamed(const std::string& name) {
  static const std::map<std::string, ShapeMaker> shapes{
      {"circle", circleShape},
      {"ellipse", ellipseShape},
      {"blob3", blob3Shape},
      {"blob5", blob5Shape},
      {"superellipse", superellipseShape},
      {"limacon", limaconShape},
      {"peanut", peanutShape},
      {"fourier", fourierShape},
      {"gear", gearShape},
      {"segment", segmentShape},
      {"arc", arcShape},
      {"big-arc", bigArcShape},
      {"sine", sineShape},
      {"spiral", spiralShape},
      {"parabola", parabolaShape},
      {"s-curve", sCurveShape},
      {"hook", hookShape},
      {"bell", bellShape},
      {"annulus", annulusShape},
      {"rings", ringsShape},
      {"pair", pairShape},
      {"trio", trioShape},
      {"circle-line", circleLineShape},
      {"smiley", smileyShape},
      {"lines", linesShape},
      {"arc-in-ellipse", arcInEllipseShape},
      {"blob-and-wave", blobAndWaveShape},
      {"triangle", triangleShape},
      {"square", squareShape},
      {"hexagon", hexagonShape},
      {"star5", star5Shape},
      {"star7", star7Shape},
      {"l-shape", lShape},
      {"rectangle", rectangleShape},
      {"arrow", arrowShape},
      {"zigzag", zigzagShape},
      {"figure-eight", figureEightShape},
      {"x-cross", crossShape},
      {"shallow-x", shallowCrossShape},
      {"hatch", hatchShape},
      {"crossing-waves", crossingWavesShape},
      {"t-junction", tJunctionShape},
      {"theta", thetaShape},
      {"t-short", tShortShape},
      {"y-short", yShortShape},
      {"theta-short", thetaShortShape},
      {"y-junction", yJunctionShape},
      {"limacon-loop", limaconLoopShape},
      {"two-circles", twoCirclesShape},
      {"hash", hashShape},
      {"pentagram", pentagramShape},
  };
  const auto found = shapes.find(name);
  if (found == shapes.end()) throw std::logic_error("no dataset shape '" + name + "'");
  return found->second;
}

Shape normalise(const Shape& shape, double angle) {
  const SinCos rotation = sinCos(angle);
  auto rotate = [rotation](const Point& p) {
    return Point{rotation.cos * p.x - rotation.sin * p.y, rotation.sin * p.x + rotation.cos * p.y};
  };
  double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
  for (const Curve& curve : shape) {
    for (int j = 0; j <= 4096; ++j) {
      const Point p = rotate(curve.at(j / 4096.0));
      minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
      minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
  }
  const Point centre{(minX + maxX) / 2, (minY + maxY) / 2};
  const double scale = 1 / std::sqrt((maxX - minX) * (maxX - minX) + (maxY - minY) * (maxY - minY));
  Shape out;
  for (const Curve& curve : shape) {
    Curve mapped = curve;
    mapped.at = [at = curve.at, rotate, centre, scale](double t) {
      const Point p = rotate(at(t));
      return Point{(p.x - centre.x) * scale, (p.y - centre.y) * scale};
    };
    out.push_back(std::move(mapped));
  }
  return out;
}

}  // namespace recurve::datagen
