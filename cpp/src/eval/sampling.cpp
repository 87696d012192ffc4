#include "eval/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "core/unit_frame.hpp"

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve::datagen {
namespace {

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
                 double firstStep, GraphBuilder& out) {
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
    // The first sample after the pin `firstStep` of a step on, the others a step apart
    // (exactly k / count of the way when firstStep is 1).
    for (int k = 1; k < count; ++k) {
      const double target = steps[tableSteps] * (k - 1 + firstStep) / (count - 1 + firstStep);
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

// The squared distance from p to the segment ab.
double squaredToSegment(const Point& p, const Point& a, const Point& b) {
  const double ux = b.x - a.x, uy = b.y - a.y, wx = p.x - a.x, wy = p.y - a.y;
  const double length = ux * ux + uy * uy;
  const double t = length > 0 ? std::clamp((wx * ux + wy * uy) / length, 0.0, 1.0) : 0.0;
  const double dx = wx - t * ux, dy = wy - t * uy;
  return dx * dx + dy * dy;
}

// Uniform points over the bounding box grown by 10% (5% a side), each at least
// `clearance` from every truth edge of the clean samples; fewer when the box has too
// little room (the draws are bounded, so every seed ends).
std::vector<Point> strayPoints(const GraphBuilder& clean, std::size_t count, double clearance,
                               Random& random) {
  double minX = clean.points[0].x, maxX = minX, minY = clean.points[0].y, maxY = minY;
  for (const Point& p : clean.points) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  }
  const double growX = (maxX - minX) / 20, growY = (maxY - minY) / 20;
  std::vector<Point> out;
  for (std::size_t draws = 0; out.size() < count && draws < 200 * count; ++draws) {
    const Point p{random.uniform(minX - growX, maxX + growX),
                  random.uniform(minY - growY, maxY + growY)};
    bool clear = true;
    for (const auto& [a, b] : clean.edges)
      if (squaredToSegment(p, clean.points[a], clean.points[b]) < clearance * clearance) {
        clear = false;
        break;
      }
    if (clear) out.push_back(p);
  }
  return out;
}

}  // namespace

DatasetCase makeCase(const Shape& shape, double spacing, bool variableDensity, double noise,
                     Random& random, double outlierRate, bool unevenBranches) {
  SpacingProfile profile = [](double) { return 1.0; };
  if (variableDensity) {
    // Spacing from 0.5x to 1.5x the base along the curve: a 3x variation.
    const double offset = random.uniform();
    profile = [offset](double s) { return (2 - sinCos(2 * kPi * (s + offset)).cos) / 2; };
  }
  GraphBuilder graph;
  for (const Curve& curve : shape) {
    double own = spacing, firstStep = 1;
    if (unevenBranches) {
      own = spacing * random.uniform(0.7, 1.3);
      firstStep = random.uniform(0.35, 1);
    }
    sampleCurve(curve, own, profile, random.uniform(), firstStep, graph);
  }
  const std::size_t curveSamples = graph.points.size();
  std::vector<Point> strays;
  if (outlierRate > 0) {
    const auto count = static_cast<std::size_t>(
        std::max(1.0, std::floor(outlierRate * static_cast<double>(curveSamples) + 0.5)));
    strays = strayPoints(graph, count, kOutlierClearance * spacing, random);
  }

  if (noise > 0) {
    const double sigma = noise * boundingDiagonal(graph.points);
    for (Point& p : graph.points) {
      const double dx = random.gaussian(), dy = random.gaussian();
      p.x += sigma * dx, p.y += sigma * dy;
    }
  }

  graph.points.insert(graph.points.end(), strays.begin(), strays.end());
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
  for (std::size_t v = curveSamples; v < n; ++v) out.outliers.push_back(position[v]);
  std::sort(out.outliers.begin(), out.outliers.end());
  return out;
}

}  // namespace recurve::datagen
