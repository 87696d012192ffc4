// Input rules shared by every entry point.
#pragma once

#include <cstddef>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// Coordinates beyond this magnitude would overflow squared distances.
constexpr double kMaxAbsCoordinate = 1e150;
// Sized so the wasm heap of one call stays well under 1.5 GB (about 300 bytes per point
// for the triangulation and the derived graph).
constexpr std::size_t kMaxPoints = 4'000'000;

// Throws InputError naming the first non-finite or out-of-range coordinate, or a point
// count over kMaxPoints.
void validatePoints(const std::vector<Point>& points);

}  // namespace recurve
