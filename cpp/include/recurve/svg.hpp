// The one SVG writer: the curves over their points as a picture in the points' own
// coordinates, for `recurve reconstruct --format svg` and the app's SVG export alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "recurve/metrics.hpp"
#include "recurve/types.hpp"

namespace recurve {

// What made the curves: written into the SVG's <desc> always, and drawn below the
// curves when `visible` is set.
struct SvgLegend {
  std::string algorithm;  // an id of algorithms(); its name is written beside it
  Params params;          // as given to reconstruct(); the algorithm's others show their defaults
  std::optional<Metrics> score;  // against a ground truth, when there is one
  bool visible = false;
};

// Every x and y in the file is a point's own coordinate, written to the digits that read
// back as the same double: the curves and the points sit in a group flipped by
// scale(1 -1), so that y points up as in the data. A closed polyline is a <polygon>, an
// open one a <polyline>, each point a <circle> in input order (duplicates too), so the
// points read back exactly, in order. Stroke width, dot radius and margin are fixed
// fractions of the drawing's larger side: the picture is the same at any scale, 1000
// pixels across that side. Throws InputError for a non-finite point (with its index) or
// a polyline index that names no point.
std::string curvesSvg(const std::vector<Point>& points, const std::vector<Polyline>& polylines,
                      const SvgLegend* legend = nullptr);

}  // namespace recurve
