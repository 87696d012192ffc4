// The dataset's shapes: each a set of parametric curves, drawn with its random
// parameters from a Random, and looked up by the name the class table uses.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/portable_math.hpp"
#include "recurve/types.hpp"

namespace recurve::datagen {

using CurveFunction = std::function<Point(double)>;  // t in [0, 1]

struct Curve {
  CurveFunction at;
  bool closed = false;       // closed curves have at(1) == at(0)
  std::vector<double> pins;  // parameters that must be samples (corners, crossings, ...)
  // A branch that stops a random part of a spacing short of where `at` starts or ends
  // (another curve there): a junction whose branch ends just before it.
  bool startsShort = false, endsShort = false;
};

using Shape = std::vector<Curve>;

using ShapeMaker = std::function<Shape(Random&)>;

// The shape called `name` (e.g. "star5"); throws std::logic_error for an unknown name.
const ShapeMaker& shapeNamed(const std::string& name);

// Rotates the shape by `angle` and maps it so its bounding box is centred on the origin
// with diagonal 1 (measured on a fine sampling of the curves).
Shape normalise(const Shape& shape, double angle);

}  // namespace recurve::datagen
