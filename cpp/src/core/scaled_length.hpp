// Squared lengths that neither underflow nor overflow. A squared distance is kept as
// q * 4^e with q in [1, 8): the difference vector is scaled by a power of two (exact) so its
// larger component lies in [1, 2). Wherever the plain dx * dx + dy * dy stays normal, q * 4^e
// equals it bit for bit, so comparisons give the same answers as before at ordinary scales,
// and they stay right for features 1e-200 across beside a unit circle, where the plain
// squares flush to zero and every length looks equal.
#pragma once

#include <algorithm>
#include <cmath>

#include "recurve/types.hpp"

namespace recurve {

struct ScaledSquare {
  double q = 0;  // 0 only for coincident points
  int e = 0;
};

inline ScaledSquare scaledSquaredDistance(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  const double m = std::max(std::fabs(dx), std::fabs(dy));
  if (m == 0) return {};
  const int e = std::ilogb(m);
  const double sx = std::ldexp(dx, -e), sy = std::ldexp(dy, -e);
  return {sx * sx + sy * sy, e};
}

// -1, 0 or 1 as a < b, a == b, a > b (exactly, as real numbers).
inline int compare(const ScaledSquare& a, const ScaledSquare& b) {
  if (a.q == 0 || b.q == 0) return (a.q > 0) - (b.q > 0);
  // Shift the one with the larger exponent up to the other's: exact unless it overflows,
  // and then it is the larger anyway.
  const double x = a.e >= b.e ? std::ldexp(a.q, 2 * (a.e - b.e)) : a.q;
  const double y = b.e > a.e ? std::ldexp(b.q, 2 * (b.e - a.e)) : b.q;
  return (x > y) - (x < y);
}

// The length itself, rounded as std::sqrt of the plain square would be where that is
// normal (it may flush towards zero only below about 1e-308).
inline double length(const ScaledSquare& s) { return std::ldexp(std::sqrt(s.q), s.e); }

// Whether sqrt(b) >= factor * sqrt(a), computed as the plain
// std::sqrt(b) >= factor * std::sqrt(a) would be at a scale where nothing underflows.
inline bool lengthAtLeast(const ScaledSquare& b, double factor, const ScaledSquare& a) {
  if (a.q == 0) return true;
  return std::ldexp(std::sqrt(b.q), b.e - a.e) >= factor * std::sqrt(a.q);
}

// The sign of the dot product (u - v).(w - v), each vector scaled by its own power of two
// first so that the products cannot underflow (the sign is that of the plain formula
// wherever that one's products stay normal).
inline double dotSign(const Point& v, const Point& u, const Point& w) {
  auto scaled = [&](const Point& p, double& x, double& y) {
    x = p.x - v.x, y = p.y - v.y;
    const double m = std::max(std::fabs(x), std::fabs(y));
    if (m == 0) return;
    const int e = std::ilogb(m);
    x = std::ldexp(x, -e), y = std::ldexp(y, -e);
  };
  double ux, uy, wx, wy;
  scaled(u, ux, uy);
  scaled(w, wx, wy);
  const double d = ux * wx + uy * wy;
  return (d > 0) - (d < 0);
}

}  // namespace recurve
