#include "core/exact_incircle.hpp"

#include <cmath>

namespace recurve::exact {
namespace {

// Error-free transformations (Dekker, Knuth): each returns a rounded result x and the
// exact rounding error y, so that x + y equals the exact value. Valid under
// round-to-nearest without overflow or underflow, which WebAssembly and x86-64 give.
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  y = (a - aVirtual) + (b - bVirtual);
}

// Requires |a| >= |b| (or a == 0).
inline void fastTwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

inline void twoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bVirtual = a - x;
  const double aVirtual = x + bVirtual;
  y = (a - aVirtual) + (bVirtual - b);
}

// Splits a into high and low halves of 26 bits each (Dekker), no fused multiply-add
// needed: wasm has none and emulates std::fma slowly.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  hi = c - (c - a);
  lo = a - hi;
}

inline void twoProductPresplit(double a, double b, double bHi, double bLo, double& x, double& y) {
  x = a * b;
  double aHi, aLo;
  split(a, aHi, aLo);
  const double err1 = x - aHi * bHi;
  const double err2 = err1 - aLo * bHi;
  const double err3 = err2 - aHi * bLo;
  y = aLo * bLo - err3;
}

inline void twoProduct(double a, double b, double& x, double& y) {
  double bHi, bLo;
  split(b, bHi, bLo);
  twoProductPresplit(a, b, bHi, bLo, x, y);
}

// x*y - z*w exactly, as an expansion of up to 4 terms.
int crossTerm(double x, double y, double z, double w, double* h) {
  double p[2], q[2];
  twoProduct(x, y, p[1], p[0]);
  twoProduct(z, w, q[1], q[0]);
  q[0] = -q[0];
  q[1] = -q[1];
  return expansionSum(2, p, 2, q, h);
}

// x^2 + y^2 exactly, as an expansion of up to 4 terms.
int liftTerm(double x, double y, double* h) {
  double p[2], q[2];
  twoProduct(x, x, p[1], p[0]);
  twoProduct(y, y, q[1], q[0]);
  return expansionSum(2, p, 2, q, h);
}

// lift * cross, each up to 4 terms, into h (<= 32).
int liftTimesCross(const double* lift, int liftLen, const double* cross, int crossLen, double* h) {
  double partial[8], acc[32], next[32];
  int accLen = 0;
  for (int k = 0; k < liftLen; ++k) {
    const int plen = scaleExpansion(crossLen, cross, lift[k], partial);
    const int n = expansionSum(accLen, acc, plen, partial, next);
    for (int i = 0; i < n; ++i) acc[i] = next[i];
    accLen = n;
  }
  for (int i = 0; i < accLen; ++i) h[i] = acc[i];
  return accLen;
}

// Differences of nearby doubles are exact, but also every product term must stay far
// from underflow and overflow for the error-free transformations to hold.
inline bool safeMagnitude(double v) {
  const double m = std::fabs(v);
  return m == 0 || (m > 1e-50 && m < 1e50);
}

}  // namespace

int expansionSum(int elen, const double* e, int flen, const double* f, double* h) {
  // Merge by increasing magnitude, then accumulate with error-free sums, dropping zeros.
  int ei = 0, fi = 0, hlen = 0;
  auto takeE = [&]() { return fi >= flen || (ei < elen && (std::fabs(e[ei]) < std::fabs(f[fi]))); };
  if (elen + flen == 0) return 0;
  double q = takeE() ? e[ei++] : f[fi++];
  while (ei < elen || fi < flen) {
    const double next = takeE() ? e[ei++] : f[fi++];
    double sum, err;
    twoSum(q, next, sum, err);
    if (err != 0) h[hlen++] = err;
    q = sum;
  }
  if (q != 0 || hlen == 0) h[hlen++] = q;
  return hlen;
}

int scaleExpansion(int elen, const double* e, double b, double* h) {
  if (elen == 0) return 0;
  double bHi, bLo;
  split(b, bHi, bLo);
  int hlen = 0;
  double q, low;
  twoProductPresplit(e[0], b, bHi, bLo, q, low);
  if (low != 0) h[hlen++] = low;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, sum, err;
    twoProductPresplit(e[i], b, bHi, bLo, p1, p0);
    twoSum(q, p0, sum, err);
    if (err != 0) h[hlen++] = err;
    fastTwoSum(p1, sum, q, err);
    if (err != 0) h[hlen++] = err;
  }
  if (q != 0 || hlen == 0) h[hlen++] = q;
  return hlen;
}

int incircleFast(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                 double dy) {
  // Shewchuk's adaptive scheme, stages B and "tails are zero": the determinant of the
  // rounded coordinate differences is computed exactly; it decides when it clears the
  // bound for the rounding of the differences, or when the differences were exact.
  double diff[6], tails[6];
  bool exactDifferences = true;
  const double pairs[6][2] = {{ax, dx}, {ay, dy}, {bx, dx}, {by, dy}, {cx, dx}, {cy, dy}};
  for (int i = 0; i < 6; ++i) {
    twoDiff(pairs[i][0], pairs[i][1], diff[i], tails[i]);
    if (tails[i] != 0) exactDifferences = false;
    if (!safeMagnitude(diff[i])) return 2;
  }
  const double adx = diff[0], ady = diff[1], bdx = diff[2], bdy = diff[3], cdx = diff[4],
               cdy = diff[5];
  double lift[4], cross[4], term[3][32];
  int termLen[3];
  int liftLen = liftTerm(adx, ady, lift);
  int crossLen = crossTerm(bdx, cdy, cdx, bdy, cross);
  termLen[0] = liftTimesCross(lift, liftLen, cross, crossLen, term[0]);
  liftLen = liftTerm(bdx, bdy, lift);
  crossLen = crossTerm(cdx, ady, adx, cdy, cross);
  termLen[1] = liftTimesCross(lift, liftLen, cross, crossLen, term[1]);
  liftLen = liftTerm(cdx, cdy, lift);
  crossLen = crossTerm(adx, bdy, bdx, ady, cross);
  termLen[2] = liftTimesCross(lift, liftLen, cross, crossLen, term[2]);
  double ab[64], det[96];
  const int abLen = expansionSum(termLen[0], term[0], termLen[1], term[1], ab);
  const int detLen = expansionSum(abLen, ab, termLen[2], term[2], det);
  const double top = det[detLen - 1];
  const int sign = top > 0 ? 1 : top < 0 ? -1 : 0;
  if (exactDifferences) return sign;

  double estimate = 0;
  for (int i = 0; i < detLen; ++i) estimate += det[i];
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy,
               clift = cdx * cdx + cdy * cdy;
  const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * alift +
                           (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * blift +
                           (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * clift;
  constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
  const double bound = (4 + 48 * kEps) * kEps * permanent;
  if (estimate >= bound || -estimate >= bound) return estimate > 0 ? 1 : -1;

  // Stage C: add the first-order effect of the difference tails; what remains is of
  // order eps^2 times the permanent.
  const double adxt = tails[0], adyt = tails[1], bdxt = tails[2], bdyt = tails[3], cdxt = tails[4],
               cdyt = tails[5];
  estimate += (alift * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
               2 * (adx * adxt + ady * adyt) * (bdx * cdy - bdy * cdx)) +
              (blift * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
               2 * (bdx * bdxt + bdy * bdyt) * (cdx * ady - cdy * adx)) +
              (clift * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
               2 * (cdx * cdxt + cdy * cdyt) * (adx * bdy - ady * bdx));
  const double boundC =
      (44 + 576 * kEps) * kEps * kEps * permanent + (3 + 8 * kEps) * kEps * std::fabs(estimate);
  if (estimate >= boundC || -estimate >= boundC) return estimate > 0 ? 1 : -1;
  return 2;
}

}  // namespace recurve::exact
