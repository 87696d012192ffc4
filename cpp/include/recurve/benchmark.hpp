// Timing helpers shared by the native CLI and the wasm module, so both measure the same
// work the same way.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// n points sampled along a smooth closed five-lobed curve, in shuffled order.
std::vector<Point> benchmarkCurve(std::size_t n, unsigned seed = 1);

struct BenchTiming {
  double delaunayMilliseconds = 0;     // CGAL Delaunay_triangulation_2 insertion alone (cost floor)
  double reconstructMilliseconds = 0;  // the full reconstruct() call
  std::size_t edges = 0;
};

// Best of `repeats` runs of each measurement.
BenchTiming benchmarkAlgorithm(const std::vector<Point>& points, const Options& options,
                               int repeats);

}  // namespace recurve
