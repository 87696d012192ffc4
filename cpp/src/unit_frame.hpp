// Moves points into a frame where their bounding box is centred on the origin with a
// diagonal of 1. CGAL methods that square lengths and multiply them again (transport
// costs, circumradii) then stay far from overflow and underflow whatever the input scale,
// and parameters given as fractions of the diagonal apply directly.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

struct UnitFrame {
  double cx = 0, cy = 0;
  double scale = 1;  // the bounding-box diagonal; 1 for a single point

  explicit UnitFrame(const std::vector<Point>& points) {
    if (points.empty()) return;
    double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
    for (const Point& p : points) {
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
    cx = xmin / 2 + xmax / 2;
    cy = ymin / 2 + ymax / 2;
    const double diagonal = std::hypot(xmax - xmin, ymax - ymin);
    if (diagonal > 0) scale = diagonal;
  }

  Point toUnit(const Point& p) const { return {(p.x - cx) / scale, (p.y - cy) / scale}; }
};

}  // namespace recurve
