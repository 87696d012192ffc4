// libFuzzer target: every algorithm on fuzzer-made point sets, including degenerate
// ones, must either return a result that satisfies the output invariants or throw a
// recurve::Error. Anything else (a crash, another exception, a broken invariant) aborts.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include "recurve/reconstruct.hpp"

namespace {

using recurve::Point;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// The first bytes choose how the rest becomes points, so the fuzzer reaches each kind of
// degeneracy: raw doubles (NaN, Inf, 1e300, subnormals), small grids (duplicates,
// collinear runs, co-circular sets), and tiny offsets around a base point (1e-300 apart).
std::vector<Point> decodePoints(std::uint8_t mode, const std::uint8_t* data, std::size_t size) {
  std::vector<Point> pts;
  switch (mode % 4) {
    case 0:  // raw IEEE doubles
      for (std::size_t i = 0; i + 16 <= size && pts.size() < 128; i += 16) {
        Point p;
        std::memcpy(&p.x, data + i, 8);
        std::memcpy(&p.y, data + i + 8, 8);
        pts.push_back(p);
      }
      break;
    case 1:  // a 16x16 grid: duplicates, collinear and co-circular points
      for (std::size_t i = 0; i < size && pts.size() < 256; ++i) {
        pts.push_back({static_cast<double>(data[i] & 15), static_cast<double>(data[i] >> 4)});
      }
      break;
    case 2:  // points 1e-300 apart around 1
      for (std::size_t i = 0; i + 1 < size && pts.size() < 128; i += 2) {
        pts.push_back({1 + data[i] * 1e-300, 1 + data[i + 1] * 1e-300});
      }
      break;
    default:  // coordinates near the largest accepted magnitude, and beyond
      for (std::size_t i = 0; i + 1 < size && pts.size() < 128; i += 2) {
        pts.push_back({(data[i] - 128) * 1e148, (data[i + 1] - 128) * 1e148});
      }
      break;
  }
  return pts;
}

// Names the broken invariant before aborting, so a crash report says what went wrong.
#define require(ok)                                                                  \
  do {                                                                               \
    if (!(ok)) {                                                                     \
      std::fprintf(stderr, "invariant failed for %s: %s\n", algorithm.c_str(), #ok); \
      std::abort();                                                                  \
    }                                                                                \
  } while (0)

void checkInvariants(const std::vector<Point>& pts, const std::string& algorithm,
                     const recurve::Result& r) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    const auto [a, b] = r.edges[i];
    require(a < b && b < n);                         // in range, no self-loop
    require(i == 0 || r.edges[i - 1] < r.edges[i]);  // sorted, no duplicates
  }
  // Polylines use every edge exactly once.
  std::multiset<recurve::Edge> walked;
  for (const auto& line : r.polylines) {
    require(line.indices.size() >= 2);
    for (std::size_t k = 0; k + 1 < line.indices.size(); ++k) {
      walked.insert({std::min(line.indices[k], line.indices[k + 1]),
                     std::max(line.indices[k], line.indices[k + 1])});
    }
    if (line.closed) {
      walked.insert({std::min(line.indices.front(), line.indices.back()),
                     std::max(line.indices.front(), line.indices.back())});
    }
  }
  require(std::equal(walked.begin(), walked.end(), r.edges.begin(), r.edges.end()));
  require(r.stats.edges == r.edges.size() && r.stats.curves == r.polylines.size());
  // With stages: each over the caller's indices, the last one the result.
  for (const auto& stage : r.stages) {
    for (const auto& [a, b] : stage.edges) require(a < b && b < n);
  }
  require(r.stages.empty() || r.stages.back().edges == r.edges);

  if (algorithm != "sig-connect2d") return;
  // One closed simple polygon through every distinct point when that is possible.
  std::map<std::pair<double, double>, std::uint32_t> distinct;
  for (std::uint32_t i = 0; i < n; ++i) distinct.emplace(std::make_pair(pts[i].x, pts[i].y), i);
  bool collinear = true;
  std::vector<Kernel::Point_2> cp;
  for (const auto& [xy, i] : distinct) cp.emplace_back(xy.first, xy.second);
  for (std::size_t i = 2; i < cp.size() && collinear; ++i) {
    collinear = CGAL::collinear(cp[0], cp[1], cp[i]);
  }
  if (distinct.size() < 3 || collinear) return;
  require(r.polylines.size() == 1 && r.polylines[0].closed);
  require(r.polylines[0].indices.size() == distinct.size());
  std::vector<Kernel::Segment_2> segs;
  const auto& ring = r.polylines[0].indices;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point &p = pts[ring[k]], &q = pts[ring[(k + 1) % ring.size()]];
    segs.emplace_back(Kernel::Point_2(p.x, p.y), Kernel::Point_2(q.x, q.y));
  }
  for (std::size_t i = 0; i < segs.size(); ++i) {
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == segs.size() - 1);
      if (adjacent) {
        // Neighbours share one endpoint; they may not overlap along a segment.
        const auto x = CGAL::intersection(segs[i], segs[j]);
        require(!x || boost::get<Kernel::Point_2>(&*x) != nullptr);
      } else {
        require(!CGAL::do_intersect(segs[i], segs[j]));
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const auto& algorithms = recurve::algorithms();
  const auto& info = algorithms[data[0] % algorithms.size()];
  const auto pts = decodePoints(data[1], data + 2, size - 2);
  recurve::Options options;
  options.algorithm = info.id;
  options.stages = (data[1] & 0x40) != 0;
  // Half the inputs set each parameter to a value inside its documented range.
  if (data[1] & 0x80) {
    for (const auto& p : info.params)
      options.params[p.name] = p.min + (p.max - p.min) * (data[1] & 7) / 7.0;
  }
  try {
    const auto result = recurve::reconstruct(pts, options);
    checkInvariants(pts, info.id, result);
  } catch (const recurve::Error&) {
    // Rejected input: fine, as long as it is the core's own error.
  }
  return 0;
}
