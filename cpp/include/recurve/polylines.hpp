#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// Splits an edge set over `vertexCount` vertices into maximal chains through degree-2
// vertices. A chain that returns to its start is closed; vertices of degree != 2 end
// chains. Every edge lands in exactly one polyline. Deterministic for a given edge set.
//
// For a sorted, duplicate-free edge list (as Result::edges) the order is canonical: first
// the chains with an end at a vertex of degree != 2, by their smallest end (the end vertex,
// then its neighbour along the chain) and starting there; a closed chain through one such
// vertex starts there towards its smaller neighbour. Then the cycles through degree-2
// vertices only, by smallest vertex, starting there towards its smaller neighbour.
std::vector<Polyline> extractPolylines(std::size_t vertexCount, const std::vector<Edge>& edges);

// The same polylines as extractPolylines over the relabelled, sorted and deduplicated
// edges {label[a], label[b]}, in that canonical order, with indices given as labels.
// `label` must be injective. The chains are walked over the vertex ids, so when the ids
// are numbered spatially (and the labels are not) the walk stays in cache. Edges with
// a == b are ignored.
std::vector<Polyline> extractPolylines(std::size_t vertexCount, const std::vector<Edge>& edges,
                                       const std::vector<std::uint32_t>& label);

}  // namespace recurve
