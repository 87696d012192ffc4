// Ordering noisy samples: how to tell that a reconstruction broke up because of noise,
// and a coarse proxy of the curve to order such samples along instead.
//
// The proxy: the samples are grouped into clusters of radius r, the cluster centroids
// (which average the noise out) are reconstructed with the SIG rules, and every sample
// is placed at its projection onto that coarse curve. Consecutive samples along it are
// joined, so the result still passes through every original sample, and each sample
// has degree 2 on a closed curve (1 at the ends of an open one). The radius grows from
// the sample spacing until the coarse curve itself is clean.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/delaunay.hpp"

namespace recurve::noisy {

// For every leaf (degree 1) of `edges`: the share of consecutive turns along the first
// samples of its chain that bend visibly in opposite directions. A clean curve turns one
// way between inflections, and a corner is a single turn, so this stays near 0; noise
// makes the chain zigzag, about every other turn. Isolated samples and chains of fewer
// than four samples give infinity: clean samples of a curve do not fall into such short
// pieces. Other vertices give 0. By vertex id of g.
std::vector<double> zigzagAtLeaves(const DelaunayGraph& g, const std::vector<Edge>& edges);

// Above this share a leaf ends a chain that noise broke, not a curve end.
constexpr double kZigzag = 0.3;

struct CoarseCurve {
  double radius = 0;             // of the clusters
  std::vector<Point> centroids;  // the proxy's vertices
  std::vector<Edge> curve;       // the proxy: edges between centroids
  std::vector<Edge> edges;       // the samples joined in order along it, over g's vertex ids
};

// The samples of g ordered along the coarse curve of clusters of the given radius, or
// nothing when that coarse curve is not clean at this radius (a vertex of degree other
// than 1 or 2, a zigzagging end, or a loop of fewer than six clusters, which is smaller
// than the noise it should average out).
std::optional<CoarseCurve> orderAlongCoarseCurve(const DelaunayGraph& g, double radius);

// The smallest radius, from 1.5 times the median nearest-neighbour distance up by factors
// of 1.5 to 64 times, whose coarse curve is clean; nothing when none is.
std::optional<CoarseCurve> orderNoisySamples(const DelaunayGraph& g);

}  // namespace recurve::noisy
