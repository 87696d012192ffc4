// The Delaunay triangulation's edges over caller indices, for showing the triangulation
// that every algorithm starts from.
#pragma once

#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// Sorted, unique edges (first < second) of the Delaunay triangulation of `points`.
// Exact duplicates are represented by their first occurrence; collinear input gives the
// path through the points. Throws InputError for bad points, like reconstruct().
std::vector<Edge> delaunayEdges(const std::vector<Point>& points);

}  // namespace recurve
