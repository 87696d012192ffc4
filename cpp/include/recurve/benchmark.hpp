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

// Benchmark inputs by name, shuffled: "curve" (benchmarkCurve), "curve-outliers" (the
// curve and n / 20 stray points over its box, far from it), "collinear" (n points
// (i, i), exactly on one line) or "grid" (the largest square integer grid of at most n
// points, full of exact ties and co-circular quadruples). Throws Error for another name.
std::vector<Point> benchmarkPoints(const std::string& shape, std::size_t n, unsigned seed = 1);

struct BenchTiming {
  double delaunayMilliseconds = 0;     // CGAL Delaunay_triangulation_2 insertion alone (cost floor)
  double reconstructMilliseconds = 0;  // the full reconstruct() call
  std::size_t edges = 0;
};

// Best of `repeats` runs of each measurement.
BenchTiming benchmarkAlgorithm(const std::vector<Point>& points, const Options& options,
                               int repeats);

// The distribution of one kind of edit's time, in milliseconds.
struct EditTimes {
  double median = 0;
  double p99 = 0;
  double max = 0;
  std::size_t samples = 0;
};

struct EditTiming {
  std::size_t points = 0;
  bool incremental = false;            // the algorithm is local in a Session
  double loadMilliseconds = 0;         // inserting all points into a new Session at once
  double reconstructMilliseconds = 0;  // from-scratch reconstruct() on the same points (best run)
  double spacing = 0;                  // median edge length of that reconstruction
  // Each sample is one Session call plus the changes() call that fetches its effect.
  EditTimes move;    // a random point moved by up to 0.3 spacing (a drag step)
  EditTimes insert;  // one new point within 0.3 spacing of a random point
  EditTimes remove;  // removing that point again
};

// Loads `points` into a Session with `options`, then times `edits` rounds of move, insert
// and remove. The from-scratch time is the best of `repeats` reconstruct() calls.
EditTiming benchmarkEdits(const std::vector<Point>& points, const Options& options, int edits,
                          int repeats, unsigned seed = 1);

}  // namespace recurve
