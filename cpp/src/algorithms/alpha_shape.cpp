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
using VertexBase = CGAL::Alpha_shape_vertex_base_2<
    Kernel, CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>>;
using FaceBase = CGAL::Alpha_shape_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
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
  // Inserted one at a time in an order of their own (below), each from the previous
  // vertex: the triangulation's history, and with it each face's vertex
  // rotation, then depends on the point set alone. The alpha values are circumradii
  // computed from a face's vertices in that rotation, ill-conditioned on nearly collinear
  // samples, so another rotation rounds them differently: with CGAL's range insertion,
  // whose spatial sort uses std::nth_element (different in libstdc++ and libc++), the
  // shape changed with the input order and between the native and wasm builds.
  const Bounds box(g.points);
  const double side = std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  auto cell = [&](double value, double low) {
    // In [0, 2^31): the offset over the larger side, exact operations on doubles.
    const double t = side > 0 ? (value - low) / side : 0;
    return static_cast<std::uint64_t>(std::min(t, 1.0) * 2147483647.0);
  };
  auto spread = [](std::uint64_t v) {  // bit k of v to bit 2k
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    return (v | (v << 1)) & 0x5555555555555555ULL;
  };
  // Each point's key and its lexicographic rank, which breaks ties of the key by
  // position, so the order depends on the point set alone.
  const std::vector<std::uint32_t> byPosition = verticesByPosition(g);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
  order.reserve(byPosition.size());
  for (std::uint32_t rank = 0; rank < byPosition.size(); ++rank) {
    const Point& p = g.points[byPosition[rank]];
    order.emplace_back(spread(cell(p.x, box.xmin)) | (spread(cell(p.y, box.ymin)) << 1), rank);
  }
  // A biased randomised insertion order, as CGAL's spatial sort makes (a purely spatial
  // order makes long thin intermediate triangulations, ten times slower at 1e5 points):
  // shuffled by a fixed generator from lexicographic order, then each half of the
  // remaining prefix sorted by key, the last half last.
  std::uint64_t state = 0;
  auto next = [&state] {  // splitmix64: the same sequence in every build
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[next() % i]);
  for (std::size_t end = order.size(); end > 0; end /= 2)
    std::sort(order.begin() + static_cast<std::ptrdiff_t>(end / 2),
              order.begin() + static_cast<std::ptrdiff_t>(end));
  try {
    Triangulation dt;
    Triangulation::Face_handle hint;
    for (const auto& entry : order) {
      const std::uint32_t v = byPosition[entry.second];
      const Point p = frame.toUnit(g.points[v]);
      const auto vertex = dt.insert(Kernel::Point_2(p.x, p.y), hint);
      vertex->info() = v;
      hint = vertex->face();
    }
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
      {
          "alpha",
          "Alpha shape",
          "Boundary of CGAL's regularized alpha shape: the outline of the Delaunay triangles "
          "smaller than the alpha disc; unset alpha = CGAL's optimal alpha.",
          {{"alpha", "α radius",
            "Radius of the carving disc as a fraction of the bounding-box diagonal (CGAL's alpha "
            "is its squared absolute value); unset = smallest alpha giving one solid component.",
            0.05, 0.0, 10.0, true,
            RECURVE_ABOUT("α radius, as a fraction of the bounding-box diagonal. Smaller carves "
                          "deeper into the shape (and splits it), larger gives a blobbier "
                          "outline. Off, CGAL’s optimal alpha: the smallest that keeps one solid "
                          "component."),
            std::nullopt}},
          RECURVE_ABOUT("Takes the boundary of the alpha shape: the union of the Delaunay "
                        "triangles that a disc of radius α cannot pass between, whose outline is "
                        "returned. It outlines a region rather than threading the samples, so it "
                        "suits filled clusters more than curves."),
          RECURVE_ABOUT("Edelsbrunner, Kirkpatrick and Seidel, “On the shape of a set of points "
                        "in the plane”, 1983 (CGAL’s Alpha_shape_2)."),
          // Cost: 1.2 s at 1e5 points in wasm.
          {1.1, 4e-3},
          {0, ""},              // no point limit
          {false, false, true}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      runAlphaShape,
      nullptr,
      1e-50};
  return algorithm;
}

}  // namespace recurve
