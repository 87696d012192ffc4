// Portable arithmetic for the dataset generator. The standard library's sin, cos and log,
// its distributions and std::shuffle differ between libstdc++/glibc (native) and
// libc++/musl (wasm). The generator therefore uses only + - * /, sqrt and floor (exact or
// correctly rounded in IEEE arithmetic), frexp, and std::mt19937_64 (specified bit for bit
// by the standard), through the functions here.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve::datagen {

constexpr double kPi = 3.141592653589793238462643383279502884;

struct SinCos {
  double sin;
  double cos;
};

// sin and cos of x, from Taylor series after reduction by multiples of pi/2.
SinCos sinCos(double x);

// Natural logarithm of a positive finite x.
double naturalLog(double x);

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

// A per-case seed from the dataset seed and the case's position, decorrelated.
std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> parts);

}  // namespace recurve::datagen
