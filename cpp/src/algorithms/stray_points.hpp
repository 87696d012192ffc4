// Stray points: samples that no curve at the local spacing passes through (a misclick, a
// scanner's speck). auto leaves them out before any rule looks for curves, so that they
// are not threaded into the curve as detours.
#pragma once

#include <cstdint>
#include <vector>

#include "core/delaunay.hpp"

namespace recurve::stray {

// Delaunay neighbours can be consecutive samples of one curve only when the edge between
// them is at most this many times the smaller of their local spacings. Along a curve
// sampled finely enough for any Delaunay method (epsilon < 1/2), the spacing changes by
// less than (1 + epsilon) / (1 - epsilon) = 3 from one sample to the next; a stray point
// at least four spacings from every curve is further than that from all of them.
constexpr double kSpacingJump = 3.0;

// A piece of fewer samples than this, joined to nothing else at the local spacing, is
// stray. With three samples a piece has at most one interior sample, so nothing shows it
// follows a curve rather than lying there by chance; a short curve of four or more keeps
// its edges.
constexpr std::uint32_t kMinCurveSamples = 4;

// The stray vertices of g, sorted; empty when there are none or when nothing else is a
// curve to stray from (no piece has kMinCurveSamples). A vertex's local spacing is its
// second shortest Delaunay edge (its shortest alone is small for both of two samples that
// noise pushed together). Pieces are the components of the edges that are among both
// ends' two shortest (consecutive samples of a curve are; points scattered at random
// seldom are). A piece of fewer than kMinCurveSamples is stray unless reached: a sample b
// of a larger piece, or of a small piece reached before, lies within kSpacingJump of b's
// spacing (or of its piece's median, if smaller). Depends on the point set only, not on
// its order, frame or scale.
std::vector<std::uint32_t> strayVertices(const DelaunayGraph& g);

}  // namespace recurve::stray
