// reconstruct() numbers the vertices spatially (VertexOrder::spatial) and walks the
// polylines over those ids. Its results must be exactly those of the same algorithm run
// on vertices numbered by first occurrence, with the edges mapped to caller indices,
// sorted and walked by extractPolylines: same edges, intermediate graph, polylines (order
// and starting points included), warnings and stats.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "core/delaunay.hpp"
#include "recurve/polylines.hpp"
#include "recurve/reconstruct.hpp"
#include "shapes.hpp"

namespace recurve {
namespace {

std::vector<Edge> callerEdges(const DelaunayGraph& g, const std::vector<Edge>& edges) {
  std::vector<Edge> out;
  for (auto [a, b] : edges) {
    a = g.inputIndex[a];
    b = g.inputIndex[b];
    if (a != b) out.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// reconstruct() as it was with vertex ids in caller order.
Result byInputOrder(const std::vector<Point>& points, const Options& options) {
  const Algorithm& algorithm = checkedAlgorithm(options);
  const DelaunayGraph g = triangulate(points, algorithm.needsTriangles, VertexOrder::input);
  const AlgorithmOutput out = algorithm.run(g, options.params, nullptr);
  Result r;
  r.edges = callerEdges(g, out.edges);
  r.graphEdges = callerEdges(g, out.graphEdges);
  r.polylines = extractPolylines(points.size(), r.edges);
  r.warnings = out.warnings;
  r.stats.duplicatesMerged = g.duplicates;
  return r;
}

void expectSame(const std::vector<Point>& points, const Options& options, const std::string& what) {
  SCOPED_TRACE(what + " " + options.algorithm);
  const Result expected = byInputOrder(points, options);
  const Result actual = reconstruct(points, options);
  EXPECT_EQ(actual.edges, expected.edges);
  EXPECT_EQ(actual.graphEdges, expected.graphEdges);
  EXPECT_EQ(actual.warnings, expected.warnings);
  EXPECT_EQ(actual.stats.duplicatesMerged, expected.stats.duplicatesMerged);
  ASSERT_EQ(actual.polylines.size(), expected.polylines.size());
  for (std::size_t i = 0; i < expected.polylines.size(); ++i) {
    EXPECT_EQ(actual.polylines[i].closed, expected.polylines[i].closed) << "polyline " << i;
    EXPECT_EQ(actual.polylines[i].indices, expected.polylines[i].indices) << "polyline " << i;
  }
}

std::vector<std::vector<Point>> inputs() {
  std::mt19937 rng(11);
  std::vector<std::vector<Point>> out;
  // Shuffled closed and open curves, two of them together, with duplicates.
  auto curves = test::blob(600);
  const auto a = test::arc(150, 4.5);
  for (const auto& p : a) curves.push_back({0.4 * p.x, 0.4 * p.y});
  for (std::size_t i = 0; i < 40; ++i) curves.push_back(curves[i * 13]);
  std::shuffle(curves.begin(), curves.end(), rng);
  out.push_back(curves);
  // A shuffled grid: co-circular points and equal distances everywhere (key ties).
  std::vector<Point> grid;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 25; ++j) grid.push_back({double(i), double(j)});
  std::shuffle(grid.begin(), grid.end(), rng);
  out.push_back(grid);
  // Uniform noise: many short chains, junctions and cycles.
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> noise(800);
  for (auto& p : noise) p = {u(rng), u(rng)};
  out.push_back(noise);
  // Collinear, shuffled, and the tiny cases.
  std::vector<Point> line;
  for (int i = 0; i < 30; ++i) line.push_back({double((i * 7) % 30), 0.5 * ((i * 7) % 30)});
  out.push_back(line);
  out.push_back({});
  out.push_back({{1, 2}});
  out.push_back({{1, 2}, {1, 2}, {3, 4}});
  return out;
}

TEST(VertexOrder, ReconstructMatchesCallerOrderNumbering) {
  // OTR is left out: CGAL 5.5's OTR results depend on heap addresses (the same input can
  // give different edges after other allocations in the same process).
  const std::vector<Options> runs{{"cncur", {}},
                                  {"cncur", {{"delta", 1.8}}},
                                  {"nn-crust", {}},
                                  {"sigdt", {}},
                                  {"sigdt", {{"rho", 1.5}}},
                                  {"sig-connect2d", {}},
                                  {"crust", {}},
                                  {"alpha", {}},
                                  {"alpha", {{"alpha", 0.02}}}};
  const auto sets = inputs();
  for (std::size_t i = 0; i < sets.size(); ++i) {
    for (const Options& o : runs) expectSame(sets[i], o, "input " + std::to_string(i));
  }
}

TEST(VertexOrder, SpatialNumberingIsAPermutationOfTheInputNumbering) {
  auto pts = test::blob(300);
  pts.push_back(pts[5]);
  pts.push_back(pts[0]);
  std::shuffle(pts.begin(), pts.end(), std::mt19937(3));
  const DelaunayGraph byInput = triangulate(pts, true, VertexOrder::input);
  const DelaunayGraph spatial = triangulate(pts, true, VertexOrder::spatial);
  ASSERT_EQ(spatial.vertexCount(), byInput.vertexCount());
  EXPECT_EQ(spatial.duplicates, 2u);
  EXPECT_TRUE(std::is_sorted(byInput.inputIndex.begin(), byInput.inputIndex.end()));
  // Same edges, triangles and neighbour order once both are named by caller index.
  ASSERT_EQ(spatial.edges.size(), byInput.edges.size());
  for (std::size_t e = 0; e < spatial.edges.size(); ++e) {
    const auto [a, b] = spatial.edges[e];
    const auto [c, d] = byInput.edges[e];
    EXPECT_EQ(std::minmax(spatial.inputIndex[a], spatial.inputIndex[b]),
              std::minmax(byInput.inputIndex[c], byInput.inputIndex[d]));
  }
  ASSERT_EQ(spatial.triangles.size(), byInput.triangles.size());
  for (std::size_t t = 0; t < spatial.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(spatial.inputIndex[spatial.triangles[t][k]],
                byInput.inputIndex[byInput.triangles[t][k]]);
    }
  }
  EXPECT_EQ(spatial.triangleNeighbors, byInput.triangleNeighbors);
  const auto order = verticesByInputIndex(spatial);
  ASSERT_EQ(order.size(), spatial.vertexCount());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(spatial.inputIndex[order[k]], byInput.inputIndex[k]);
    EXPECT_EQ(spatial.points[order[k]].x, byInput.points[k].x);
    EXPECT_EQ(spatial.points[order[k]].y, byInput.points[k].y);
  }
}

}  // namespace
}  // namespace recurve
