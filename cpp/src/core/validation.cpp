#include "core/validation.hpp"

#include <cmath>
#include <string>

namespace recurve {

void validatePoints(const std::vector<Point>& points) {
  if (points.size() > kMaxPoints) {
    throw InputError("too many points: " + std::to_string(points.size()) + " (the limit is " +
                     std::to_string(kMaxPoints) + ")");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InputError("point " + std::to_string(i) + " has a non-finite coordinate", i);
    }
    if (std::fabs(p.x) > kMaxAbsCoordinate || std::fabs(p.y) > kMaxAbsCoordinate) {
      throw InputError("point " + std::to_string(i) + " has a coordinate beyond ±1e150", i);
    }
  }
}

}  // namespace recurve
