#include "recurve/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/delaunay.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"

namespace recurve {

std::vector<Point> benchmarkCurve(std::size_t n, unsigned seed) {
  std::vector<Point> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 1 + 0.25 * std::sin(5 * t);
    pts[i] = {r * std::cos(t), r * std::sin(t)};
  }
  std::mt19937 rng(seed);
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

std::vector<Point> benchmarkPoints(const std::string& shape, std::size_t n, unsigned seed) {
  if (shape == "curve") return benchmarkCurve(n, seed);
  if (shape == "curve-outliers") {
    // The curve and n / 20 stray points over its box grown by a tenth, each at least 20
    // spacings from the curve along the ray from the centre (at least 4.5 spacings from
    // it, since the curve's normal is within 60 degrees of that ray).
    std::vector<Point> pts = benchmarkCurve(n, seed);
    const double h = 2 * M_PI * 1.1 / static_cast<double>(std::max<std::size_t>(n, 1));
    std::mt19937 rng(seed + 1);
    std::uniform_real_distribution<double> u(-1.25 * 1.1, 1.25 * 1.1);
    const std::size_t total = n + n / 20;
    while (pts.size() < total) {
      const Point p{u(rng), u(rng)};
      const double r = 1 + 0.25 * std::sin(5 * std::atan2(p.y, p.x));
      if (std::abs(std::hypot(p.x, p.y) - r) >= 20 * h) pts.push_back(p);
    }
    std::shuffle(pts.begin(), pts.end(), rng);
    return pts;
  }
  std::vector<Point> pts;
  pts.reserve(n);
  if (shape == "collinear") {
    for (std::size_t i = 0; i < n; ++i) pts.push_back({double(i), double(i)});
  } else if (shape == "grid") {
    // The largest square grid of at most n points (at least one).
    auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
    while ((side + 1) * (side + 1) <= n) ++side;
    side = std::max<std::size_t>(side, 1);
    for (std::size_t i = 0; i < side; ++i)
      for (std::size_t j = 0; j < side; ++j) pts.push_back({double(i), double(j)});
  } else {
    throw Error("unknown benchmark shape '" + shape +
                "' (known: curve, curve-outliers, collinear, grid)");
  }
  std::mt19937 rng(seed);
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

BenchTiming benchmarkAlgorithm(const std::vector<Point>& points, const Options& options,
                               int repeats) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  BenchTiming best{INFINITY, INFINITY, 0};
  for (int r = 0; r < std::max(1, repeats); ++r) {
    auto t0 = Clock::now();
    volatile std::size_t sink = delaunayOnly(points);
    (void)sink;
    auto t1 = Clock::now();
    const Result result = reconstruct(points, options);
    auto t2 = Clock::now();
    best.delaunayMilliseconds = std::min(best.delaunayMilliseconds, ms(t0, t1));
    best.reconstructMilliseconds = std::min(best.reconstructMilliseconds, ms(t1, t2));
    best.edges = result.edges.size();
  }
  return best;
}

namespace {

EditTimes distribution(std::vector<double> samples) {
  EditTimes out;
  out.samples = samples.size();
  if (samples.empty()) return out;
  std::sort(samples.begin(), samples.end());
  // Nearest rank.
  auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::min(samples.size(), std::max<std::size_t>(k, 1)) - 1];
  };
  out.median = rank(0.5);
  out.p99 = rank(0.99);
  out.max = samples.back();
  return out;
}

}  // namespace

EditTiming benchmarkEdits(const std::vector<Point>& points, const Options& options, int edits,
                          int repeats, unsigned seed) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  EditTiming out;
  out.points = points.size();
  out.reconstructMilliseconds = INFINITY;
  std::vector<Edge> edges;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const auto t0 = Clock::now();
    Result result = reconstruct(points, options);
    out.reconstructMilliseconds = std::min(out.reconstructMilliseconds, ms(t0, Clock::now()));
    edges = std::move(result.edges);
  }
  std::vector<double> lengths;
  lengths.reserve(edges.size());
  for (const auto& [a, b] : edges)
    lengths.push_back(std::sqrt(squaredDistance(points[a], points[b])));
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    out.spacing = lengths[lengths.size() / 2];
  }

  Session session(options);
  out.incremental = session.incremental();
  {
    const auto t0 = Clock::now();
    session.insert(points);
    session.changes();
    out.loadMilliseconds = ms(t0, Clock::now());
  }
  if (points.empty()) return out;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<PointId> pick(0, static_cast<PointId>(points.size() - 1));
  std::uniform_real_distribution<double> unit(0, 1);
  // A uniformly random offset within 0.3 spacing.
  auto offset = [&](const Point& p) {
    const double r = 0.3 * out.spacing * std::sqrt(unit(rng)), a = 2 * M_PI * unit(rng);
    return Point{p.x + r * std::cos(a), p.y + r * std::sin(a)};
  };
  std::vector<double> moves, inserts, removes;
  for (int k = 0; k < edits; ++k) {
    const PointId id = pick(rng);
    const Point to = offset(session.point(id));
    auto t0 = Clock::now();
    session.move(id, to);
    session.changes();
    moves.push_back(ms(t0, Clock::now()));

    const Point at = offset(session.point(pick(rng)));
    t0 = Clock::now();
    const PointId added = session.insert({at}).front();
    session.changes();
    inserts.push_back(ms(t0, Clock::now()));

    t0 = Clock::now();
    session.remove({added});
    session.changes();
    removes.push_back(ms(t0, Clock::now()));
  }
  out.move = distribution(std::move(moves));
  out.insert = distribution(std::move(inserts));
  out.remove = distribution(std::move(removes));
  return out;
}

}  // namespace recurve
