// Bounding boxes, and a frame for points. UnitFrame scales points by a power of two so that their
// bounding box's larger side lies in [1, 2). CGAL methods that square lengths and multiply them
// again (transport costs, circumradii) then stay far from overflow whatever the input scale;
// parameters given as fractions of the diagonal are multiplied by UnitFrame::diagonal.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// The bounding box of some points (not empty).
struct Bounds {
  double xmin, xmax, ymin, ymax;

  explicit Bounds(const std::vector<Point>& points)
      : xmin(points[0].x), xmax(xmin), ymin(points[0].y), ymax(ymin) {
    for (const Point& p : points) {
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
  }
};

// The bounding box's diagonal; 0 for no points.
inline double boundingDiagonal(const std::vector<Point>& points) {
  if (points.empty()) return 0;
  const Bounds b(points);
  const double w = b.xmax - b.xmin, h = b.ymax - b.ymin;
  return std::sqrt(w * w + h * h);
}

// A power-of-two scaling that brings the bounding box's diagonal into [1, 2), without
// translation. Exact (no bit of a significand changes), so distinct points stay distinct,
// a small feature far from the box's centre keeps all its bits (a translation to the
// centre rounded it to the box's resolution), and the native and wasm builds get the same
// coordinates (no libm call such as hypot, whose last bit differs between the two).
// `diagonal` is the box's diagonal in this frame, for parameters given as fractions of it.
struct UnitFrame {
  int exponent = 0;
  double diagonal = 1;

  explicit UnitFrame(const std::vector<Point>& points) {
    if (points.empty()) return;
    const Bounds b(points);
    const double w = b.xmax - b.xmin, h = b.ymax - b.ymin;
    const double side = std::max(w, h);
    if (!(side > 0)) return;
    exponent = -std::ilogb(side);
    const double sw = std::ldexp(w, exponent), sh = std::ldexp(h, exponent);
    diagonal = std::sqrt(sw * sw + sh * sh);
  }

  Point toUnit(const Point& p) const {
    return {std::ldexp(p.x, exponent), std::ldexp(p.y, exponent)};
  }
};

}  // namespace recurve
