// incircleFast must agree with CGAL's exact predicate whenever it answers.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <random>

#include "core/exact_incircle.hpp"

namespace recurve {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int cgalSign(double ax, double ay, double bx, double by, double cx, double cy, double dx,
             double dy) {
  return static_cast<int>(K().side_of_oriented_circle_2_object()(
      K::Point_2(ax, ay), K::Point_2(bx, by), K::Point_2(cx, cy), K::Point_2(dx, dy)));
}

TEST(ExactIncircle, ExactlyCocircularIntegerPointsGiveZero) {
  // (±3, ±4), (±5, 0), (0, ±5) all lie on the circle of radius 5.
  EXPECT_EQ(exact::incircleFast(5, 0, 0, 5, -5, 0, 3, 4), 0);
  EXPECT_EQ(exact::incircleFast(5, 0, 0, 5, -5, 0, 0, 0), 1);   // centre: inside
  EXPECT_EQ(exact::incircleFast(5, 0, 0, 5, -5, 0, 9, 9), -1);  // far: outside
}

TEST(ExactIncircle, AgreesWithCgalOnNearlyCocircularSamples) {
  // Dense samples of smooth curves: the case the fast path exists for.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), jitter(-1, 1);
  int decided = 0, total = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double centreX = jitter(rng) * 10, centreY = jitter(rng) * 10;
    const double radius = std::ldexp(1.0, static_cast<int>(jitter(rng) * 10));
    const double t0 = angle(rng), step = 1e-4 * (1 + std::fabs(jitter(rng)));
    double x[4], y[4];
    for (int k = 0; k < 4; ++k) {
      const double t = t0 + step * (k == 3 ? (trial % 3) - 0.5 : k);  // d between or beside
      x[k] = centreX + radius * std::cos(t);
      y[k] = centreY + radius * std::sin(t);
      if (trial % 5 == 0) x[k] += jitter(rng) * 1e-15 * radius;
    }
    const int fast = exact::incircleFast(x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3]);
    ++total;
    if (fast == 2) continue;
    ++decided;
    ASSERT_EQ(fast, cgalSign(x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3])) << "trial " << trial;
  }
  // Nearby points have exact differences, so the fast path should decide nearly all.
  EXPECT_GT(decided, total * 9 / 10);
}

TEST(ExactIncircle, AgreesWithCgalOnFarApartNearlyCocircularPoints) {
  // Points far apart on one circle (as around the interior of a sampled curve): the
  // coordinate differences are rounded, so the tail-correcting stages decide.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), unit(-1, 1);
  int decided = 0;
  const int total = 200000;
  for (int trial = 0; trial < total; ++trial) {
    const double cx = unit(rng) * 3, cy = unit(rng) * 3, r = 0.5 + unit(rng) * 0.4;
    double v[8];
    for (int k = 0; k < 4; ++k) {
      const double t = angle(rng);
      v[2 * k] = cx + r * std::cos(t);
      v[2 * k + 1] = cy + r * std::sin(t);
    }
    if (trial % 2) v[6] += unit(rng) * 1e-14;  // nudge d off the circle, sometimes
    const int fast = exact::incircleFast(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    if (fast == 2) continue;
    ++decided;
    ASSERT_EQ(fast, cgalSign(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7])) << "trial " << trial;
  }
  EXPECT_GT(decided, total / 2);
}

TEST(ExactIncircle, AgreesWithCgalOnRandomAndGridPoints) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> grid(-4, 4);
  std::uniform_real_distribution<double> real(-1, 1);
  for (int trial = 0; trial < 100000; ++trial) {
    double v[8];
    for (double& c : v) c = trial % 2 ? grid(rng) * 0.25 : real(rng);
    const int fast = exact::incircleFast(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    if (fast == 2) continue;
    ASSERT_EQ(fast, cgalSign(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7])) << "trial " << trial;
  }
}

TEST(ExactIncircle, RefusesMagnitudesThatCouldUnderflow) {
  EXPECT_EQ(exact::incircleFast(0, 0, 1e-300, 0, 0, 1e-300, 1e-300, 1e-300), 2);
}

TEST(ExactExpansion, SumAndScaleAreExact) {
  // 1 + 2^-60 is not a double; as an expansion it must survive a sum and a scale.
  const double e[2] = {std::ldexp(1.0, -60), 1.0};
  const double f[1] = {-1.0};
  double h[3];
  const int n = exact::expansionSum(2, e, 1, f, h);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(h[0], std::ldexp(1.0, -60));
  double s[4];
  const int m = exact::scaleExpansion(2, e, 3.0, s);
  double total = 0;
  for (int i = 0; i < m; ++i) total += s[i];
  EXPECT_EQ(s[m - 1], 3.0);
  EXPECT_EQ(total, 3.0);  // the 3 * 2^-60 tail is a separate, smaller component
  EXPECT_EQ(s[0], 3 * std::ldexp(1.0, -60));
}

}  // namespace
}  // namespace recurve
