#pragma once

#include <cstddef>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// Splits an edge set over `vertexCount` vertices into maximal chains through degree-2
// vertices. A chain that returns to its start is closed; vertices of degree != 2 end
// chains. Every edge lands in exactly one polyline. Deterministic for a given edge set.
std::vector<Polyline> extractPolylines(std::size_t vertexCount, const std::vector<Edge>& edges);

}  // namespace recurve
