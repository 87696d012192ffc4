// Small point-set builders shared by the C++ tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "recurve/types.hpp"

namespace recurve::test {

// Points along an ellipse, ordered by angle (the ground-truth order).
inline std::vector<Point> ellipse(std::size_t n, double rx, double ry, double cx = 0,
                                  double cy = 0) {
  std::vector<Point> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    pts.push_back({cx + rx * std::cos(t), cy + ry * std::sin(t)});
  }
  return pts;
}

inline std::vector<Point> circle(std::size_t n, double r = 1, double cx = 0, double cy = 0) {
  return ellipse(n, r, r, cx, cy);
}

// Points along a polar curve r(t) = 1 + a sin(k t), ordered.
inline std::vector<Point> blob(std::size_t n, int lobes = 5, double a = 0.25) {
  std::vector<Point> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 1 + a * std::sin(lobes * t);
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return pts;
}

// blob(n) with Gaussian noise of the given sigma on both coordinates, still ordered.
inline std::vector<Point> noisyBlob(std::size_t n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0, noise);
  auto pts = blob(n);
  for (auto& p : pts) p.x += jitter(rng), p.y += jitter(rng);
  return pts;
}

// An open circular arc from angle 0 to `sweep`, ordered.
inline std::vector<Point> arc(std::size_t n, double sweep) {
  std::vector<Point> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = sweep * static_cast<double>(i) / static_cast<double>(n - 1);
    pts.push_back({std::cos(t), std::sin(t)});
  }
  return pts;
}

// A shuffled copy plus, for each shuffled position, the original (ordered) index.
struct Shuffled {
  std::vector<Point> points;
  std::vector<std::uint32_t> original;
};

inline Shuffled shuffle(const std::vector<Point>& ordered, unsigned seed = 7) {
  Shuffled s;
  s.original.resize(ordered.size());
  std::iota(s.original.begin(), s.original.end(), 0u);
  std::mt19937 rng(seed);
  std::shuffle(s.original.begin(), s.original.end(), rng);
  for (auto i : s.original) s.points.push_back(ordered[i]);
  return s;
}

// The ground-truth edges of an ordered sample: consecutive points, plus the closing edge.
inline std::set<Edge> chainEdges(std::size_t n, bool closed, std::uint32_t offset = 0) {
  std::set<Edge> edges;
  for (std::uint32_t i = 0; i + 1 < n; ++i) edges.insert({offset + i, offset + i + 1});
  if (closed && n > 2) edges.insert({offset, offset + static_cast<std::uint32_t>(n - 1)});
  return edges;
}

// Maps result edges (shuffled indices) back to ordered indices.
inline std::set<Edge> unshuffle(const std::vector<Edge>& edges, const Shuffled& s) {
  std::set<Edge> out;
  for (auto [a, b] : edges) {
    const auto i = s.original[a], j = s.original[b];
    out.insert({std::min(i, j), std::max(i, j)});
  }
  return out;
}

}  // namespace recurve::test
