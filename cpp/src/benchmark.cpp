#include "recurve/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "delaunay.hpp"
#include "recurve/reconstruct.hpp"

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

}  // namespace recurve
