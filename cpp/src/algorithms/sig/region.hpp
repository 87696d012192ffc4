// The triangle region sig-connect2d inflates and sculpts into one simple polygon.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/delaunay.hpp"

namespace recurve::sig {

// Corner k's successor and predecessor in a triangle; side k is opposite corner k.
constexpr int next(int k) { return k == 2 ? 0 : k + 1; }
constexpr int prev(int k) { return k == 0 ? 2 : k - 1; }

// The region being inflated and sculpted: a triangle set over a triangulation that
// sculpting may locally re-triangulate (edge flips), with per-vertex boundary counts.
class Region {
 public:
  Region(const DelaunayGraph& g, const std::vector<char>& inside);

  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
  bool inside(std::uint32_t t) const { return inside_[t] != 0; }
  std::uint32_t boundaryDegree(std::uint32_t v) const { return boundaryDegree_[v]; }
  bool covered(std::uint32_t v) const { return coverCount_[v] != 0; }
  bool interior(std::uint32_t v) const { return covered(v) && boundaryDegree_[v] == 0; }
  std::size_t insideCount() const { return insideCount_; }
  std::size_t flips() const { return flips_; }
  // Edges with exactly one inside triangle, each once, first < second.
  std::vector<Edge> boundary() const;

  // Change in total boundary length if triangle t changed sides.
  double toggleCost(std::uint32_t t) const;
  void toggle(std::uint32_t t);
  // The triangle across edge k of t (opposite vertex k), or -1 outside the hull.
  std::int32_t neighbor(std::uint32_t t, int k) const { return neighbors_[t][k]; }
  bool edgeOnBoundary(std::uint32_t t, int k) const;
  // Flips the edge opposite vertex k of t if both triangles are inside and their union
  // is strictly convex. Returns false (and changes nothing) otherwise.
  bool flip(std::uint32_t t, int k);
  // One triangle incident to v (kept valid across flips), and all of them.
  std::uint32_t someTriangle(std::uint32_t v) const { return someTriangle_[v]; }
  std::vector<std::uint32_t> around(std::uint32_t v) const;
  // Increments whenever t or one of its neighbours changes; stale queue entries compare it.
  std::uint32_t version(std::uint32_t t) const { return version_[t]; }

  const std::vector<Point>& points() const { return points_; }

 private:
  const std::vector<Point>& points_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::array<std::int32_t, 3>> neighbors_;
  std::vector<char> inside_;
  std::vector<std::uint32_t> boundaryDegree_, coverCount_, someTriangle_, version_;
  std::size_t insideCount_ = 0, flips_ = 0;
  double edgeLength(std::uint32_t t, int k) const;
  void touch(std::uint32_t t);
};

}  // namespace recurve::sig
