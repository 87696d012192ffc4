// Crust (Amenta, Bern, Eppstein 1998): triangulate the samples together with the
// Voronoi vertices of the samples (the circumcentres of the Delaunay triangles) and keep
// the Delaunay edges whose endpoints are both samples.
#include <algorithm>
#include <cmath>

#include "algorithms/algorithm.hpp"

namespace recurve {
namespace {

// The circumcentre of triangle abc, computed in a frame scaled by the longest edge so
// that coordinates near the validation limit cannot overflow. Returns false when it is
// not representable (a nearly flat triangle whose centre lies beyond double range).
bool circumcentre(const Point& a, const Point& b, const Point& c, Point& centre) {
  const double scale =
      std::sqrt(std::max({squaredDistance(a, b), squaredDistance(b, c), squaredDistance(c, a)}));
  if (!(scale > 0)) return false;
  const double bx = (b.x - a.x) / scale, by = (b.y - a.y) / scale;
  const double cx = (c.x - a.x) / scale, cy = (c.y - a.y) / scale;
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
  centre = {a.x + ux * scale, a.y + uy * scale};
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
      {"crust",
       "Crust",
       "Amenta-Bern-Eppstein crust: the Delaunay edges between samples that survive adding "
       "the Voronoi vertices; for closed, densely sampled curves.",
       {}},
      true,
      runCrust};
  return algorithm;
}

}  // namespace recurve
