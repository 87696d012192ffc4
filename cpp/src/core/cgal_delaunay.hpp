// The CGAL triangulation types shared by the one-shot triangulate() (delaunay.cpp) and the
// incremental Session (session.cpp), the only two translation units that include it.
#pragma once

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_hierarchy_2.h>
#include <CGAL/Triangulation_hierarchy_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <cstdint>

#include "core/exact_incircle.hpp"

namespace recurve::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Epick with an in-circle test that decides most of its filter failures without CGAL's
// multiprecision fallback (see exact_incircle.hpp). Same answers, exactly.
//
// Exactness matters beyond robustness: CGAL breaks in-circle ties (co-circular points) by
// a symbolic perturbation on the lexicographic order of the points, in insertion, removal
// and displacement alike, so the triangulation of a point set is unique whatever the
// order of the edits that produced it. The Session relies on that to match a fresh
// triangulation after any sequence of edits.
struct DelaunayTraits : Kernel {
  struct Side_of_oriented_circle_2 {
    CGAL::Oriented_side operator()(const Point_2& p, const Point_2& q, const Point_2& r,
                                   const Point_2& t) const {
      const double px = p.x(), py = p.y(), qx = q.x(), qy = q.y(), rx = r.x(), ry = r.y(),
                   tx = t.x(), ty = t.y();
      // Static filter (Shewchuk's first-stage bound for the translated determinant).
      const double adx = px - tx, ady = py - ty, bdx = qx - tx, bdy = qy - ty, cdx = rx - tx,
                   cdy = ry - ty;
      const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy,
                   clift = cdx * cdx + cdy * cdy;
      const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy,
                   ab = adx * bdy - bdx * ady;
      const double det = alift * bc + blift * ca + clift * ab;
      const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * alift +
                               (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * blift +
                               (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * clift;
      constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
      const double bound = (10 + 96 * kEps) * kEps * permanent;
      if (std::isfinite(permanent) && permanent > 1e-200) {
        if (det > bound) return CGAL::ON_POSITIVE_SIDE;
        if (-det > bound) return CGAL::ON_NEGATIVE_SIDE;
      }
      // Interval arithmetic, as CGAL's own filter does.
      {
        CGAL::Protect_FPU_rounding<true> protect;
        using I = CGAL::Interval_nt<false>;
        const auto sign =
            CGAL::side_of_oriented_circleC2(I(px), I(py), I(qx), I(qy), I(rx), I(ry), I(tx), I(ty));
        if (CGAL::is_certain(sign))
          return static_cast<CGAL::Oriented_side>(CGAL::get_certain(sign));
      }
      const int exactSign = exact::incircleFast(px, py, qx, qy, rx, ry, tx, ty);
      if (exactSign != 2) return static_cast<CGAL::Oriented_side>(exactSign);
      return Kernel().side_of_oriented_circle_2_object()(p, q, r, t);
    }
  };
  Side_of_oriented_circle_2 side_of_oriented_circle_2_object() const { return {}; }
};

// Vertex info: an index chosen by the owner (vertex id in triangulate(), site in the
// Session). Face info: triangle numbering for triangulate()'s optional triangle list.
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, DelaunayTraits>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<std::int32_t, DelaunayTraits>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<DelaunayTraits, Tds>;

// The Session's triangulation: the same Delaunay triangulation (its level 0) under CGAL's
// hierarchy of sparser random samples, so that locating a point anywhere in a large
// drawing costs O(log n) instead of a walk across it.
using HierarchyVertexBase = CGAL::Triangulation_hierarchy_vertex_base_2<VertexBase>;
using HierarchyTds = CGAL::Triangulation_data_structure_2<HierarchyVertexBase, FaceBase>;
using HierarchyTriangulation =
    CGAL::Triangulation_hierarchy_2<CGAL::Delaunay_triangulation_2<DelaunayTraits, HierarchyTds>>;

}  // namespace recurve::cgal
