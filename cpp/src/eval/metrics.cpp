// Reconstruction metrics. Distances use CGAL's AABB tree over the segments (lifted to the
// plane z = 0, since CGAL 5.5's AABB traits are three-dimensional), so each sample's
// distance to the other set costs a logarithmic query and large cases stay fast.
#include "recurve/metrics.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/delaunay.hpp"
#include "core/unit_frame.hpp"
#include "core/validation.hpp"
#include "recurve/polylines.hpp"

namespace recurve {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Segment = Kernel::Segment_3;
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;

constexpr double kStepsPerDiagonal = 4000;
constexpr double kMaxSamples = 4e6;  // per evaluation, over both segment sets

// Validated, mapped to first occurrences, oriented, sorted and unique.
std::vector<Edge> canonicalEdges(const std::vector<Edge>& edges,
                                 const std::vector<std::uint32_t>& first, const char* what) {
  std::vector<Edge> out;
  out.reserve(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto [a, b] = edges[k];
    if (a >= first.size() || b >= first.size()) {
      throw InputError(std::string(what) + " edge " + std::to_string(k) + " (" + std::to_string(a) +
                       ", " + std::to_string(b) + ") refers past the last of " +
                       std::to_string(first.size()) + " points");
    }
    if (a == b) throw InputError(std::string(what) + " edge " + std::to_string(k) + " is a loop");
    const std::uint32_t i = first[a], j = first[b];
    if (i != j) out.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Segment> segments(const std::vector<Point>& points, const std::vector<Edge>& edges) {
  std::vector<Segment> out;
  out.reserve(edges.size());
  for (const auto& [a, b] : edges) {
    out.emplace_back(Kernel::Point_3(points[a].x, points[a].y, 0),
                     Kernel::Point_3(points[b].x, points[b].y, 0));
  }
  return out;
}

double totalLength(const std::vector<Segment>& segments) {
  double sum = 0;
  for (const Segment& s : segments) sum += std::sqrt(s.squared_length());
  return sum;
}

struct DirectedDistance {
  double max = 0;
  double squaredIntegral = 0;  // integral of distance^2 along the segments
  double length = 0;
};

// Distances from samples along `from` (every segment split into pieces of at most `step`,
// ends included) to the segments in `to`; trapezoid weights integrate along length.
DirectedDistance directedDistance(const std::vector<Segment>& from, const SegmentTree& to,
                                  double step) {
  DirectedDistance out;
  for (const Segment& s : from) {
    const double length = std::sqrt(s.squared_length());
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
    const Kernel::Vector_3 along = s.target() - s.source();
    for (int i = 0; i <= pieces; ++i) {
      const double squared = to.squared_distance(s.source() + along * (double(i) / pieces));
      out.max = std::max(out.max, squared);
      out.squaredIntegral += squared * length / pieces * (i == 0 || i == pieces ? 0.5 : 1.0);
    }
    out.length += length;
  }
  out.max = std::sqrt(out.max);
  return out;
}

void measureDistances(const std::vector<Point>& points, const std::vector<Edge>& edges,
                      const std::vector<Edge>& truth, Metrics& m) {
  if (edges == truth) return;  // both 0 (sampling would leave rounding noise of 1e-17)
  if (edges.empty() || truth.empty()) {
    m.hausdorff = m.rms = 1;  // the largest possible: everything lies within the box
    return;
  }
  const double diagonal = boundingDiagonal(points);  // > 0: an edge joins two distinct points
  const std::vector<Segment> mine = segments(points, edges), theirs = segments(points, truth);
  const double length = totalLength(mine) + totalLength(theirs);
  const double step = std::max(diagonal / kStepsPerDiagonal, length / kMaxSamples);
  SegmentTree mineTree(mine.begin(), mine.end()), theirsTree(theirs.begin(), theirs.end());
  mineTree.accelerate_distance_queries();
  theirsTree.accelerate_distance_queries();
  const DirectedDistance forward = directedDistance(mine, theirsTree, step);
  const DirectedDistance backward = directedDistance(theirs, mineTree, step);
  m.hausdorff = std::max(forward.max, backward.max) / diagonal;
  m.rms = std::sqrt((forward.squaredIntegral + backward.squaredIntegral) /
                    (forward.length + backward.length)) /
          diagonal;
}

struct Topology {
  std::size_t curves = 0;
  std::size_t openEnds = 0;
  bool manifold = true;
  std::size_t components = 0;
  std::size_t cycles = 0;
};

// `distinct` is the number of distinct points: the edges are over first occurrences, so
// the other indices are no vertices of their own.
Topology topology(std::size_t vertexCount, std::size_t distinct, const std::vector<Edge>& edges) {
  std::vector<std::uint32_t> degree(vertexCount, 0);
  for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
  Topology t;
  std::vector<std::uint32_t> rank(vertexCount, 0), parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0u);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> sets(rank.data(), parent.data());
  std::size_t merges = 0;
  for (const auto& [a, b] : edges) {
    const std::uint32_t ra = sets.find_set(a), rb = sets.find_set(b);
    if (ra != rb) sets.link(ra, rb), ++merges;
  }
  t.components = distinct - merges;
  t.cycles = edges.size() - merges;  // E - V + C with C = V - merges
  t.curves = extractPolylines(vertexCount, edges).size();
  for (std::uint32_t d : degree) {
    if (d == 1) ++t.openEnds;
    if (d > 2) t.manifold = false;
  }
  return t;
}

}  // namespace

std::vector<std::uint32_t> truthOutliers(const std::vector<Point>& points,
                                         const std::vector<Edge>& truth) {
  if (truth.empty()) return {};
  const std::vector<std::uint32_t> first = firstOccurrences(points);
  std::vector<char> touched(points.size(), 0);
  for (const auto& [a, b] : truth) {
    if (a < points.size()) touched[first[a]] = 1;
    if (b < points.size()) touched[first[b]] = 1;
  }
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (first[i] == i && !touched[i]) out.push_back(i);
  return out;
}

Metrics evaluateReconstruction(const std::vector<Point>& points, const std::vector<Edge>& edges,
                               const std::vector<Edge>& truth,
                               const std::vector<std::uint32_t>& outliers) {
  validatePoints(points);
  const std::vector<std::uint32_t> first = firstOccurrences(points);
  const std::vector<Edge> mine = canonicalEdges(edges, first, "reconstructed");
  const std::vector<Edge> theirs = canonicalEdges(truth, first, "truth");
  std::vector<char> stray(points.size(), 0);
  for (std::size_t k = 0; k < outliers.size(); ++k) {
    const std::uint32_t i = outliers[k];
    if (i >= points.size())
      throw InputError("outlier " + std::to_string(k) + " (" + std::to_string(i) +
                       ") refers past the last of " + std::to_string(points.size()) + " points");
    stray[first[i]] = 1;
  }
  for (const auto& [a, b] : theirs)
    if (stray[a] || stray[b])
      throw InputError("truth edge (" + std::to_string(a) + ", " + std::to_string(b) +
                       ") touches a point the truth marks as an outlier");
  // The curves alone: the outliers and every edge at one set aside.
  std::vector<Edge> curveEdges;
  for (const auto& e : mine)
    if (!stray[e.first] && !stray[e.second]) curveEdges.push_back(e);

  Metrics m;
  m.exact = curveEdges == theirs;
  m.edges = mine.size();
  m.truthEdges = theirs.size();
  std::vector<Edge> common;
  std::set_intersection(mine.begin(), mine.end(), theirs.begin(), theirs.end(),
                        std::back_inserter(common));
  m.matchedEdges = common.size();
  m.precision =
      mine.empty() ? (theirs.empty() ? 1.0 : 0.0) : static_cast<double>(m.matchedEdges) / m.edges;
  m.recall = theirs.empty() ? 1.0 : static_cast<double>(m.matchedEdges) / m.truthEdges;
  m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0;

  measureDistances(points, mine, theirs, m);

  std::size_t distinct = 0, distinctStray = 0;
  for (std::uint32_t i = 0; i < first.size(); ++i) {
    distinct += first[i] == i ? 1 : 0;
    distinctStray += first[i] == i && stray[i] ? 1 : 0;
  }
  std::vector<char> hasEdge(points.size(), 0);
  for (const auto& [a, b] : mine) hasEdge[a] = hasEdge[b] = 1;
  for (std::uint32_t i = 0; i < first.size(); ++i) {
    if (first[i] != i) continue;
    m.truthOutliers += stray[i] ? 1 : 0;
    m.leftOut += hasEdge[i] ? 0 : 1;
    m.outliersLeftOut += stray[i] && !hasEdge[i] ? 1 : 0;
  }
  if (m.truthOutliers > 0)
    m.outlierRecall = static_cast<double>(m.outliersLeftOut) / static_cast<double>(m.truthOutliers);
  if (m.leftOut > 0)
    m.outlierPrecision = static_cast<double>(m.outliersLeftOut) / static_cast<double>(m.leftOut);
  const Topology got = topology(points.size(), distinct - distinctStray, curveEdges);
  const Topology want = topology(points.size(), distinct - distinctStray, theirs);
  m.curves = got.curves;
  m.openEnds = got.openEnds;
  m.manifold = got.manifold;
  m.truthCurves = want.curves;
  m.truthOpenEnds = want.openEnds;
  m.components = got.components;
  m.truthComponents = want.components;
  m.cycles = got.cycles;
  m.truthCycles = want.cycles;
  m.topologyCorrect = got.components == want.components && got.cycles == want.cycles;
  return m;
}

}  // namespace recurve
