// The incremental Session (see recurve/session.hpp).
//
// State: the CGAL triangulation over distinct locations ("sites"); each site knows its
// live point ids (the smallest names it in the output) and, for a local algorithm, the
// at most two neighbour sites it keeps. An edge is in the output iff one of its ends
// keeps the other.
//
// An edit touches the sites whose decision may change: a site whose Delaunay neighbours
// changed (the new vertex and its neighbours after an insertion, the old neighbours after
// a removal, both sets and the vertex itself after a move), and a site whose smallest id
// changed (its edges are renamed; ties are broken by coordinates, so no decision depends
// on ids). Then it re-decides the touched sites and compares old and new presence of the only edges
// that can differ: those a touched site kept before or keeps now, and all edges of a site whose
// smallest id changed. The net difference accumulates until changes() hands it out.
#include "recurve/session.hpp"

#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cfenv>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "algorithms/algorithm.hpp"
#include "algorithms/local_rules.hpp"
#include "core/cgal_delaunay.hpp"
#include "core/validation.hpp"
#include "recurve/polylines.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve {
namespace {

using Triangulation = cgal::HierarchyTriangulation;
using Level0 = Triangulation::Tr_Base;  // the Delaunay triangulation itself, without the hierarchy
using CgalPoint = cgal::Kernel::Point_2;
using VertexHandle = Triangulation::Vertex_handle;
using FaceHandle = Triangulation::Face_handle;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Batches larger than this are spatially sorted before insertion, as CGAL's own range
// insertion does, so each point is located from a nearby one.
constexpr std::size_t kSpatialSortFrom = 64;

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

Edge keyEdge(std::uint64_t key) {
  return {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)};
}

Point toPoint(const CgalPoint& p) { return {p.x(), p.y()}; }

// A distinct location in the triangulation and the live points on it.
struct Site {
  VertexHandle vertex;                     // null while the slot is free
  PointId first = kNone;                   // the smallest live id here, which the output uses
  std::uint32_t count = 0;                 // live points here
  std::uint32_t kept[2] = {kNone, kNone};  // neighbour sites this one keeps
  std::uint32_t mark = 0;                  // the edit that last touched it
  std::uint32_t slot = 0;                  // its entry in that edit's touched list
};

// A site touched by the current edit, with its state before the edit.
struct Touched {
  std::uint32_t site = 0;
  PointId oldFirst = kNone;
  std::uint32_t oldKept[2] = {kNone, kNone};
  std::uint32_t newKept[2] = {kNone, kNone};
  bool firstChanged = false;
  bool deleted = false;
};

using local::Neighbour;

void checkCoordinates(const Point& p, PointId id) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw InputError("cannot move point " + std::to_string(id) + " to a non-finite coordinate");
  if (std::fabs(p.x) > kMaxAbsCoordinate || std::fabs(p.y) > kMaxAbsCoordinate)
    throw InputError("cannot move point " + std::to_string(id) + " beyond ±1e150");
}

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CGAL fills the hole of a removed vertex of degree d > 7 ear by ear, testing each ear
// against every vertex left on the hole: O(d^2) in-circle tests, most of them nearly
// degenerate on points sampled along a curve (whose Delaunay circles touch it at three
// points), so each can need exact arithmetic. A point just off a densely sampled curve
// can have hundreds of neighbours; its removal then took up to 100 ms at 1e6 points.
// From this degree on the hole is filled from a Delaunay triangulation of the hole's
// own vertices instead (O(d log d)).
constexpr std::size_t kHoleTriangulationFrom = 40;

// Removes v from the Delaunay triangulation `tr` when it has at least
// kHoleTriangulationFrom neighbours, none of them infinite, and lives on no upper level
// of a hierarchy (vertex->up() is null); returns false, having changed nothing,
// otherwise. The new faces are the Delaunay triangles of v's link that lie inside the
// hole: each has a circle empty of the remaining points, hence of the link's, and CGAL
// breaks exact co-circularity by the same symbolic perturbation in both triangulations,
// so the result is the triangulation CGAL's own removal gives.
bool removeHighDegree(Level0& tr, VertexHandle v) {
  if (tr.dimension() != 2 || v->up() != VertexHandle()) return false;
  std::vector<VertexHandle> link;
  std::vector<FaceHandle> inner;
  std::vector<std::pair<FaceHandle, int>> outer;  // across link edge (k, k+1), facing in
  auto fc = tr.incident_faces(v), done = fc;
  do {
    const FaceHandle f = fc;
    if (tr.is_infinite(f)) return false;
    const int i = f->index(v);
    link.push_back(f->vertex(Triangulation::ccw(i)));
    inner.push_back(f);
    outer.emplace_back(f->neighbor(i), tr.mirror_index(f, i));
  } while (++fc != done);
  const std::size_t d = link.size();
  if (d < kHoleTriangulationFrom) return false;

  cgal::Triangulation hole;
  std::vector<std::pair<CgalPoint, std::uint32_t>> points;
  points.reserve(d);
  for (std::size_t k = 0; k < d; ++k)
    points.emplace_back(link[k]->point(), static_cast<std::uint32_t>(k));
  hole.insert(points.begin(), points.end());
  if (hole.number_of_vertices() != d || hole.dimension() != 2) return false;

  using HoleFace = cgal::Triangulation::Face_handle;
  const auto linkEdge = [d](std::uint32_t a, std::uint32_t b) {
    return (a + 1) % d == b || (b + 1) % d == a;
  };
  // The faces inside the hole: to the left of each link edge k -> k+1, then every face
  // reached from those without crossing a link edge.
  // A face's info is its place in `faces`, -1 while unreached.
  std::vector<HoleFace> faces;
  for (auto f = hole.all_faces_begin(); f != hole.all_faces_end(); ++f) f->info() = -1;
  std::vector<cgal::Triangulation::Vertex_handle> byLink(d);
  for (auto w = hole.finite_vertices_begin(); w != hole.finite_vertices_end(); ++w)
    byLink[w->info()] = w;
  const auto reach = [&](HoleFace f) {
    if (hole.is_infinite(f) || f->info() >= 0) return true;
    f->info() = static_cast<std::int32_t>(faces.size());
    faces.push_back(f);
    return faces.size() <= d - 2;
  };
  for (std::size_t k = 0; k < d; ++k) {
    HoleFace f;
    int i = 0;
    if (!hole.is_edge(byLink[k], byLink[(k + 1) % d], f, i)) return false;
    // The face with k and k+1 in counterclockwise order lies to the left of k -> k+1.
    if (f->vertex(Triangulation::ccw(i))->info() != k) f = f->neighbor(i);
    if (hole.is_infinite(f) || !reach(f)) return false;
  }
  for (std::size_t next = 0; next < faces.size(); ++next) {
    const HoleFace f = faces[next];
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t a = f->vertex(Triangulation::cw(j))->info();
      const std::uint32_t b = f->vertex(Triangulation::ccw(j))->info();
      if (linkEdge(a, b)) continue;
      if (hole.is_infinite(f->neighbor(j)) || !reach(f->neighbor(j))) return false;
    }
  }
  if (faces.size() != d - 2) return false;

  // Commit: new faces over the link's vertices, glued to each other and to the outside.
  auto& tds = tr.tds();
  std::vector<FaceHandle> created(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const HoleFace f = faces[k];
    created[k] = tds.create_face(link[f->vertex(0)->info()], link[f->vertex(1)->info()],
                                 link[f->vertex(2)->info()]);
  }
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const HoleFace f = faces[k];
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t a = f->vertex(Triangulation::ccw(j))->info();
      const std::uint32_t b = f->vertex(Triangulation::cw(j))->info();
      if (!linkEdge(a, b)) {
        created[k]->set_neighbor(j, created[f->neighbor(j)->info()]);
        continue;
      }
      // Link edge a -> b seen from inside is k -> k+1 with k = a.
      const auto [out, oi] = outer[a];
      created[k]->set_neighbor(j, out);
      out->set_neighbor(oi, created[k]);
    }
  }
  for (std::size_t k = 0; k < d; ++k) link[k]->set_face(outer[k].first);
  for (const FaceHandle f : inner) tds.delete_face(f);
  tds.delete_vertex(v);
  return true;
}

}  // namespace

struct Session::Impl {
  Options options;
  std::unique_ptr<const local::Rule> rule;  // null for a global algorithm
  Triangulation dt;
  std::vector<Site> sites;
  std::vector<std::uint32_t> freeSites;
  std::vector<std::uint32_t> siteOf;  // by id; kNone once removed
  std::vector<Point> position;        // by id, as the caller gave it
  // Sites holding two or more points: their ids, ascending.
  std::unordered_map<std::uint32_t, std::vector<PointId>> shared;
  std::size_t live = 0;
  VertexHandle hint;  // where the last edit happened; point location starts there

  std::uint32_t edit = 0;
  std::vector<Touched> touched;
  std::vector<std::uint64_t> candidates;
  std::vector<Neighbour> neighbours;

  // Local algorithms: every change of an edge's presence since the last changes(), as
  // (edge over ids, +1 added or -1 removed). An edge's entries alternate, so their sum is
  // its net change.
  std::vector<std::pair<std::uint64_t, int>> log;
  // Windowed algorithms (Algorithm::windowReach > 0): the result's edges as each site's
  // neighbour sites (sorted) and its outliers by site, both always current, and what else
  // the last whole run gave (proxy, warnings) while it read whole pieces: then every edit
  // runs the whole algorithm again (recomputeWhole).
  double windowReach = 0;
  std::vector<std::vector<std::uint32_t>> linked;
  std::vector<char> outlier;
  std::optional<Result> wholeRun;
  // The whole run's refusal (reconstruct() threw it), given again by result() and
  // changes() until an edit makes the points acceptable.
  std::optional<InputError> refusal;
  // Bounds on the sites' bounding box (it holds them all) and closest pair (no two are
  // closer), widened by every edit and made exact by every whole run; each site's nearest
  // neighbour is a Delaunay neighbour, so only touched sites' can change. A window cannot
  // see a refusal for a feature too small beside the whole drawing (Algorithm::resolves),
  // so windows are used only where these bounds are far from that limit.
  double boxMinX = 0, boxMaxX = 0, boxMinY = 0, boxMaxY = 0;
  double closestSquare = std::numeric_limits<double>::infinity();
  bool boxEmpty = true;
  // Scratch of the window searches, by site: the searches' marks, each site's distance
  // from the edit in units of the nearest edited site's spacing, its slot in the window.
  std::vector<std::uint32_t> windowMark, searchMark, windowSlot;
  std::vector<double> windowDepth;
  std::uint32_t windowStamp = 0, searchStamp = 0;

  // Global algorithms: the edges as of the last changes().
  std::vector<Edge> reported;
  std::optional<Result> cached;
  EditStats stats;

  // ---- triangulation helpers --------------------------------------------------------

  // Locates p by walking from `from`'s face when given (a nearby vertex), else through the
  // hierarchy.
  FaceHandle locate(const CgalPoint& p, VertexHandle from, Triangulation::Locate_type& type,
                    int& index) const {
    if (from == VertexHandle()) return dt.locate(p, type, index);
    return static_cast<const Level0&>(dt).locate(p, type, index, from->face());
  }

  template <class Visit>
  void forEachNeighbour(VertexHandle v, Visit&& visit) const {
    if (dt.dimension() < 1) return;
    auto c = dt.incident_vertices(v), done = c;
    if (c == nullptr) return;
    do {
      if (!dt.is_infinite(c)) visit(VertexHandle(c));
    } while (++c != done);
  }

  // ---- edits --------------------------------------------------------------------------

  void beginEdit() {
    if (++edit == 0) {  // wrapped: forget every mark
      for (Site& s : sites) s.mark = 0;
      edit = 1;
    }
    touched.clear();
  }

  Touched& touch(std::uint32_t s) {
    Site& site = sites[s];
    if (site.mark != edit) {
      site.mark = edit;
      site.slot = static_cast<std::uint32_t>(touched.size());
      Touched t;
      t.site = s;
      t.oldFirst = site.first;
      t.oldKept[0] = site.kept[0];
      t.oldKept[1] = site.kept[1];
      touched.push_back(t);
    }
    return touched[site.slot];
  }

  void touchNeighbours(VertexHandle v) {
    forEachNeighbour(v, [&](VertexHandle w) { touch(w->info()); });
  }

  std::uint32_t newSite(VertexHandle v, PointId id) {
    std::uint32_t s;
    if (freeSites.empty()) {
      s = static_cast<std::uint32_t>(sites.size());
      sites.emplace_back();
    } else {
      s = freeSites.back();
      freeSites.pop_back();
    }
    Site& site = sites[s];
    site = Site{};
    site.vertex = v;
    site.first = id;
    site.count = 1;
    v->info() = s;
    siteOf[id] = s;
    touch(s).oldFirst = kNone;
    touchNeighbours(v);
    return s;
  }

  // The smallest id of site s changed: its edges are renamed. No decision changes, as the
  // rules break ties by coordinates.
  void renameSite(std::uint32_t s, PointId first) {
    touch(s).firstChanged = true;
    sites[s].first = first;
  }

  void addToSite(std::uint32_t s, PointId id) {
    Site& site = sites[s];
    siteOf[id] = s;
    std::vector<PointId>& ids = shared[s];
    if (ids.empty()) ids.push_back(site.first);
    ids.insert(std::upper_bound(ids.begin(), ids.end(), id), id);
    ++site.count;
    if (id < site.first) renameSite(s, id);
  }

  void deleteSite(std::uint32_t s) {
    const VertexHandle v = sites[s].vertex;
    touch(s).deleted = true;
    touchNeighbours(v);
    if (hint == v) {
      hint = VertexHandle();
      forEachNeighbour(v, [&](VertexHandle w) { hint = w; });
    }
    if (!removeHighDegree(static_cast<Level0&>(dt), v)) dt.remove(v);
    sites[s].vertex = VertexHandle();
    sites[s].count = 0;
  }

  // Takes id off its site (deleting the site if it was the last point there).
  void detach(PointId id) {
    const std::uint32_t s = siteOf[id];
    siteOf[id] = kNone;
    Site& site = sites[s];
    if (site.count == 1) {
      deleteSite(s);
      return;
    }
    auto entry = shared.find(s);
    std::vector<PointId>& ids = entry->second;
    ids.erase(std::lower_bound(ids.begin(), ids.end(), id));
    --site.count;
    const PointId first = ids.front();
    if (ids.size() == 1) shared.erase(entry);
    if (id == site.first) renameSite(s, first);
  }

  // Puts id at p: on the site already there, or on a new vertex. `near` is a vertex close
  // to p, or null.
  void attach(PointId id, const Point& p, VertexHandle near) {
    const CgalPoint cp(p.x, p.y);
    Triangulation::Locate_type type;
    int index = 0;
    const FaceHandle face = locate(cp, near, type, index);
    if (type == Triangulation::VERTEX) {
      // In dimension 0 locate() names no face; the one vertex is the match.
      const VertexHandle v =
          face == FaceHandle() ? dt.finite_vertices_begin() : face->vertex(index);
      addToSite(v->info(), id);
      hint = v;
      return;
    }
    const VertexHandle v = dt.insert(cp, type, face, index);
    newSite(v, id);
    hint = v;
  }

  // Whether the triangulation (dimension below 2) and every point of the batch lie on one
  // line, by CGAL's exact orientation test; stops at the first point off it.
  bool collinearWithLine(const std::vector<Point>& points) const {
    if (dt.dimension() == 2) return false;
    std::vector<CgalPoint> line;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end() && line.size() < 2; ++v)
      line.push_back(v->point());
    const auto orientation = cgal::Kernel().orientation_2_object();
    for (const Point& p : points) {
      const CgalPoint cp(p.x, p.y);
      if (line.size() < 2) {
        if (line.empty() || line[0] != cp) line.push_back(cp);
      } else if (orientation(line[0], line[1], cp) != CGAL::COLLINEAR) {
        return false;
      }
    }
    return true;
  }

  void insertAll(const std::vector<Point>& points, PointId base) {
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (collinearWithLine(points)) {
      // CGAL locates a point on a line by scanning its edges unless the point lies past an
      // end. In lexicographic order (the order along the line) each point of a batch lies
      // past the end of what is already in, so a collinear load is O(n log n), not O(n^2).
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return pointLess(points[a], points[b]); });
    } else if (points.size() >= kSpatialSortFrom) {
      std::vector<CgalPoint> cps;
      cps.reserve(points.size());
      for (const Point& p : points) cps.emplace_back(p.x, p.y);
      using Map = CGAL::Pointer_property_map<CgalPoint>::type;
      using Traits = CGAL::Spatial_sort_traits_adapter_2<cgal::Kernel, Map>;
      CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(cps)));
    }
    // The first point is located through the hierarchy, each next one from its predecessor.
    hint = VertexHandle();
    for (const std::size_t i : order) attach(base + static_cast<PointId>(i), points[i], hint);
  }

  void movePoint(PointId id, const Point& to) {
    const std::uint32_t s = siteOf[id];
    const VertexHandle v = sites[s].vertex;
    const CgalPoint cp(to.x, to.y);
    Triangulation::Locate_type type;
    int index = 0;
    locate(cp, v, type, index);
    if (type == Triangulation::VERTEX || sites[s].count > 1) {
      // Onto another point, or away from points that stay: the id changes site. If its
      // site goes, deleteSite() moves the hint to a neighbour.
      hint = v;
      detach(id);
      attach(id, to, hint);
      return;
    }
    touch(s);
    touchNeighbours(v);
    dt.move_if_no_collision(v, cp);  // no collision: the target is not a vertex
    touchNeighbours(v);
    hint = v;
  }

  // ---- decisions ----------------------------------------------------------------------

  // The rules compare lengths in scaled form (core/scaled_length.hpp), so they decide as
  // reconstruct() does in its power-of-two frame at any scale of the neighbourhood.
  local::Kept decide(std::uint32_t s) {
    const VertexHandle v = sites[s].vertex;
    const Point at = toPoint(v->point());
    neighbours.clear();
    forEachNeighbour(v, [&](VertexHandle w) {
      neighbours.push_back({toPoint(w->point()), w->info()});
    });
    return rule->keep(at, neighbours);
  }

  const std::uint32_t* keptBy(std::uint32_t s, bool before) const {
    const Site& site = sites[s];
    if (site.mark != edit) return site.kept;
    const Touched& t = touched[site.slot];
    return before ? t.oldKept : t.newKept;
  }

  bool present(std::uint32_t a, std::uint32_t b, bool before) const {
    const std::uint32_t* ka = keptBy(a, before);
    const std::uint32_t* kb = keptBy(b, before);
    return ka[0] == b || ka[1] == b || kb[0] == a || kb[1] == a;
  }

  PointId firstBefore(std::uint32_t s) const {
    const Site& site = sites[s];
    return site.mark == edit ? touched[site.slot].oldFirst : site.first;
  }

  // Sums each edge's entries, dropping the edges whose changes cancelled.
  void compactLog() {
    std::sort(log.begin(), log.end());
    std::size_t out = 0;
    for (std::size_t i = 0; i < log.size();) {
      std::size_t j = i;
      int sum = 0;
      for (; j < log.size() && log[j].first == log[i].first; ++j) sum += log[j].second;
      if (sum != 0) log[out++] = {log[i].first, sum};
      i = j;
    }
    log.resize(out);
  }

  void finishEdit() {
    std::size_t decided = 0;
    if (rule) {
      for (Touched& t : touched) {
        if (t.deleted) continue;
        const local::Kept k = decide(t.site);
        for (int i = 0; i < k.count; ++i) t.newKept[i] = k.payload[i];
        ++decided;
      }
      candidates.clear();
      for (const Touched& t : touched) {
        for (const std::uint32_t* kept : {t.oldKept, t.newKept}) {
          for (int i = 0; i < 2; ++i)
            if (kept[i] != kNone) candidates.push_back(edgeKey(t.site, kept[i]));
        }
        if (t.firstChanged && !t.deleted) {
          forEachNeighbour(sites[t.site].vertex, [&](VertexHandle w) {
            candidates.push_back(edgeKey(t.site, w->info()));
          });
        }
      }
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      for (const std::uint64_t key : candidates) {
        const auto [a, b] = keyEdge(key);
        if (present(a, b, true)) log.emplace_back(edgeKey(firstBefore(a), firstBefore(b)), -1);
        if (present(a, b, false)) log.emplace_back(edgeKey(sites[a].first, sites[b].first), +1);
      }
      // Bounded memory for a caller that never asks for changes.
      if (log.size() > 4 * (live + 1024)) compactLog();
      for (const Touched& t : touched) {
        sites[t.site].kept[0] = t.newKept[0];
        sites[t.site].kept[1] = t.newKept[1];
      }
    }
    stats.recomputedVertices = decided;
    if (windowed()) finishWindowedEdit();
    for (const Touched& t : touched) {
      if (!t.deleted) continue;
      sites[t.site] = Site{};
      freeSites.push_back(t.site);
    }
    touched.clear();
    cached.reset();
    stats.incremental = rule != nullptr || (windowed() && !wholeRun);
  }

  // ---- windowed algorithms ------------------------------------------------------------
  //
  // An edit changes the result only within a few spacings of the sites it touched
  // (Algorithm::windowReach), unless some decision read whole pieces, which the algorithm
  // flags. So the algorithm runs on the sites within windowReach spacings of the edit: the
  // inner third of that window takes the window's edges, and the middle third must agree
  // with the edges the session had there, or the window is doubled (twice) and then the
  // whole algorithm runs. The middle third is where what the edit changed would show if it
  // reached further than the inner third, and where the window's own cut-off edge would
  // show if it reached in further than the outer third. The whole algorithm also runs when
  // the window would hold half the sites, or the window's run or the last whole run read
  // whole pieces.

  bool windowed() const { return windowReach > 0; }

  void growSiteArrays() {
    const std::size_t n = sites.size();
    if (linked.size() >= n) return;
    linked.resize(n), outlier.resize(n, 0);
    windowMark.resize(n, 0), searchMark.resize(n, 0), windowSlot.resize(n, 0);
    windowDepth.resize(n, 0);
  }

  bool liveSite(std::uint32_t s) const { return sites[s].vertex != VertexHandle(); }

  void logLink(std::uint32_t a, std::uint32_t b, int delta) {
    log.emplace_back(edgeKey(sites[a].first, sites[b].first), delta);
  }

  static void unlinkOne(std::vector<std::uint32_t>& list, std::uint32_t s) {
    const auto at = std::lower_bound(list.begin(), list.end(), s);
    if (at != list.end() && *at == s) list.erase(at);
  }

  // Takes `next` (sorted) as site v's neighbours, logging each edge that comes or goes
  // from its smaller end (the lists are symmetric, so each edge once).
  void setLinks(std::uint32_t v, std::vector<std::uint32_t>& next) {
    std::vector<std::uint32_t> gone, come;
    std::set_difference(linked[v].begin(), linked[v].end(), next.begin(), next.end(),
                        std::back_inserter(gone));
    std::set_difference(next.begin(), next.end(), linked[v].begin(), linked[v].end(),
                        std::back_inserter(come));
    for (const std::uint32_t w : gone)
      if (v < w) logLink(v, w, -1);
    for (const std::uint32_t w : come)
      if (v < w) logLink(v, w, +1);
    linked[v].swap(next);
  }

  // Replaces every live site's neighbours by `next`, logging the difference.
  void relink(std::vector<std::vector<std::uint32_t>>& next) {
    for (std::uint32_t v = 0; v < sites.size(); ++v)
      if (liveSite(v)) setLinks(v, next[v]);
  }

  // Numbers `part` (sites) in ascending order of their names, as reconstruct() on the
  // session's points would number them, sets windowSlot of each, and returns their points.
  std::vector<Point> numberByName(std::vector<std::uint32_t>& part) {
    std::sort(part.begin(), part.end(),
              [&](std::uint32_t a, std::uint32_t b) { return sites[a].first < sites[b].first; });
    std::vector<Point> points;
    points.reserve(part.size());
    for (std::uint32_t k = 0; k < part.size(); ++k) {
      points.push_back(toPoint(sites[part[k]].vertex->point()));
      windowSlot[part[k]] = k;
    }
    return points;
  }

  // The run's output over `part` (numbered by numberByName) as each site's neighbours
  // (sites, sorted) and outlier flag, by slot.
  void linksOf(const AlgorithmOutput& out, const std::vector<std::uint32_t>& part,
               std::vector<std::vector<std::uint32_t>>& next, std::vector<char>& strays) {
    next.assign(part.size(), {});
    strays.assign(part.size(), 0);
    for (const auto& [a, b] : out.edges) {
      if (a == b) continue;
      next[a].push_back(part[b]), next[b].push_back(part[a]);
    }
    for (const std::uint32_t i : out.outliers) strays[i] = 1;
    for (auto& list : next) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  // Runs the algorithm on `window` (sites) and the Delaunay edges among them. Fills each
  // window site's neighbours and outlier flag (linksOf); false when a decision read whole
  // pieces.
  bool runOn(std::vector<std::uint32_t>& window, std::vector<std::vector<std::uint32_t>>& next,
             std::vector<char>& strays) {
    std::vector<Point> points = numberByName(window);
    std::vector<Edge> edges;
    for (std::uint32_t k = 0; k < window.size(); ++k)
      forEachNeighbour(sites[window[k]].vertex, [&](VertexHandle w) {
        const std::uint32_t u = w->info();
        if (windowMark[u] == windowStamp && windowSlot[u] > k) edges.emplace_back(k, windowSlot[u]);
      });
    const AlgorithmOutput out = runOnPart(points, std::move(edges), options);
    if (out.readsWholePieces) return false;
    linksOf(out, window, next, strays);
    return true;
  }

  // Runs the algorithm on all live points, duplicates included, as reconstruct() would be
  // run on them, so that a refusal names the same points.
  void recomputeWhole() {
    countAll();
    if (dt.dimension() == 2 && farFromResolutionLimit()) {
      recomputeOnTriangulation();
      return;
    }
    const std::vector<PointId> ids = liveIds();
    std::vector<Point> points;
    points.reserve(ids.size());
    for (const PointId id : ids) points.push_back(position[id]);
    bool readsWholePieces = false;
    Result r;
    try {
      r = reconstructFlagged(points, options, readsWholePieces);
    } catch (const InputError& e) {
      refusal = e;
      wholeRun.reset();
      stats.recomputedVertices = ids.size();
      return;
    }
    refusal.reset();
    std::vector<std::vector<std::uint32_t>> next(sites.size());
    std::vector<char> strays(sites.size(), 0);
    for (const auto& [a, b] : r.edges) {
      const std::uint32_t p = siteOf[ids[a]], q = siteOf[ids[b]];
      next[p].push_back(q), next[q].push_back(p);
    }
    for (auto& list : next) std::sort(list.begin(), list.end());
    for (const std::uint32_t i : r.outliers) strays[siteOf[ids[i]]] = 1;
    relink(next);
    outlier.swap(strays);
    if (readsWholePieces) {
      for (Edge& e : r.graphEdges) e = {ids[e.first], ids[e.second]};
      wholeRun = std::move(r);
    } else {
      wholeRun.reset();
    }
    stats.recomputedVertices = ids.size();
  }

  // The whole run on the session's own triangulation, which is the one reconstruct()
  // builds for these points (the tests check the two agree), so it is not built again.
  // Only far from the resolution limit, where reconstruct() cannot refuse the points.
  void recomputeOnTriangulation() {
    refusal.reset();
    std::vector<std::uint32_t> all;
    all.reserve(dt.number_of_vertices());
    for (std::uint32_t s = 0; s < sites.size(); ++s)
      if (liveSite(s)) all.push_back(s);
    std::vector<Point> points = numberByName(all);
    std::vector<Edge> edges;
    edges.reserve(3 * all.size());
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      const std::uint32_t a = windowSlot[e->first->vertex(Triangulation::cw(e->second))->info()];
      const std::uint32_t b = windowSlot[e->first->vertex(Triangulation::ccw(e->second))->info()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    AlgorithmOutput out = runOnPart(points, std::move(edges), options);
    std::vector<std::vector<std::uint32_t>> next;
    std::vector<char> strays;
    linksOf(out, all, next, strays);
    for (std::uint32_t k = 0; k < all.size(); ++k) {
      setLinks(all[k], next[k]);
      outlier[all[k]] = strays[k];
    }
    if (out.readsWholePieces) {
      Result extras;
      for (const auto& [a, b] : out.graphEdges) {
        const PointId p = sites[all[a]].first, q = sites[all[b]].first;
        if (p != q) extras.graphEdges.emplace_back(std::min(p, q), std::max(p, q));
      }
      std::sort(extras.graphEdges.begin(), extras.graphEdges.end());
      extras.graphEdges.erase(std::unique(extras.graphEdges.begin(), extras.graphEdges.end()),
                              extras.graphEdges.end());
      extras.proxyPoints = std::move(out.proxyPoints);
      extras.proxyEdges = std::move(out.proxyEdges);
      extras.warnings = std::move(out.warnings);
      wholeRun = std::move(extras);
    } else {
      wholeRun.reset();
    }
    stats.recomputedVertices = all.size();
  }

  // Widens the bounds by site s.
  void countSite(std::uint32_t s) {
    const CgalPoint& p = sites[s].vertex->point();
    if (boxEmpty) boxMinX = boxMaxX = p.x(), boxMinY = boxMaxY = p.y(), boxEmpty = false;
    boxMinX = std::min(boxMinX, p.x()), boxMaxX = std::max(boxMaxX, p.x());
    boxMinY = std::min(boxMinY, p.y()), boxMaxY = std::max(boxMaxY, p.y());
    forEachNeighbour(sites[s].vertex, [&](VertexHandle w) {
      closestSquare = std::min(closestSquare, CGAL::squared_distance(p, w->point()));
    });
  }

  void countTouched() {
    for (const Touched& t : touched)
      if (liveSite(t.site)) countSite(t.site);
  }

  void countAll() {
    boxEmpty = true;
    closestSquare = std::numeric_limits<double>::infinity();
    for (std::uint32_t s = 0; s < sites.size(); ++s)
      if (liveSite(s)) countSite(s);
  }

  // Whether the bounds are far enough from the smallest feature the algorithm resolves
  // beside the bounding box that no window can miss a refusal: 1e10 times. The square
  // underflows to 0 only further below, which counts as too close.
  bool farFromResolutionLimit() const {
    if (boxEmpty) return true;
    const double side = std::max(boxMaxX - boxMinX, boxMaxY - boxMinY);
    return std::sqrt(closestSquare) >= 1e10 * checkedAlgorithm(options).resolves * side;
  }

  // The length that scales the window around edited site s: its nearest Delaunay
  // neighbour's distance or its longest edge in the result, whichever is longer.
  double windowUnit(std::uint32_t s) const {
    const CgalPoint& p = sites[s].vertex->point();
    double nearest = std::numeric_limits<double>::infinity(), longest = 0;
    forEachNeighbour(sites[s].vertex, [&](VertexHandle w) {
      nearest = std::min(nearest, CGAL::squared_distance(p, w->point()));
    });
    for (const std::uint32_t w : linked[s])
      longest = std::max(longest, CGAL::squared_distance(p, sites[w].vertex->point()));
    return std::sqrt(std::max(std::isinf(nearest) ? 0 : nearest, longest));
  }

  // The sites within `reach` units of an edited one, each with its depth: its distance
  // from the nearest edited site d in units of d's windowUnit. The points inside a disk
  // are connected by Delaunay edges inside it, so one search from all edited sites that
  // expands only sites inside some disk finds every site of the union. Empty when the
  // window would hold half the sites or more.
  std::vector<std::uint32_t> windowAround(const std::vector<std::uint32_t>& edited, double reach) {
    std::vector<std::uint32_t> window;
    std::vector<CgalPoint> centres;
    std::vector<double> units;
    for (const std::uint32_t d : edited) {
      centres.push_back(sites[d].vertex->point());
      units.push_back(windowUnit(d));
    }
    const std::size_t most = dt.number_of_vertices() / 2;
    if (++windowStamp == 0) std::fill(windowMark.begin(), windowMark.end(), 0), windowStamp = 1;
    if (++searchStamp == 0) std::fill(searchMark.begin(), searchMark.end(), 0), searchStamp = 1;
    std::vector<std::uint32_t> queue(edited);
    for (const std::uint32_t d : edited) searchMark[d] = searchStamp;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const std::uint32_t v = queue[k];
      const CgalPoint& p = sites[v].vertex->point();
      double depth = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < centres.size(); ++c) {
        if (v == edited[c]) depth = 0;
        if (units[c] > 0)
          depth = std::min(depth, std::sqrt(CGAL::squared_distance(centres[c], p)) / units[c]);
      }
      if (depth > reach) continue;
      windowMark[v] = windowStamp, windowDepth[v] = depth;
      window.push_back(v);
      if (window.size() >= most) return {};
      forEachNeighbour(sites[v].vertex, [&](VertexHandle w) {
        const std::uint32_t u = w->info();
        if (searchMark[u] != searchStamp) searchMark[u] = searchStamp, queue.push_back(u);
      });
    }
    return window;
  }

  // Updates the result from a window around the edited sites; false when that cannot be
  // done, having changed nothing.
  bool updateFromWindow(const std::vector<std::uint32_t>& edited, double reach) {
    std::vector<std::uint32_t> window = windowAround(edited, reach);
    if (window.empty()) return false;
    const double inner = reach / 3, middle = 2 * reach / 3;
    std::vector<std::vector<std::uint32_t>> next;
    std::vector<char> strays;
    if (!runOn(window, next, strays)) return false;
    auto depthOf = [&](std::uint32_t w) {
      return windowMark[w] == windowStamp ? windowDepth[w] : reach + 1;
    };
    for (std::uint32_t k = 0; k < window.size(); ++k) {
      const std::uint32_t v = window[k];
      const double depth = windowDepth[v];
      if (depth <= inner) {
        for (const auto* list : {&linked[v], &next[k]})
          for (const std::uint32_t w : *list)
            if (depthOf(w) > middle) return false;
      } else if (depth <= middle) {
        if (next[k] != linked[v] || strays[k] != outlier[v]) return false;
      }
    }
    for (std::uint32_t k = 0; k < window.size(); ++k) {
      const std::uint32_t v = window[k];
      if (windowDepth[v] > inner) continue;
      setLinks(v, next[k]);
      outlier[v] = strays[k];
    }
    stats.recomputedVertices = window.size();
    return true;
  }

  void finishWindowedEdit() {
    growSiteArrays();
    std::vector<std::uint32_t> edited;
    // The edges of deleted sites go, under the names the caller was told.
    for (const Touched& t : touched) {
      if (!t.deleted) continue;
      for (const std::uint32_t w : linked[t.site]) {
        log.emplace_back(edgeKey(firstBefore(t.site), firstBefore(w)), -1);
        unlinkOne(linked[w], t.site);
        edited.push_back(w);
      }
      linked[t.site].clear();
      outlier[t.site] = 0;
    }
    // A renamed site's edges are told again under its new name (once for an edge between
    // two renamed sites).
    auto renamed = [&](std::uint32_t s) {
      const Site& site = sites[s];
      return site.mark == edit && touched[site.slot].firstChanged && !touched[site.slot].deleted;
    };
    for (const Touched& t : touched) {
      if (t.deleted || !t.firstChanged) continue;
      for (const std::uint32_t w : linked[t.site]) {
        if (renamed(w) && w < t.site) continue;
        log.emplace_back(edgeKey(firstBefore(t.site), firstBefore(w)), -1);
        logLink(t.site, w, +1);
      }
    }
    // Renames change no decision (ties are broken by coordinates); the other touched sites,
    // and their neighbours in the result, may change.
    for (const Touched& t : touched) {
      if (t.deleted) continue;
      edited.push_back(t.site);
      edited.insert(edited.end(), linked[t.site].begin(), linked[t.site].end());
    }
    std::sort(edited.begin(), edited.end());
    edited.erase(std::unique(edited.begin(), edited.end()), edited.end());
    edited.erase(
        std::remove_if(edited.begin(), edited.end(), [&](std::uint32_t s) { return !liveSite(s); }),
        edited.end());
    // An edit of many sites (a batch insert, say) is cheaper run whole at once (which
    // measures the bounds afresh). Points all on a line are run whole too: the batch run
    // takes them as a line.
    bool many = 8 * edited.size() >= dt.number_of_vertices() || refusal || dt.dimension() < 2;
    if (!many) countTouched(), many = !farFromResolutionLimit();
    bool done = edited.empty() && !wholeRun;
    for (double reach = windowReach; !done && !many && !wholeRun && reach <= 4 * windowReach;
         reach *= 2)
      done = updateFromWindow(edited, reach);
    if (!done) recomputeWhole();
    if (log.size() > 4 * (live + 1024)) compactLog();
  }

  // The windowed algorithm's edges over ids, sorted.
  std::vector<Edge> linkedEdges() const {
    std::vector<Edge> edges;
    for (std::uint32_t v = 0; v < linked.size() && v < sites.size(); ++v)
      for (const std::uint32_t w : linked[v])
        if (v < w) {
          const PointId a = sites[v].first, b = sites[w].first;
          edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    return edges;
  }

  // The edges as of the last changes(): the current ones less the changes not handed out.
  std::vector<Edge> toldEdges() {
    if (!rule && !windowed()) return reported;
    const std::vector<Edge> now = rule ? localEdges() : linkedEdges();
    std::vector<Edge> added, removed;
    compactLog();
    for (const auto& [key, delta] : log) (delta > 0 ? added : removed).push_back(keyEdge(key));
    std::sort(added.begin(), added.end());
    std::sort(removed.begin(), removed.end());
    std::vector<Edge> withoutAdded, told;
    std::set_difference(now.begin(), now.end(), added.begin(), added.end(),
                        std::back_inserter(withoutAdded));
    std::set_union(withoutAdded.begin(), withoutAdded.end(), removed.begin(), removed.end(),
                   std::back_inserter(told));
    return told;
  }

  // Sets the log to the difference between the current edges and `told`.
  void logAgainst(const std::vector<Edge>& now, const std::vector<Edge>& told) {
    std::vector<Edge> added, removed;
    std::set_difference(now.begin(), now.end(), told.begin(), told.end(),
                        std::back_inserter(added));
    std::set_difference(told.begin(), told.end(), now.begin(), now.end(),
                        std::back_inserter(removed));
    log.clear();
    for (const Edge& e : added) log.emplace_back(edgeKey(e.first, e.second), +1);
    for (const Edge& e : removed) log.emplace_back(edgeKey(e.first, e.second), -1);
  }

  // ---- whole results --------------------------------------------------------------------

  // The local algorithm's edges over ids, sorted.
  std::vector<Edge> localEdges() const {
    std::vector<Edge> edges;
    edges.reserve(sites.size() + sites.size() / 4);
    for (const Site& site : sites) {
      if (site.vertex == VertexHandle()) continue;
      for (const std::uint32_t k : site.kept) {
        if (k == kNone) continue;
        const PointId a = site.first, b = sites[k].first;
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
  }

  void decideAll() {
    for (Site& site : sites) {
      if (site.vertex == VertexHandle()) continue;
      const local::Kept k = decide(site.vertex->info());
      site.kept[0] = k.count > 0 ? k.payload[0] : kNone;
      site.kept[1] = k.count > 1 ? k.payload[1] : kNone;
    }
  }

  std::vector<PointId> liveIds() const {
    std::vector<PointId> out;
    out.reserve(live);
    for (PointId id = 0; id < siteOf.size(); ++id)
      if (siteOf[id] != kNone) out.push_back(id);
    return out;
  }

  Result computeResult() const {
    const auto started = Clock::now();
    Result out;
    if (rule || windowed()) {
      out.edges = rule ? localEdges() : linkedEdges();
      out.polylines = extractPolylines(siteOf.size(), out.edges);
      out.stats.points = live;
      out.stats.duplicatesMerged = live - dt.number_of_vertices();
      for (std::uint32_t s = 0; s < outlier.size() && !rule; ++s)
        if (outlier[s] && liveSite(s)) out.outliers.push_back(sites[s].first);
      std::sort(out.outliers.begin(), out.outliers.end());
      if (wholeRun && !rule) {
        out.graphEdges = wholeRun->graphEdges;
        std::sort(out.graphEdges.begin(), out.graphEdges.end());
        out.proxyPoints = wholeRun->proxyPoints;
        out.proxyEdges = wholeRun->proxyEdges;
        out.warnings = wholeRun->warnings;
      }
    } else {
      const std::vector<PointId> ids = liveIds();
      std::vector<Point> points;
      points.reserve(ids.size());
      for (const PointId id : ids) points.push_back(position[id]);
      out = reconstruct(points, options);
      // Ascending ids keep sorted edges sorted.
      for (Edge& e : out.edges) e = {ids[e.first], ids[e.second]};
      for (Edge& e : out.graphEdges) e = {ids[e.first], ids[e.second]};
      for (Polyline& line : out.polylines)
        for (std::uint32_t& i : line.indices) i = ids[i];
    }
    out.stats.edges = out.edges.size();
    out.stats.curves = out.polylines.size();
    out.stats.milliseconds = millisecondsSince(started);
    return out;
  }

  const Result& currentResult() {
    if (refusal && !rule && windowed()) throw *refusal;
    if (!cached) cached = computeResult();
    return *cached;
  }
};

Session::Session(const Options& options) : impl_(std::make_unique<Impl>()) {
  const Algorithm& algorithm = checkedAlgorithm(options);
  impl_->options = options;
  impl_->rule = local::localRule(options);
  impl_->windowReach = impl_->rule ? 0 : algorithm.windowReach;
  impl_->stats.incremental = impl_->rule != nullptr || impl_->windowed();
}

Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

std::vector<PointId> Session::insert(const std::vector<Point>& points) {
  Impl& s = *impl_;
  validatePoints(points);
  if (s.live + points.size() > kMaxPoints) {
    throw InputError("too many points: " + std::to_string(s.live + points.size()) +
                     " (the limit is " + std::to_string(kMaxPoints) + ")");
  }
  if (points.size() >= kNone - s.siteOf.size())
    throw Error("this session has used up its point ids; start a new one");
  const auto started = Clock::now();
  const PointId base = static_cast<PointId>(s.siteOf.size());
  s.siteOf.resize(base + points.size(), kNone);
  s.position.insert(s.position.end(), points.begin(), points.end());
  s.live += points.size();
  s.beginEdit();
  s.insertAll(points, base);
  s.finishEdit();
  std::vector<PointId> ids(points.size());
  std::iota(ids.begin(), ids.end(), base);
  s.stats.milliseconds = millisecondsSince(started);
  return ids;
}

void Session::move(PointId id, const Point& to) {
  Impl& s = *impl_;
  if (!contains(id)) throw Error("no point with id " + std::to_string(id));
  checkCoordinates(to, id);
  const auto started = Clock::now();
  const Point from = s.position[id];
  s.position[id] = to;
  s.beginEdit();
  if (from.x != to.x || from.y != to.y) s.movePoint(id, to);
  s.finishEdit();
  s.stats.milliseconds = millisecondsSince(started);
}

void Session::remove(const std::vector<PointId>& ids) {
  Impl& s = *impl_;
  std::vector<PointId> sorted(ids);
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (!contains(sorted[i])) throw Error("no point with id " + std::to_string(sorted[i]));
    if (i > 0 && sorted[i] == sorted[i - 1])
      throw Error("point " + std::to_string(sorted[i]) + " is listed twice");
  }
  const auto started = Clock::now();
  s.beginEdit();
  for (const PointId id : ids) s.detach(id);
  s.live -= ids.size();
  s.finishEdit();
  s.stats.milliseconds = millisecondsSince(started);
}

void Session::setOptions(const Options& options) {
  Impl& s = *impl_;
  const Algorithm& algorithm = checkedAlgorithm(options);
  const auto started = Clock::now();
  std::unique_ptr<const local::Rule> next = local::localRule(options);
  if (s.rule && next) {
    // Re-decide everything under the new rule; the edit machinery reports the difference.
    s.rule = std::move(next);
    s.beginEdit();
    for (std::uint32_t site = 0; site < s.sites.size(); ++site)
      if (s.sites[site].vertex != VertexHandle()) s.touch(site);
    s.finishEdit();
  } else {
    // Any other switch: compute the new result whole and report it against what the
    // caller was told.
    const std::vector<Edge> told = s.toldEdges();
    s.options = options;
    s.rule = std::move(next);
    s.windowReach = s.rule ? 0 : algorithm.windowReach;
    for (Site& site : s.sites) site.kept[0] = site.kept[1] = kNone;
    s.linked.assign(s.sites.size(), {});
    s.outlier.assign(s.sites.size(), 0);
    s.wholeRun.reset();
    s.refusal.reset();
    s.reported.clear();
    s.log.clear();
    s.stats.recomputedVertices = 0;
    if (s.rule) {
      s.decideAll();
      s.logAgainst(s.localEdges(), told);
      s.stats.recomputedVertices = s.dt.number_of_vertices();
    } else if (s.windowed()) {
      s.growSiteArrays();
      s.recomputeWhole();
      s.logAgainst(s.linkedEdges(), told);
    } else {
      s.reported = told;
    }
  }
  s.options = options;
  s.cached.reset();
  s.stats.incremental = s.rule != nullptr || (s.windowed() && !s.wholeRun);
  s.stats.milliseconds = millisecondsSince(started);
}

const Options& Session::options() const { return impl_->options; }
bool Session::incremental() const { return impl_->rule != nullptr || impl_->windowed(); }
std::size_t Session::size() const { return impl_->live; }
PointId Session::idBound() const { return static_cast<PointId>(impl_->siteOf.size()); }

bool Session::contains(PointId id) const {
  return id < impl_->siteOf.size() && impl_->siteOf[id] != kNone;
}

Point Session::point(PointId id) const {
  if (!contains(id)) throw Error("no point with id " + std::to_string(id));
  return impl_->position[id];
}

std::vector<PointId> Session::ids() const { return impl_->liveIds(); }

Result Session::result() { return impl_->currentResult(); }

EdgeChanges Session::changes() {
  Impl& s = *impl_;
  EdgeChanges out;
  if (s.windowed() && s.refusal) throw *s.refusal;
  if (s.rule || s.windowed()) {
    s.compactLog();
    for (const auto& [key, delta] : s.log)
      (delta > 0 ? out.added : out.removed).push_back(keyEdge(key));
    s.log.clear();
    return out;  // sorted, as keys order like edges
  }
  const std::vector<Edge>& now = s.currentResult().edges;
  std::set_difference(now.begin(), now.end(), s.reported.begin(), s.reported.end(),
                      std::back_inserter(out.added));
  std::set_difference(s.reported.begin(), s.reported.end(), now.begin(), now.end(),
                      std::back_inserter(out.removed));
  s.reported = now;
  return out;
}

std::vector<Edge> Session::delaunayEdges() const {
  const Impl& s = *impl_;
  std::vector<Edge> edges;
  edges.reserve(3 * s.dt.number_of_vertices());
  for (auto e = s.dt.finite_edges_begin(); e != s.dt.finite_edges_end(); ++e) {
    const PointId a = s.sites[e->first->vertex(Triangulation::cw(e->second))->info()].first;
    const PointId b = s.sites[e->first->vertex(Triangulation::ccw(e->second))->info()].first;
    edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

const EditStats& Session::lastEdit() const { return impl_->stats; }

}  // namespace recurve
