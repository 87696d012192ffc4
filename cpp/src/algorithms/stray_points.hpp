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

// What a stray point is: one at least this many local spacings from every curve. Closer,
// it may be noise about a curve, or a curve whose spacing jumps (a noisy scan's clumps);
// so a chain of mutual nearest neighbours is cut only where an edge is this many times
// the edge beside it.
constexpr double kStrayDistance = 4.0;

// A piece of fewer samples than this is no curve of its own. With three it has at most one
// inner sample, so nothing shows it follows a curve rather than lying there by chance; a
// short curve of four or more keeps its edges.
constexpr std::uint32_t kMinCurveSamples = 4;

// At a sample of a smooth curve sampled finely enough (epsilon < 1/2), the two chords to
// its neighbours turn by at most 2 arcsin(epsilon) = 60 degrees: a spacing h is at most
// 2 epsilon lfs, and the local feature size is at most the radius of curvature r, so each
// chord subtends at most 2 arcsin(h / 2r). Points that chain up by chance zigzag.
constexpr double kMaxTurnDegrees = 60.0;

// The stray vertices of g, sorted; empty when there are none or when nothing is a curve
// to stray from. A vertex's local spacing is its second shortest Delaunay edge (its
// shortest alone is small for both of two samples that noise pushed together). Chains
// are the edges that are among both ends' two shortest (consecutive samples of a curve
// are; points scattered at random seldom are), less any chain edge more than
// kStrayDistance times as long as a chain edge beside it; pieces are their components. A
// piece is a curve when it has kMinCurveSamples samples and turns by at most
// kMaxTurnDegrees at most of its inner samples. When fewer than half of all samples are
// on curves, nothing is stray (noise as large as the spacing hides what a stray point
// is). Every other piece is stray unless reached:
// a sample b of a curve, or of a piece reached before, lies within kSpacingJump of b's
// spacing (or of its piece's median, if smaller). Depends on the point set only, not on
// its order, frame or scale. `wholeDrawing`, when given, is set to whether the answer was
// decided by the count over all samples (fewer than half on curves).
std::vector<std::uint32_t> strayVertices(const DelaunayGraph& g, bool* wholeDrawing = nullptr);

}  // namespace recurve::stray
