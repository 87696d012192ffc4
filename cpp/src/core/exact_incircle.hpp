// An exact in-circle predicate for the Delaunay triangulation that avoids CGAL's slowest
// path in WebAssembly. Points sampled densely along a curve are nearly co-circular all
// the time, so about one in-circle test per point defeats CGAL's floating-point filters
// and falls back to exact arithmetic. Natively CGAL uses GMP there; in wasm there is no
// GMP and its MP_Float fallback tripled the triangulation time. Here the usual case of a
// filter failure (nearby points, so coordinate differences are exact by Sterbenz'
// lemma) is decided with floating-point expansion arithmetic on the stack, and only the
// rare remainder goes to CGAL's own exact predicate.
#pragma once

namespace recurve::exact {

// Sign of the in-circle determinant of a, b, c (counter-clockwise) and d: +1 when d is
// inside their circle, -1 outside, 0 on it. Returns 2 when it cannot decide exactly
// (too close to degenerate for the rounded coordinate differences, or magnitudes that could
// underflow or overflow), leaving the case to a slower exact method.
int incircleFast(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                 double dy);

// Floating-point expansion primitives, exposed for tests. An expansion is a sum of
// non-overlapping doubles stored by increasing magnitude, with zeros eliminated.
// h must hold elen + flen (sum) or 2 * elen (scale) doubles. Return the length of h.
int expansionSum(int elen, const double* e, int flen, const double* f, double* h);
int scaleExpansion(int elen, const double* e, double b, double* h);

}  // namespace recurve::exact
