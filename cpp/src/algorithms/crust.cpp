// Crust (Amenta, Bern, Eppstein 1998): triangulate the samples together with the
// Voronoi vertices of the samples (the circumcentres of the Delaunay triangles) and keep
// the Delaunay edges whose endpoints are both samples.
#include <algorithm>
#include <cmath>
#include <utility>

#include "algorithms/algorithm.hpp"

namespace recurve {
namespace {

// The circumcentre of triangle abc. The vertices are taken in lexicographic order, so a
// triangle gives the same bits whichever vertex CGAL lists first (that order differs with
// the input order and between builds). The differences are scaled by a power of two
// (exact) that brings the largest near 1, so neither tiny nor huge triangles underflow or
// overflow. Returns false when the centre is not representable (a nearly flat triangle
// whose centre lies beyond double range).
bool circumcentre(Point a, Point b, Point c, Point& centre) {
  if (pointLess(b, a)) std::swap(a, b);
  if (pointLess(c, b)) std::swap(b, c);
  if (pointLess(b, a)) std::swap(a, b);
  const double spread = std::max(
      {std::fabs(b.x - a.x), std::fabs(b.y - a.y), std::fabs(c.x - a.x), std::fabs(c.y - a.y)});
  if (!(spread > 0)) return false;
  const int e = std::ilogb(spread);
  const double bx = std::ldexp(b.x - a.x, -e), by = std::ldexp(b.y - a.y, -e);
  const double cx = std::ldexp(c.x - a.x, -e), cy = std::ldexp(c.y - a.y, -e);
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
  centre = {a.x + std::ldexp(ux, e), a.y + std::ldexp(uy, e)};
  return std::isfinite(centre.x) && std::isfinite(centre.y);
}

AlgorithmOutput runCrust(const DelaunayGraph& g, const Params&, StageRecorder* stages) {
  AlgorithmOutput out;
  const std::size_t m = g.vertexCount();
  if (g.dimension < 2) {
    // No triangles, so no Voronoi vertices: every Delaunay edge (the path through
    // collinear samples) is in the crust.
    out.edges = g.edges;
    return out;
  }
  // The samples in the caller's order, as CGAL got them before vertex renumbering, so the
  // second triangulation is built from the same sequence whatever the vertex numbering.
  const std::vector<std::uint32_t> byInput = verticesByInputIndex(g);
  std::vector<Point> withVoronoi;
  withVoronoi.reserve(m + g.triangles.size());
  for (const std::uint32_t v : byInput) withVoronoi.push_back(g.points[v]);
  std::size_t skipped = 0;
  for (const auto& t : g.triangles) {
    Point centre;
    if (circumcentre(g.points[t[0]], g.points[t[1]], g.points[t[2]], centre)) {
      withVoronoi.push_back(centre);
    } else {
      ++skipped;
    }
  }
  if (skipped > 0) {
    out.warnings.push_back(std::to_string(skipped) +
                           " Voronoi vertices beyond floating-point range were ignored");
  }
  // Indices below m are the samples (already distinct). Circumcentres that coincide are
  // merged by the wrapper, and a merged vertex keeps the index of its first occurrence,
  // so a vertex is a sample exactly when its first index is below m.
  if (stages) {
    stages->record("voronoi",
                   "Voronoi vertices: the centres of the Delaunay triangles' circumcircles",
                   g.edges, {},
                   std::vector<Point>(withVoronoi.begin() + static_cast<std::ptrdiff_t>(m),
                                      withVoronoi.end()));
  }
  const DelaunayGraph both = triangulate(withVoronoi, false, VertexOrder::spatial);
  for (const auto& [a, b] : both.edges) {
    const std::uint32_t i = both.inputIndex[a], j = both.inputIndex[b];
    if (i < m && j < m) {
      const std::uint32_t p = byInput[i], q = byInput[j];
      out.edges.emplace_back(std::min(p, q), std::max(p, q));
    }
  }
  if (stages) {
    stages->record("crust",
                   "Crust: triangulated with the Voronoi vertices, the edges that still join "
                   "two samples",
                   out.edges);
  }
  return out;
}

}  // namespace

const Algorithm& crustAlgorithm() {
  static const Algorithm algorithm{
      {
          "crust",
          "Crust",
          "Amenta-Bern-Eppstein crust: the Delaunay edges between samples that survive adding the "
          "Voronoi vertices; for closed, densely sampled curves.",
          {},
          RECURVE_ABOUT("Adds the Voronoi vertices of the samples to their Delaunay triangulation "
                        "and keeps the edges between two samples that survive. With dense enough "
                        "sampling of a smooth closed curve it is provably correct; sharp corners, "
                        "open ends and sparse stretches break it."),
          RECURVE_ABOUT("Amenta, Bern and Eppstein, “The crust and the β-skeleton: combinatorial "
                        "curve reconstruction”, 1998."),
          // Cost: 0.62 s at 1e5 points in wasm.
          {1.1, 2.2e-3},
          {0, ""},               // no point limit
          {false, false, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      true,
      runCrust,
      nullptr,
      0};
  return algorithm;
}

}  // namespace recurve
