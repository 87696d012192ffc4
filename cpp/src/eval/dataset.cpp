// The ground-truth dataset generator. Every shape is a set of parametric curves; each
// curve is sampled at (possibly varying) arc-length spacing with its corners, ends and
// crossings as samples, and the truth joins consecutive samples.
#include "recurve/dataset.hpp"

// Boost 1.74's JSON parser includes the deprecated <boost/bind.hpp>, which announces the
// deprecation unless told to keep its global placeholders.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <limits>
#include <random>
#include <utility>

#include "core/unit_frame.hpp"

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve {
namespace {

// ---------------------------------------------------------------------------------------
// Portable arithmetic. The standard library's sin, cos and log, its distributions and
// std::shuffle differ between libstdc++/glibc (native) and libc++/musl (wasm). The
// generator therefore uses only + - * /, sqrt and floor (exact or correctly rounded in
// IEEE arithmetic), frexp, and std::mt19937_64 (specified bit for bit by the standard).

constexpr double kPi = 3.141592653589793238462643383279502884;
// pi/2 split so that k * kHalfPiHigh is exact for the small k used here.
constexpr double kHalfPiHigh = 1.57079632673412561417e+00;
constexpr double kHalfPiLow = 6.07710050650619224932e-11;
constexpr double kLn2 = 0.693147180559945309417232121458176568;
constexpr double kSqrtHalf = 0.707106781186547524400844362104849039;

// Taylor series of sin and cos for |r| <= pi/4, highest term first: truncation error
// below 1e-19.
constexpr double kSinTerms[] = {1.0 / 355687428096000.0,
                                -1.0 / 1307674368000.0,
                                1.0 / 6227020800.0,
                                -1.0 / 39916800.0,
                                1.0 / 362880.0,
                                -1.0 / 5040.0,
                                1.0 / 120.0,
                                -1.0 / 6.0,
                                1.0};
constexpr double kCosTerms[] = {-1.0 / 6402373705728000.0,
                                1.0 / 20922789888000.0,
                                -1.0 / 87178291200.0,
                                1.0 / 479001600.0,
                                -1.0 / 3628800.0,
                                1.0 / 40320.0,
                                -1.0 / 720.0,
                                1.0 / 24.0,
                                -1.0 / 2.0,
                                1.0};

template <std::size_t N>
double horner(const double (&terms)[N], double x) {
  double sum = 0;
  for (double term : terms) sum = sum * x + term;
  return sum;
}

struct SinCos {
  double sin;
  double cos;
};

SinCos sinCos(double x) {
  const double k = std::floor(x * (2 / kPi) + 0.5);
  const double r = (x - k * kHalfPiHigh) - k * kHalfPiLow;
  const double r2 = r * r;
  const double s = r * horner(kSinTerms, r2), c = horner(kCosTerms, r2);
  switch (((static_cast<long long>(k) % 4) + 4) % 4) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

// Natural logarithm of a positive finite x: log x = e ln 2 + 2 atanh((m - 1) / (m + 1))
// with x = m 2^e and m in [sqrt(1/2), sqrt(2)).
double naturalLog(double x) {
  int e = 0;
  double m = std::frexp(x, &e);
  if (m < kSqrtHalf) m *= 2, --e;
  const double s = (m - 1) / (m + 1), s2 = s * s;
  double series = 0;  // sum of s2^k / (2k + 1), k = 0..12 (|s2| < 0.03: error below 1e-19)
  for (int k = 12; k >= 0; --k) series = series * s2 + 1.0 / (2 * k + 1);
  return e * kLn2 + 2 * s * series;
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Uniform in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n) {
    constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t limit = kMax - kMax % n;
    std::uint64_t v = engine_();
    while (v >= limit) v = engine_();
    return v % n;
  }

  // Standard normal by the Box-Muller transform.
  double gaussian() {
    const double u1 = static_cast<double>((engine_() >> 11) + 1) * 0x1p-53;  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2 * naturalLog(u1)) * sinCos(2 * kPi * u2).cos;
  }

 private:
  std::mt19937_64 engine_;
};

// SplitMix64 finaliser: decorrelates the per-case seeds derived from the dataset seed.
std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = mixBits(seed);
  for (std::uint64_t p : parts) h = mixBits(h ^ p);
  return h;
}

// ---------------------------------------------------------------------------------------
// Curves and shapes.

using CurveFunction = std::function<Point(double)>;  // t in [0, 1]

struct Curve {
  CurveFunction at;
  bool closed = false;       // closed curves have at(1) == at(0)
  std::vector<double> pins;  // parameters that must be samples (corners, crossings, ...)
};

using Shape = std::vector<Curve>;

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

using ShapeMaker = std::function<Shape(Random&)>;

struct ShapeDefinition {
  const char* name;
  ShapeMaker make;
};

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
Shape tJunctionShape(Random& r) {
  const double at = r.uniform(0.35, 0.65), height = r.uniform(0.8, 1.2);
  const Point foot{-1 + 2 * at, 0};
  return {segmentCurve({-1, 0}, {1, 0}, {at}), segmentCurve(foot, {foot.x, -height})};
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

// ---------------------------------------------------------------------------------------
// Sampling.

// Arc-length spacing as a fraction of the bounding-box diagonal. A circle gets about 110
// samples dense and 36 sparse. Sparse spacing is of the order of the smallest features
// (nested curves 1.7 to 2.5 spacings apart, gear teeth 3 to 4 samples long), where methods
// start to differ.
constexpr double kDenseSpacing = 1.0 / 50;
constexpr double kSparseSpacing = 1.0 / 16;
// Arc-length tables start with this many steps per interval and double until no step is
// longer than 1/16 of the spacing, so fast-moving parametrisations still sample evenly.
constexpr int kTableSteps = 1024;
constexpr int kMaxTableSteps = 1 << 17;
// Pinned samples closer than this (after normalising the diagonal to 1) are one vertex.
constexpr double kJunctionTolerance = 1e-9;

// Spacing as a multiple of the base spacing, at relative arc length s in [0, 1].
using SpacingProfile = std::function<double(double)>;

struct GraphBuilder {
  std::vector<Point> points;
  std::vector<Edge> edges;
  std::vector<std::uint32_t> pinned;  // vertices that other curves may share

  std::uint32_t add(const Point& p, bool isPin) {
    if (isPin) {
      for (std::uint32_t v : pinned) {
        const double dx = points[v].x - p.x, dy = points[v].y - p.y;
        if (dx * dx + dy * dy < kJunctionTolerance * kJunctionTolerance) return v;
      }
      pinned.push_back(static_cast<std::uint32_t>(points.size()));
    }
    points.push_back(p);
    return static_cast<std::uint32_t>(points.size() - 1);
  }

  void join(std::uint32_t a, std::uint32_t b) {
    if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
  }
};

double distance(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

// Samples one curve into the builder: pins are samples; between consecutive pins the
// samples are equally spaced in "arc length / local spacing", so the spacing follows the
// profile and each interval gets a whole number of steps.
void sampleCurve(const Curve& curve, double spacing, const SpacingProfile& profile, double phase,
                 GraphBuilder& out) {
  std::vector<double> breaks;
  for (double p : curve.pins) breaks.push_back(curve.closed ? p - std::floor(p) : p);
  if (curve.closed && breaks.empty()) breaks.push_back(phase);
  if (!curve.closed) breaks.push_back(0), breaks.push_back(1);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const std::size_t intervals = curve.closed ? breaks.size() : breaks.size() - 1;
  // Closed curves run past 1 in their last interval; open curves end at exactly 1.
  auto wrap = [&curve](double t) { return curve.closed && t >= 1 ? t - 1 : t; };

  // Arc-length tables per interval: cumulative length at equal parameter steps.
  std::vector<std::vector<double>> lengths(intervals);
  double total = 0;
  for (std::size_t i = 0; i < intervals; ++i) {
    const double t0 = breaks[i], t1 = i + 1 < breaks.size() ? breaks[i + 1] : breaks[0] + 1;
    for (int steps = kTableSteps;; steps *= 2) {
      std::vector<double>& length = lengths[i];
      length.assign(steps + 1, 0);
      double longest = 0;
      Point previous = curve.at(t0);
      for (int j = 1; j <= steps; ++j) {
        const Point p = curve.at(wrap(t0 + (t1 - t0) * j / steps));
        const double d = distance(previous, p);
        length[j] = length[j - 1] + d;
        longest = std::max(longest, d);
        previous = p;
      }
      if (longest <= spacing / 16 || steps >= kMaxTableSteps) break;
    }
    total += lengths[i].back();
  }

  std::vector<std::uint32_t> chain;
  double before = 0;  // arc length before the current interval
  for (std::size_t i = 0; i < intervals; ++i) {
    const double t0 = breaks[i], t1 = i + 1 < breaks.size() ? breaks[i + 1] : breaks[0] + 1;
    const std::vector<double>& length = lengths[i];
    const int tableSteps = static_cast<int>(length.size()) - 1;
    // Cumulative "steps" u = integral of ds / spacing(s).
    std::vector<double> steps(tableSteps + 1, 0);
    for (int j = 1; j <= tableSteps; ++j) {
      const double ds = length[j] - length[j - 1];
      const double mid = (before + (length[j] + length[j - 1]) / 2) / total;
      steps[j] = steps[j - 1] + ds / (spacing * profile(mid));
    }
    const int count = std::max(1, static_cast<int>(std::floor(steps[tableSteps] + 0.5)));
    chain.push_back(out.add(curve.at(t0), true));
    int j = 0;
    for (int k = 1; k < count; ++k) {
      const double target = steps[tableSteps] * k / count;
      while (steps[j + 1] < target) ++j;
      const double f = (target - steps[j]) / (steps[j + 1] - steps[j]);
      const double t = t0 + (t1 - t0) * (j + f) / tableSteps;
      chain.push_back(out.add(curve.at(wrap(t)), false));
    }
    before += length[tableSteps];
  }
  if (!curve.closed) chain.push_back(out.add(curve.at(breaks.back()), true));
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) out.join(chain[k], chain[k + 1]);
  if (curve.closed) out.join(chain.back(), chain.front());
}

// Rotates the shape by `angle` and maps it so its bounding box is centred on the origin
// with diagonal 1 (measured on a fine sampling of the curves).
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

struct SamplingSpec {
  std::string name;  // "dense" or "sparse"
  double spacing;
};

struct NoiseLevel {
  std::string name;  // used in case names
  double sigma;
};

// Samples, adds noise, shuffles: one finished case.
DatasetCase makeCase(const Shape& shape, double spacing, bool variableDensity, double noise,
                     Random& random) {
  SpacingProfile profile = [](double) { return 1.0; };
  if (variableDensity) {
    // Spacing from 0.5x to 1.5x the base along the curve: a 3x variation.
    const double offset = random.uniform();
    profile = [offset](double s) { return (2 - sinCos(2 * kPi * (s + offset)).cos) / 2; };
  }
  GraphBuilder graph;
  for (const Curve& curve : shape) sampleCurve(curve, spacing, profile, random.uniform(), graph);

  if (noise > 0) {
    const double sigma = noise * boundingDiagonal(graph.points);
    for (Point& p : graph.points) {
      const double dx = random.gaussian(), dy = random.gaussian();
      p.x += sigma * dx, p.y += sigma * dy;
    }
  }

  // Fisher-Yates: order[k] is the vertex placed at position k.
  const std::size_t n = graph.points.size();
  std::vector<std::uint32_t> order(n), position(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<std::uint32_t>(k);
  for (std::size_t k = n; k > 1; --k) std::swap(order[k - 1], order[random.below(k)]);
  DatasetCase out;
  out.noise = noise;
  out.points.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.points[k] = graph.points[order[k]];
    position[order[k]] = static_cast<std::uint32_t>(k);
  }
  for (auto [a, b] : graph.edges) {
    const std::uint32_t i = position[a], j = position[b];
    out.truth.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.truth.begin(), out.truth.end());
  out.truth.erase(std::unique(out.truth.begin(), out.truth.end()), out.truth.end());
  return out;
}

struct ClassDefinition {
  std::string name;
  std::vector<ShapeDefinition> shapes;
  bool variableDensity = false;
  std::vector<NoiseLevel> noise{{"", 0}};
};

const std::vector<ClassDefinition>& classDefinitions() {
  static const std::vector<ClassDefinition> classes{
      {"smooth",
       {{"circle", circleShape},
        {"ellipse", ellipseShape},
        {"blob3", blob3Shape},
        {"blob5", blob5Shape},
        {"superellipse", superellipseShape},
        {"limacon", limaconShape},
        {"peanut", peanutShape},
        {"fourier", fourierShape},
        {"gear", gearShape}}},
      {"open",
       {{"segment", segmentShape},
        {"arc", arcShape},
        {"big-arc", bigArcShape},
        {"sine", sineShape},
        {"spiral", spiralShape},
        {"parabola", parabolaShape},
        {"s-curve", sCurveShape},
        {"hook", hookShape},
        {"bell", bellShape}}},
      {"components",
       {{"annulus", annulusShape},
        {"rings", ringsShape},
        {"pair", pairShape},
        {"trio", trioShape},
        {"circle-line", circleLineShape},
        {"smiley", smileyShape},
        {"lines", linesShape},
        {"arc-in-ellipse", arcInEllipseShape},
        {"blob-and-wave", blobAndWaveShape}}},
      {"corners",
       {{"triangle", triangleShape},
        {"square", squareShape},
        {"hexagon", hexagonShape},
        {"star5", star5Shape},
        {"star7", star7Shape},
        {"l-shape", lShape},
        {"rectangle", rectangleShape},
        {"arrow", arrowShape},
        {"zigzag", zigzagShape}}},
      {"crossings",
       {{"figure-eight", figureEightShape},
        {"x-cross", crossShape},
        {"t-junction", tJunctionShape},
        {"theta", thetaShape},
        {"y-junction", yJunctionShape},
        {"limacon-loop", limaconLoopShape},
        {"two-circles", twoCirclesShape},
        {"hash", hashShape},
        {"pentagram", pentagramShape}}},
      {"density",
       {{"circle", circleShape},
        {"ellipse", ellipseShape},
        {"blob5", blob5Shape},
        {"limacon", limaconShape},
        {"superellipse", superellipseShape},
        {"peanut", peanutShape},
        {"spiral", spiralShape},
        {"sine", sineShape},
        {"arc", arcShape}},
       true},
      {"noise",
       {{"circle", circleShape},
        {"ellipse", ellipseShape},
        {"blob3", blob3Shape},
        {"peanut", peanutShape},
        {"fourier", fourierShape},
        {"arc", arcShape},
        {"sine", sineShape},
        {"annulus", annulusShape}},
       false,
       {{"low", 0.003}, {"mid", 0.01}, {"high", 0.03}}},
  };
  return classes;
}

// Shortest decimal text that reads back as the same double.
std::string formatDouble(double v) {
  char buffer[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

}  // namespace

const std::vector<std::string>& datasetClasses() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ClassDefinition& c : classDefinitions()) out.push_back(c.name);
    return out;
  }();
  return names;
}

std::vector<DatasetCase> generateDataset(std::uint64_t seed) {
  const std::vector<SamplingSpec> samplings{{"dense", kDenseSpacing}, {"sparse", kSparseSpacing}};
  std::vector<DatasetCase> cases;
  const auto& classes = classDefinitions();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const ClassDefinition& definition = classes[c];
    for (std::size_t s = 0; s < definition.shapes.size(); ++s) {
      // One geometry per shape (parameters and rotation), shared by its samplings.
      Random shapeRandom(deriveSeed(seed, {c, s}));
      const Shape raw = definition.shapes[s].make(shapeRandom);
      const Shape shape = normalise(raw, 2 * kPi * shapeRandom.uniform());
      for (std::size_t d = 0; d < samplings.size(); ++d) {
        for (std::size_t k = 0; k < definition.noise.size(); ++k) {
          Random random(deriveSeed(seed, {c, s, d + 1, k + 1}));
          DatasetCase item = makeCase(shape, samplings[d].spacing, definition.variableDensity,
                                      definition.noise[k].sigma, random);
          item.featureClass = definition.name;
          item.shape = definition.shapes[s].name;
          item.sampling = samplings[d].name;
          item.name = definition.name + "-" +
                      (definition.noise[k].name.empty() ? "" : definition.noise[k].name + "-") +
                      item.shape + "-" + item.sampling;
          cases.push_back(std::move(item));
        }
      }
    }
  }
  return cases;
}

void writeDatasetIndex(std::ostream& out, const std::vector<DatasetCase>& cases,
                       std::uint64_t seed) {
  out << "{\n  \"seed\": " << seed << ",\n  \"cases\": [\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const DatasetCase& c = cases[i];
    out << "    {\"name\": \"" << c.name << "\", \"class\": \"" << c.featureClass
        << "\", \"shape\": \"" << c.shape << "\", \"sampling\": \"" << c.sampling
        << "\", \"noise\": " << formatDouble(c.noise) << ", \"points\": " << c.points.size()
        << ", \"edges\": " << c.truth.size() << "}" << (i + 1 < cases.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

std::vector<DatasetIndexEntry> parseDatasetIndex(std::istream& in) {
  namespace pt = boost::property_tree;
  pt::ptree root;
  try {
    pt::read_json(in, root);
  } catch (const pt::json_parser_error& e) {
    throw Error("index.json: line " + std::to_string(e.line()) + ": " + e.message());
  }
  const auto cases = root.get_child_optional("cases");
  if (!cases) throw Error("index.json: no \"cases\" array");
  std::vector<DatasetIndexEntry> out;
  for (const auto& [key, item] : *cases) {
    (void)key;
    DatasetIndexEntry entry;
    try {
      entry.name = item.get<std::string>("name");
      entry.featureClass = item.get<std::string>("class");
      entry.shape = item.get<std::string>("shape", "");
      entry.sampling = item.get<std::string>("sampling", "");
      entry.noise = item.get<double>("noise", 0.0);
    } catch (const pt::ptree_error& e) {
      throw Error("index.json: case " + std::to_string(out.size()) + ": " + e.what());
    }
    if (entry.name.empty() || entry.name.find_first_of("/\\") != std::string::npos)
      throw Error("index.json: case " + std::to_string(out.size()) + ": bad name '" + entry.name +
                  "'");
    out.push_back(std::move(entry));
  }
  return out;
}

void writeDatasetPoints(std::ostream& out, const std::vector<Point>& points) {
  for (const Point& p : points) out << formatDouble(p.x) << " " << formatDouble(p.y) << "\n";
}

void writeDatasetEdges(std::ostream& out, const std::vector<Edge>& edges) {
  for (const auto& [a, b] : edges) out << a << " " << b << "\n";
}

}  // namespace recurve
