// Core value types shared by every algorithm and entry point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace recurve {

struct Point {
  double x = 0;
  double y = 0;
};

// An undirected edge between two input indices, always stored with first < second.
using Edge = std::pair<std::uint32_t, std::uint32_t>;

struct Polyline {
  std::vector<std::uint32_t> indices;  // input indices in order along the chain
  bool closed = false;                 // closed chains do not repeat their first index
};

struct Circle {
  Point centre;
  double radius = 0;
};

// One named step of an algorithm, as the papers draw it: the edges it has at that point
// (over caller indices, sorted like Result::edges) and, where the paper draws them,
// circles (e.g. spheres of influence) or points of its own (e.g. Voronoi vertices).
struct Stage {
  std::string id;       // short and stable, e.g. "sig"
  std::string caption;  // one line saying what this step does
  std::vector<Edge> edges;
  std::vector<Circle> circles;
  std::vector<Point> points;
};

struct Stats {
  std::size_t points = 0;            // input points, duplicates included
  std::size_t duplicatesMerged = 0;  // points equal to an earlier point
  std::size_t edges = 0;
  std::size_t curves = 0;   // number of polylines
  double milliseconds = 0;  // time spent in the core for this call
};

// Every algorithm returns this. Edges and polylines refer to caller indices; a duplicate
// point is represented by its first occurrence.
struct Result {
  std::vector<Edge> edges;  // sorted, unique, first < second
  std::vector<Polyline> polylines;
  Stats stats;
  std::vector<std::string> warnings;  // e.g. "input is collinear: returned an open path"
  // The algorithm's intermediate graph where it has one (sorted like edges), else empty.
  std::vector<Edge> graphEdges;
  // The denoised proxy the samples were ordered along, where the algorithm built one
  // (auto on noisy samples): its own points, and edges over their indices. Else empty.
  std::vector<Point> proxyPoints;
  std::vector<Edge> proxyEdges;
  // The points the algorithm left out as stray (outliers: no curve at the local spacing
  // passes through them), as sorted caller indices; they have no edge. Empty for
  // algorithms that do not look for them.
  std::vector<std::uint32_t> outliers;
  // With Options::stages: the algorithm's steps in order, from the Delaunay triangulation
  // to the last, whose edges are `edges`. Else empty.
  std::vector<Stage> stages;
};

// Algorithm parameters by name (e.g. "delta"). An absent key means "use the default";
// for CNCUR an absent delta means "closed curves only".
using Params = std::map<std::string, double>;

struct Options {
  std::string algorithm = "auto";  // the parameter-free default
  Params params;
  // Also report the algorithm's stages (Result::stages). Off, nothing is recorded.
  bool stages = false;
};

// Base of every error the core reports on purpose; bindings and the CLI turn it into
// a message for the person, never an abort.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input data. `index` is the 0-based position of the first offending point, when
// the problem is tied to one.
class InputError : public Error {
 public:
  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);
  InputError(const std::string& message, std::size_t index = kNoIndex)
      : Error(message), index_(index) {}
  std::size_t index() const { return index_; }

 private:
  std::size_t index_;
};

}  // namespace recurve
