#include "eval/portable_math.hpp"

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve::datagen {
namespace {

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

// SplitMix64 finaliser.
std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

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

std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = mixBits(seed);
  for (std::uint64_t p : parts) h = mixBits(h ^ p);
  return h;
}

}  // namespace recurve::datagen
