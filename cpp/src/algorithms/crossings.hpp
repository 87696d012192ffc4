// Where two curves cross between samples: no sample lies at the crossing, so the two
// edges that pass through it cross each other. No subgraph of the Delaunay triangulation
// has crossing edges, so the clean rule can only join the four samples around the
// crossing in the wrong pairs; this repair puts the crossing edges in.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/delaunay.hpp"

namespace recurve::crossing {

// The graph's neighbours of each vertex.
using Adjacency = std::vector<std::vector<std::uint32_t>>;

// A pass through a vertex is straight enough to be one curve when the angle there is at
// least 150 degrees (a turn of 30 at most): a curve sampled densely enough for the clean
// rule turns far less per sample.
constexpr double kStraightCos = -0.8660254037844386;  // cos(150 degrees)

// The cosine of the angle at v between the directions to p and q (-1: straight through).
inline double cosineAt(const Point& v, const Point& p, const Point& q) {
  const double ux = p.x - v.x, uy = p.y - v.y, wx = q.x - v.x, wy = q.y - v.y;
  return (ux * wx + uy * wy) / std::sqrt((ux * ux + uy * uy) * (wx * wx + wy * wy));
}

// Puts in the crossing edges where two smooth branches pass through each other between
// samples, in `nbr` (vertices in `skip` take no part), and returns how many crossings it
// made. Two shapes of the clean rule's result are repaired:
//  - One branch bent through a sample x of the other: x has degree 4, and two of its
//    neighbours p and q would run straight on into each other. The edge p-q is taken
//    instead of p-x-q where it crosses x's other pass, is one step of p's and q's branch
//    and x splits it (a shared sample at a crossing is a step from each: p-q would span
//    two, or one and a short one).
//  - One branch bent through the end x of another that stops just short of it: x has
//    degree 3, and p-x-q turns by more than 30 degrees where p-q runs straight on and
//    x splits one step as above (a junction's shared sample lies on its curve). This
//    runs after the zones below.
//  - Two bent curves that touch: edges p-q and r-s, where p-r and q-s cross each other and
//    each of the four samples runs straighter on along its new edge than along its old.
// Every new edge keeps each end's pass straight (kStraightCos). Vertices are visited in
// lexicographic order, so the result does not depend on input order.
std::size_t crossBetweenSamples(const DelaunayGraph& g, const std::vector<char>& skip,
                                Adjacency& nbr);

}  // namespace recurve::crossing
