// Alpha shape: the boundary of CGAL's regularized Alpha_shape_2, the union of Delaunay
// triangles whose circumradius is at most the alpha radius, isolated edges and points
// removed. Without an alpha the smallest one giving a single solid component that covers
// every sample is used (CGAL's find_optimal_alpha(1)).
#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <utility>

#include "algorithms/algorithm.hpp"
#include "core/unit_frame.hpp"

namespace recurve {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Epick whose squared circumradii (the alpha values) are computed from the points in
// lexicographic order. CGAL passes a face's vertices in their storage rotation, which
// follows the insertion history (and its spatial sort, whose std::nth_element differs
// between libstdc++ and libc++); on nearly collinear samples the circumradius is
// ill-conditioned, so another rotation rounded it differently and the shape differed
// with the input order and between the native and wasm builds. Comparing alphas exactly
// (ExactAlphaComparisonTag) would mend it too, at 38 KB of the gzipped wasm.
struct AlphaTraits : Kernel {
  struct Compute_squared_radius_2 {
    using result_type = Kernel::FT;
    Kernel::FT operator()(Kernel::Point_2 p, Kernel::Point_2 q, Kernel::Point_2 r) const {
      if (r < q) std::swap(q, r);
      if (q < p) std::swap(p, q);
      if (r < q) std::swap(q, r);
      return Kernel().compute_squared_radius_2_object()(p, q, r);
    }
    Kernel::FT operator()(Kernel::Point_2 p, Kernel::Point_2 q) const {
      if (q < p) std::swap(p, q);
      return Kernel().compute_squared_radius_2_object()(p, q);
    }
    Kernel::FT operator()(const Kernel::Point_2& p) const {
      return Kernel().compute_squared_radius_2_object()(p);
    }
  };
  Compute_squared_radius_2 compute_squared_radius_2_object() const { return {}; }
};

using VertexBase = CGAL::Alpha_shape_vertex_base_2<
    AlphaTraits, CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, AlphaTraits>>;
using FaceBase = CGAL::Alpha_shape_face_base_2<AlphaTraits>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<AlphaTraits, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Triangulation>;

AlgorithmOutput runAlphaShape(const DelaunayGraph& g, const Params& params, StageRecorder*) {
  AlgorithmOutput out;
  if (g.dimension < 2) {
    if (g.vertexCount() > 1) {
      out.warnings.push_back("input is collinear: the alpha shape has no area, so no boundary");
    }
    return out;
  }
  // In the unit frame (an exact power-of-two scaling) circumradii are well inside double
  // range at any input scale; the alpha radius, a fraction of the diagonal, is scaled by
  // the frame's diagonal.
  const UnitFrame frame(g.points);
  std::vector<std::pair<AlphaTraits::Point_2, std::uint32_t>> samples;
  samples.reserve(g.vertexCount());
  // In lexicographic order: among co-circular points the triangulation CGAL builds depends
  // on the insertion order, and with it the alpha shape, so the points go in an order that
  // depends on the point set alone.
  for (const std::uint32_t v : verticesByPosition(g)) {
    const Point p = frame.toUnit(g.points[v]);
    samples.emplace_back(AlphaTraits::Point_2(p.x, p.y), v);
  }
  try {
    Triangulation dt(samples.begin(), samples.end());
    AlphaShape shape(dt, 0, AlphaShape::REGULARIZED);
    if (hasParam(params, "alpha")) {
      // CGAL's alpha is a squared radius.
      const double radius = params.at("alpha") * frame.diagonal;
      shape.set_alpha(radius * radius);
    } else {
      // CGAL 5.5's find_optimal_alpha steps past the end of the spectrum when the
      // "solid" alpha lies beyond it (seen on near-degenerate triangles, found by
      // fuzzing under UBSan); then the largest alpha, the whole triangulation, is the answer.
      if (shape.alpha_begin() == shape.alpha_end()) {
        // Nearly degenerate input (e.g. points 1e-300 apart) can leave no alpha values.
        out.warnings.push_back("alpha: the input has no alpha spectrum (degenerate); no boundary");
        return out;
      }
      if (shape.alpha_lower_bound(shape.find_alpha_solid()) == shape.alpha_end()) {
        shape.set_alpha(*(shape.alpha_end() - 1));
      } else {
        const auto optimal = shape.find_optimal_alpha(1);
        shape.set_alpha(optimal != shape.alpha_end() ? *optimal : *(shape.alpha_end() - 1));
      }
    }
    for (auto e = shape.alpha_shape_edges_begin(); e != shape.alpha_shape_edges_end(); ++e) {
      const std::uint32_t a = e->first->vertex(AlphaShape::cw(e->second))->info();
      const std::uint32_t b = e->first->vertex(AlphaShape::ccw(e->second))->info();
      out.edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  } catch (const CGAL::Failure_exception& e) {
    throw Error(std::string("alpha: CGAL failed: ") + e.what());
  }
  return out;
}

}  // namespace

const Algorithm& alphaAlgorithm() {
  static const Algorithm algorithm{
      {"alpha",
       "Alpha shape",
       "Boundary of CGAL's regularized alpha shape: the outline of the Delaunay triangles "
       "smaller than the alpha disc; unset alpha = CGAL's optimal alpha.",
       {{"alpha", "α radius",
         "Radius of the carving disc as a fraction of the bounding-box diagonal (CGAL's "
         "alpha is its squared absolute value); unset = smallest alpha giving one solid "
         "component.",
         0.05, 0.0, 10.0, true}}},
      false,
      runAlphaShape,
      nullptr,
      1e-50};
  return algorithm;
}

}  // namespace recurve
