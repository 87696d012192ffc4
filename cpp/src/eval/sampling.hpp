// Sampling a shape into a dataset case: arc-length spacing between pinned samples,
// optional variable density, Gaussian noise and a shuffle.
#pragma once

#include "eval/portable_math.hpp"
#include "eval/shapes.hpp"
#include "recurve/dataset.hpp"

namespace recurve::datagen {

// Arc-length spacing as a fraction of the bounding-box diagonal. A circle gets about 110
// samples dense and 36 sparse. Sparse spacing is of the order of the smallest features
// (nested curves 1.7 to 2.5 spacings apart, gear teeth 3 to 4 samples long), where methods
// start to differ.
constexpr double kDenseSpacing = 1.0 / 50;
constexpr double kSparseSpacing = 1.0 / 16;
// Stray points are at least this many spacings from every curve: closer, a stray point is
// noise of that curve and may join it.
constexpr double kOutlierClearance = 4;
// Samples, adds noise and `outlierRate` times as many stray points (uniform over the
// bounding box grown by 10%, each at least kOutlierClearance spacings from every curve),
// shuffles: one finished case (its points, truth, outliers and noise; the caller names it).
// With unevenBranches, each curve gets its own spacing (0.7 to 1.3 times `spacing`) and its
// first sample after each pin a random 0.35 to 1 step on.
DatasetCase makeCase(const Shape& shape, double spacing, bool variableDensity, double noise,
                     Random& random, double outlierRate = 0, bool unevenBranches = false);

}  // namespace recurve::datagen
