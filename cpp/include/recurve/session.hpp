// An incremental reconstruction session: a point set edited one insert, move or remove at
// a time, with its reconstruction kept up to date.
//
// The session keeps the Delaunay triangulation alive between edits. For the local
// algorithms (cncur, nn-crust), whose output is the union of what each vertex keeps of
// its own Delaunay edges, an edit re-decides only the vertices whose Delaunay
// neighbourhood it changed: O(log n + neighbourhood) per edit instead of O(n log n).
// auto, whose rules look a few spacings around a sample, is updated a window at a time:
// an edit runs auto on the samples within about 12 local spacings of the sites it
// touched, takes the inner third, and checks the middle third against what it had, widening
// the window where they differ; where a rule read a whole piece (a noisy region, which is
// ordered as one, or the count of samples on curves behind the stray-point rule) every
// edit runs auto on all points, as reconstruct() would (session.cpp). Every other
// algorithm is global: an edit only updates the triangulation and the points, and
// result() / changes() run the algorithm from scratch. incremental() says whether the
// algorithm is local or windowed, so the caller can throttle the expensive calls.
//
// Cost of an edit with a local algorithm: O(log n) to locate the point (CGAL's
// triangulation hierarchy) plus the size of the Delaunay change, which is small for most
// edits but not all: a point nudged off a densely sampled curve can gain hundreds of
// neighbours across the curve's inside, and removing a vertex of degree d costs O(d^2)
// in CGAL's hole filling. `npm run bench` reports medians and 99th percentiles.
//
// Cost of an edit with auto: the local algorithms' plus auto on the window, which holds
// the samples within 12 spacings of every site whose Delaunay neighbourhood changed (a
// point nudged off a dense curve can gain neighbours across the curve's inside, and each
// brings its own window). While some region is noisy, each edit costs a whole run, O(n log n).
//
// Why sigdt is global here: its steps after the SIG test are greedy sweeps over all
// edges in length order (leaf elimination adds edges shortest first, degree reduction
// removes them longest first), and each decision depends on degrees left by earlier
// decisions at both endpoints. A change can therefore travel along a chain of vertices
// whose edges are ordered by length, arbitrarily far from the edit, so no fixed
// neighbourhood bounds what must be recomputed.
//
// The contract, for every algorithm and after every edit: result() equals
//   reconstruct(P, options())
// where P is the live points in ascending id order, with each caller index i of that
// result replaced by ids()[i]. Ties are broken by coordinates (as in reconstruct()), and a
// group of coincident points is represented by its smallest live id, exactly as reconstruct()
// represents duplicates by their first occurrence. Moving a point onto another makes it a
// duplicate; moving it away (or removing the representative) hands the group's edges to the next
// smallest id.
//
// One exception: OTR. CGAL's Optimal_transportation_reconstruction_2 decimates edges of
// exactly equal cost in the order of their place in memory, so where costs tie
// (symmetric samples, grids) two runs on the same points in one process can differ (2 distinct
// results in 100 runs on 42 points of a circle; the fixed random seed in otr.cpp does not reach
// that order). The session runs reconstruct() for OTR like any global algorithm, so its result is
// one of those, not always the one a fresh call gives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// A point's identity in a Session: the k-th point ever inserted (counting from 0) has id
// k, so a caller can know ids before insert() returns. Kept across moves, never reused
// after a remove.
using PointId = std::uint32_t;

// The difference between the current edges and those of the previous changes() call (or
// of the empty session). Both lists are over point ids, sorted, first < second, and
// disjoint: an edge removed and re-added in between appears in neither.
struct EdgeChanges {
  std::vector<Edge> added;
  std::vector<Edge> removed;
};

// What the most recent edit (insert, move, remove or setOptions) cost.
struct EditStats {
  // The algorithm is local or windowed and the result was updated in place (for auto:
  // from windows, or whole because no edit before needed a whole run).
  bool incremental = false;
  std::size_t recomputedVertices = 0;  // locations re-decided or in the window; 0 for global
  double milliseconds = 0;             // time spent in the edit
};

class Session {
 public:
  // Throws Error for an unknown algorithm or an out-of-range parameter.
  explicit Session(const Options& options = {});
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Adds the points and returns their ids, consecutive and in order. All or nothing:
  // throws InputError (with the index into `points`) for a non-finite or out-of-range
  // coordinate, and when the session would hold more than the core's point limit.
  std::vector<PointId> insert(const std::vector<Point>& points);

  // Moves a point. Throws Error for an id that is not live and InputError for a bad
  // coordinate; nothing changes then.
  void move(PointId id, const Point& to);

  // Removes the points. All or nothing: throws Error for an id that is not live or is
  // listed twice.
  void remove(const std::vector<PointId>& ids);

  // Switches algorithm or parameters; throws Error (and keeps the old options) when they
  // are invalid. Between two local algorithms only what changes is reported by changes().
  void setOptions(const Options& options);
  const Options& options() const;

  // Whether the current algorithm is local (edits are cheap and update the result in
  // place) or global (result() and changes() recompute everything).
  bool incremental() const;

  std::size_t size() const;  // live points, duplicates included
  PointId idBound() const;   // one more than the largest id ever assigned
  bool contains(PointId id) const;
  Point point(PointId id) const;     // throws Error for an id that is not live
  std::vector<PointId> ids() const;  // live ids, ascending

  // The reconstruction over point ids (see the contract above). Edges sorted; polylines
  // list ids; stats.points is size(). Cached until the next edit.
  Result result();

  // Edges added and removed since the previous call. For a local algorithm this costs
  // O(changes); for a global one it computes result().
  EdgeChanges changes();

  // The Delaunay triangulation's edges over point ids, sorted: delaunayEdges() of P, mapped
  // to ids like result(). For the app's Delaunay layer; O(n).
  std::vector<Edge> delaunayEdges() const;

  const EditStats& lastEdit() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace recurve
