// Bounding boxes, and a frame for points. UnitFrame moves points into a frame where their bounding
// box is centred on the origin with a diagonal of 1. CGAL methods that square lengths and multiply
// them again (transport costs, circumradii) then stay far from overflow and underflow whatever the
// input scale, and parameters given as fractions of the diagonal apply directly.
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

struct UnitFrame {
  double cx = 0, cy = 0;
  double scale = 1;  // the bounding-box diagonal; 1 for a single point

  explicit UnitFrame(const std::vector<Point>& points) {
    if (points.empty()) return;
    const Bounds b(points);
    cx = b.xmin / 2 + b.xmax / 2;
    cy = b.ymin / 2 + b.ymax / 2;
    const double diagonal = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
    if (diagonal > 0) scale = diagonal;
  }

  Point toUnit(const Point& p) const { return {(p.x - cx) / scale, (p.y - cy) / scale}; }
};

}  // namespace recurve
