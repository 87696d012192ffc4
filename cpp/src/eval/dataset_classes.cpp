// The ground-truth dataset's feature classes: which shapes each class samples, at what
// density and noise, and the generator that walks the table. Every shape is a set of
// parametric curves (shapes.cpp); each curve is sampled at (possibly varying) arc-length
// spacing with its corners, ends and crossings as samples, and the truth joins
// consecutive samples (sampling.cpp).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "eval/portable_math.hpp"
#include "eval/sampling.hpp"
#include "eval/shapes.hpp"
#include "recurve/dataset.hpp"

// Bit-identical results in the native and wasm builds also need the compiler not to fuse
// multiply-adds (GCC only does so with FMA enabled by -march, which the build never sets).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace recurve {
namespace {

using namespace datagen;

struct SamplingSpec {
  std::string name;  // "dense" or "sparse"
  double spacing;
};

struct NoiseLevel {
  std::string name;  // used in case names
  double sigma;
};

struct ClassDefinition {
  std::string name;
  std::vector<std::string> shapes;  // names for shapeNamed
  bool variableDensity = false;
  std::vector<NoiseLevel> noise{{"", 0}};
  // Stray points as a share of the curve samples, drawn per case from [min, max].
  double minOutliers = 0, maxOutliers = 0;
  // Sampled densely only: four sparse spacings are a quarter of the diagonal, which leaves
  // most shapes no room for a stray point.
  bool denseOnly = false;
  // How the curves are drawn beyond their shape (ends that stop short, see Curve, always):
  //  - pinned: crossings, junctions and corners are samples, the spacing the class's;
  //  - betweenSamples: the shapes' pinned parameters (their crossings) are not samples,
  //    and each open curve starts a random part of a spacing in, so that no sample lies at
  //    a crossing by construction;
  //  - unevenBranches: pinned, but each curve at its own spacing (0.7 to 1.3 times the
  //    class's) and with its first sample after each pin a random 0.35 to 1 step on, so
  //    that a shared sample's neighbours are neither symmetric nor a spacing away.
  enum class Drawing { pinned, betweenSamples, unevenBranches } drawing = Drawing::pinned;
};

const std::vector<ClassDefinition>& classDefinitions() {
  static const std::vector<ClassDefinition> classes{
      {"smooth",
       {"circle", "ellipse", "blob3", "blob5", "superellipse", "limacon", "peanut", "fourier",
        "gear"}},
      {"open",
       {"segment", "arc", "big-arc", "sine", "spiral", "parabola", "s-curve", "hook", "bell"}},
      {"components",
       {"annulus", "rings", "pair", "trio", "circle-line", "smiley", "lines", "arc-in-ellipse",
        "blob-and-wave"}},
      {"corners",
       {"triangle", "square", "hexagon", "star5", "star7", "l-shape", "rectangle", "arrow",
        "zigzag"}},
      {"crossings",
       {"figure-eight", "x-cross", "t-junction", "theta", "y-junction", "limacon-loop",
        "two-circles", "hash", "pentagram"}},
      {"density",
       {"circle", "ellipse", "blob5", "limacon", "superellipse", "peanut", "spiral", "sine", "arc"},
       true},
      {"noise",
       {"circle", "ellipse", "blob3", "peanut", "fourier", "arc", "sine", "annulus"},
       false,
       {{"low", 0.003}, {"mid", 0.01}, {"high", 0.03}}},
      // Shapes of the other classes: closed, open, several curves, corners, a junction.
      {"outliers",
       {"blob5", "ellipse", "peanut", "sine", "hook", "spiral", "rings", "circle-line", "smiley",
        "star5", "l-shape", "t-junction"},
       false,
       {{"", 0}, {"low", 0.003}},
       0.01,
       0.10,
       true},
      // Crossings drawn with no sample at the crossing: the true edges there cross. (Last, so
      // that adding it left the other classes' random draws as they were.)
      {"crossings-between",
       {"figure-eight", "x-cross", "shallow-x", "limacon-loop", "two-circles", "hash", "hatch",
        "crossing-waves"},
       false,
       {{"", 0}},
       0,
       0,
       false,
       ClassDefinition::Drawing::betweenSamples},
      // The crossings class's shared-sample crossings and junctions, each curve sampled at
      // its own spacing and phase.
      {"crossings-uneven",
       {"figure-eight", "x-cross", "t-junction", "theta", "y-junction", "limacon-loop",
        "two-circles", "hash", "pentagram"},
       false,
       {{"", 0}},
       0,
       0,
       false,
       ClassDefinition::Drawing::unevenBranches},
      // T, Y and theta junctions whose branch stops a part of a spacing short of the curve
      // it meets: an open end beside a curve, not a junction.
      {"junctions-short", {"t-short", "y-short", "theta-short"}},
      // Crossings and junctions with noise: shared samples, then between samples.
      {"crossings-noisy",
       {"figure-eight", "x-cross", "t-junction", "theta", "y-junction", "two-circles", "hash"},
       false,
       {{"low", 0.003}, {"mid", 0.01}}},
      {"crossings-between-noisy",
       {"figure-eight", "x-cross", "two-circles", "hash", "hatch", "crossing-waves"},
       false,
       {{"low", 0.003}, {"mid", 0.01}},
       0,
       0,
       false,
       ClassDefinition::Drawing::betweenSamples},
  };
  return classes;
}

}  // namespace

const std::vector<std::string>& datasetClasses() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ClassDefinition& c : classDefinitions()) out.push_back(c.name);
    return out;
  }();
  return names;
}

// The open curve with its start and/or end moved in by a random 0.1 to 0.9 spacings each
// (one draw per end moved, start first); its length is measured on 1024 chords.
Curve trimmed(const Curve& curve, bool start, bool end, double spacing, Random& random) {
  double length = 0;
  Point last = curve.at(0);
  for (int j = 1; j <= 1024; ++j) {
    const Point p = curve.at(j / 1024.0);
    length += std::sqrt((p.x - last.x) * (p.x - last.x) + (p.y - last.y) * (p.y - last.y));
    last = p;
  }
  const double from = start ? random.uniform(0.1, 0.9) * spacing / length : 0;
  const double to = end ? 1 - random.uniform(0.1, 0.9) * spacing / length : 1;
  Curve out = curve;
  out.at = [at = curve.at, from, to](double t) { return at(from + (to - from) * t); };
  // A pin keeps its place on the curve.
  for (double& pin : out.pins) pin = (pin - from) / (to - from);
  out.startsShort = out.endsShort = false;
  return out;
}

// The shape with no pinned samples, each open curve started a part of a spacing in.
Shape unpinned(const Shape& shape, double spacing, Random& random) {
  Shape out;
  for (const Curve& curve : shape) {
    Curve c{curve.at, curve.closed, {}};
    out.push_back(curve.closed ? std::move(c) : trimmed(c, true, false, spacing, random));
  }
  return out;
}

// The shape with the branches that stop short of another curve moved in (see Curve).
Shape withShortEnds(const Shape& shape, double spacing, Random& random) {
  Shape out;
  for (const Curve& curve : shape)
    out.push_back(curve.startsShort || curve.endsShort
                      ? trimmed(curve, curve.startsShort, curve.endsShort, spacing, random)
                      : curve);
  return out;
}

std::vector<DatasetCase> generateDataset(std::uint64_t seed) {
  const std::vector<SamplingSpec> samplings{{"dense", kDenseSpacing}, {"sparse", kSparseSpacing}};
  std::vector<DatasetCase> cases;
  const auto& classes = classDefinitions();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const ClassDefinition& definition = classes[c];
    for (std::size_t s = 0; s < definition.shapes.size(); ++s) {
      // One geometry per shape (parameters and rotation), shared by its samplings.
      Random shapeRandom(deriveSeed(seed, {c, s}));
      const Shape raw = shapeNamed(definition.shapes[s])(shapeRandom);
      const Shape shape = normalise(raw, 2 * kPi * shapeRandom.uniform());
      for (std::size_t d = 0; d < (definition.denseOnly ? 1 : samplings.size()); ++d) {
        for (std::size_t k = 0; k < definition.noise.size(); ++k) {
          Random random(deriveSeed(seed, {c, s, d + 1, k + 1}));
          const double rate = definition.maxOutliers > 0
                                  ? random.uniform(definition.minOutliers, definition.maxOutliers)
                                  : 0.0;
          using Drawing = ClassDefinition::Drawing;
          const Shape drawn = definition.drawing == Drawing::betweenSamples
                                  ? unpinned(shape, samplings[d].spacing, random)
                                  : withShortEnds(shape, samplings[d].spacing, random);
          DatasetCase item = makeCase(drawn, samplings[d].spacing, definition.variableDensity,
                                      definition.noise[k].sigma, random, rate,
                                      definition.drawing == Drawing::unevenBranches);
          item.featureClass = definition.name;
          item.shape = definition.shapes[s];
          item.sampling = samplings[d].name;
          item.name = definition.name + "-" +
                      (definition.noise[k].name.empty() ? "" : definition.noise[k].name + "-") +
                      item.shape + "-" + item.sampling;
          cases.push_back(std::move(item));
        }
      }
    }
  }
  return cases;
}

}  // namespace recurve
