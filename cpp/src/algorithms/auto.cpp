// auto: a reconstruction that needs no choices. It runs the clean-sample rule, then asks,
// region by region, whether noise broke that rule's result, and reorders only those
// regions along a denoised proxy (docs/auto.md explains each rule with its figures).
//  - Clean rule: the SIG graph of Delaunay edges, with degree reduction at corners and
//    junctions, and a curve end joined on only where the spheres of influence of both
//    samples touch. Open curves keep their ends: the reach comes from the local spacing,
//    so no δ is needed.
//  - Crossings: where two curves cross at a shared sample, degree reduction keeps one pass
//    through it and joins the other curve around it; joinCrossings puts that pass back.
//  - Noisy regions: the pieces of that result with a zigzagging or very short end (see
//    noisy_order.hpp). Their samples are ordered along the coarse curve through cluster
//    centroids, at the smallest cluster radius whose coarse curve is itself clean.
// Every output edge joins two original samples, so the result interpolates them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include <boost/pending/disjoint_sets.hpp>

#include "algorithms/algorithm.hpp"
#include "algorithms/crossings.hpp"
#include "algorithms/noisy_order.hpp"
#include "algorithms/sig/sig_graph.hpp"
#include "algorithms/stray_points.hpp"

namespace recurve {
namespace {

// How far, in local spacings, an edit can change the result when no decision reads a
// whole piece (AlgorithmOutput::readsWholePieces): the rules look at a sample's Delaunay
// neighbours, their neighbours (crossings, caps) and chains of degree decisions at corners
// and crossings, a few spacings in all. A Session checks each window against the result
// it had (session.cpp) and widens it where that was not enough.
constexpr double kWindowReach = 12;
// The clean rule's reach: a leaf joins on only where the spheres of influence touch.
constexpr double kCleanReach = 1.0;
// Pieces this close to a noisy one (in the same measure) belong to the noisy region.
constexpr double kNoisyReach = 2.0;
// A smooth closed curve needs at least 2 pi / epsilon samples to be an epsilon-sample (its
// total curvature is 2 pi and the local feature size is at most the radius of curvature),
// so at epsilon < 1, the weakest sampling any Delaunay-based reconstruction is proved for,
// at least seven.
constexpr std::uint32_t kMinLoopSamples = 7;

// A loop's two ends are one curve's when each end's last edge turns by at most 60 degrees
// into the gap: a curve sampled at epsilon < 1/2 turns by at most 2 arcsin(epsilon) = 60
// degrees from one chord to the next.
constexpr double kLoopEndCos = -0.5;  // cos(120 degrees)

using crossing::Adjacency;
using crossing::cosineAt;
using crossing::kStraightCos;

// The graph's neighbours of each vertex, built once from the clean rule's edges and kept
// up to date by the repairs that change them.
Adjacency adjacency(std::size_t n, const std::vector<Edge>& edges) {
  Adjacency nbr(n);
  for (const auto& [a, b] : edges) nbr[a].push_back(b), nbr[b].push_back(a);
  return nbr;
}

// The edges of an adjacency, each once, in vertex order.
std::vector<Edge> edgesOf(const Adjacency& nbr) {
  std::vector<Edge> edges;
  for (std::uint32_t v = 0; v < nbr.size(); ++v)
    for (const std::uint32_t w : nbr[v])
      if (v < w) edges.emplace_back(v, w);
  return edges;
}

// Two curves crossing at a shared sample x: the SIG keeps every short edge around x, and
// degree reduction, which cuts longest first, can cut x's edges to one or two of the four
// samples beside it where they are a little longer than another edge there: a chord
// between two of them around x, or an edge to a third sample that is left with degree 3.
// The curves then turn at x, and again beside it, where they should run straight on.
// So where x has degree 2 or 3, and Delaunay neighbours of x, each with one graph edge
// that runs straight on into x and one that turns more than going to x would, bring x to
// degree 4 with its edges in two straight pairs, those neighbours' turning edges are
// replaced by edges to x, provided each vertex they leave keeps degree 2 (it is another
// of them, or had one edge more). Returns how many crossings it joined. Only vertices
// outside `skip` take part. Vertices are visited in lexicographic order, so the result
// does not depend on input order. `nbr` is the adjacency of `edges`, and stays so.
std::size_t joinCrossings(const DelaunayGraph& g, const std::vector<char>& skip, Adjacency& nbr,
                          std::vector<Edge>& edges) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  auto linked = [&](std::uint32_t u, std::uint32_t v) {
    return std::find(nbr[u].begin(), nbr[u].end(), v) != nbr[u].end();
  };
  auto unlink = [&](std::uint32_t u, std::uint32_t v) {
    nbr[u].erase(std::find(nbr[u].begin(), nbr[u].end(), v));
    nbr[v].erase(std::find(nbr[v].begin(), nbr[v].end(), u));
  };
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  // For a neighbour a of x: the graph edge of a that x should replace, if a runs straight
  // on into x along its other edge and turns more along this one.
  auto replaced = [&](std::uint32_t x, std::uint32_t a) {
    if (skip[a] || nbr[a].size() != 2 || linked(a, x)) return none;
    for (int k = 0; k < 2; ++k) {
      const std::uint32_t on = nbr[a][k], off = nbr[a][1 - k];
      const double toX = cosineAt(g.points[a], g.points[on], g.points[x]);
      if (toX <= kStraightCos && toX < cosineAt(g.points[a], g.points[on], g.points[off]))
        return off;
    }
    return none;
  };
  // The straightness of the worse pass when x's four edges pair up as straight as they
  // can (the larger cosine; -1 is straight), or +infinity when no pairing is straight.
  auto pairing = [&](std::uint32_t x, const std::array<std::uint32_t, 4>& to) {
    const Point& p = g.points[x];
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [i, j, k, l] :
         {std::array{0, 1, 2, 3}, std::array{0, 2, 1, 3}, std::array{0, 3, 1, 2}}) {
      const double worse = std::max(cosineAt(p, g.points[to[i]], g.points[to[j]]),
                                    cosineAt(p, g.points[to[k]], g.points[to[l]]));
      if (worse <= kStraightCos) best = std::min(best, worse);
    }
    return best;
  };
  std::vector<std::uint32_t> order;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!skip[v] && (nbr[v].size() == 2 || nbr[v].size() == 3)) order.push_back(v);
  sortByPosition(g.points, order);
  std::size_t joined = 0;
  std::vector<std::uint32_t> arms;
  for (const std::uint32_t x : order) {
    const std::size_t need = 4 - nbr[x].size();
    if (need < 1 || need > 2) continue;
    arms.clear();
    for (std::uint32_t i = g.adjOffset[x]; i < g.adjOffset[x + 1]; ++i)
      if (replaced(x, g.adj[i]) != none) arms.push_back(g.adj[i]);
    sortByPosition(g.points, arms);
    double best = std::numeric_limits<double>::infinity();
    std::array<std::uint32_t, 2> chosen{none, none};
    for (std::size_t i = 0; i < arms.size(); ++i)
      for (std::size_t j = need == 1 ? i : i + 1; j < (need == 1 ? i + 1 : arms.size()); ++j) {
        const std::uint32_t a = arms[i], b = need == 1 ? none : arms[j];
        const std::uint32_t offA = replaced(x, a), offB = b == none ? none : replaced(x, b);
        // Each vertex an arm leaves keeps degree 2: the chord between the two arms, or a
        // vertex with an edge to spare for each arm that leaves it.
        const bool chord = b != none && offA == b && offB == a;
        if (!chord) {
          if (offA == b || (b != none && offB == a)) continue;
          if (offA == offB ? nbr[offA].size() < 4
                           : nbr[offA].size() < 3 || (b != none && nbr[offB].size() < 3))
            continue;
        }
        std::array<std::uint32_t, 4> to{};
        std::size_t k = 0;
        for (const std::uint32_t w : nbr[x]) to[k++] = w;
        to[k++] = a;
        if (b != none) to[k++] = b;
        const double worse = pairing(x, to);
        if (worse < best) best = worse, chosen = {a, b};
      }
    if (chosen[0] == none) continue;
    const std::uint32_t a = chosen[0], b = chosen[1];
    const std::uint32_t offA = replaced(x, a), offB = b == none ? none : replaced(x, b);
    unlink(a, offA);
    if (b != none && offB != a) unlink(b, offB);
    for (const std::uint32_t w : chosen)
      if (w != none) nbr[w].push_back(x), nbr[x].push_back(w);
    ++joined;
  }
  if (joined == 0) return 0;
  edges = edgesOf(nbr);
  return joined;
}

// A closed curve the clean rule left open at a gap: two curve ends u and v that are
// Delaunay neighbours, each end running straight on into the other (within 60 degrees,
// as a curve sampled at epsilon < 1/2 turns by at most that from one chord to the
// next), and the gap no longer than twice the spacing beside it: the median of the
// kGapSpacingEdges edges nearest each end. The true ends of open curves are never both
// aimed at each other that close; a gap in a curve is, because the curve goes on across
// it. A path of fewer than three edges is not closed into a loop (a triangle of three
// samples is no curve). Each end is closed to at most one other: the nearest that passes
// (ties by position), when that one's nearest is it too. Everything read lies within a
// few spacings of the gap, so an edit further away cannot change the decision (a Session
// relies on that, Algorithm::windowReach). Returns the closing edges. Only ends outside
// `skip` are looked at. `nbr` is the adjacency of `edges` on entry; the closing edges are
// only added to `edges`.
constexpr std::size_t kGapSpacingEdges = 4;

std::vector<Edge> closeStraightGaps(const DelaunayGraph& g, const std::vector<char>& skip,
                                    const Adjacency& nbr, std::vector<Edge>& edges) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  auto isEnd = [&](std::uint32_t v) { return !skip[v] && nbr[v].size() == 1; };
  // The lengths of up to kGapSpacingEdges edges from end u along its path; whether the
  // walk met `other` (the path is that short), and after how many edges.
  auto walk = [&](std::uint32_t u, std::uint32_t other, std::vector<double>& lengths,
                  std::size_t& metAfter) {
    std::uint32_t prev = u, at = nbr[u][0];
    std::size_t steps = 1;
    lengths.push_back(std::sqrt(squaredDistance(g.points[u], g.points[at])));
    while (at != other && nbr[at].size() == 2 && steps < kGapSpacingEdges) {
      const std::uint32_t next = nbr[at][0] == prev ? nbr[at][1] : nbr[at][0];
      lengths.push_back(std::sqrt(squaredDistance(g.points[at], g.points[next])));
      prev = at, at = next, ++steps;
    }
    metAfter = at == other ? steps : 0;
  };
  std::vector<double> lengths;
  // For each end, the end it would close to.
  std::vector<std::uint32_t> partner(n, none);
  std::vector<double> partnerGap(n, 0);
  for (std::uint32_t u = 0; u < n; ++u) {
    if (!isEnd(u)) continue;
    for (std::uint32_t i = g.adjOffset[u]; i < g.adjOffset[u + 1]; ++i) {
      const std::uint32_t v = g.adj[i];
      if (!isEnd(v) || nbr[u][0] == v) continue;
      if (cosineAt(g.points[u], g.points[nbr[u][0]], g.points[v]) > kLoopEndCos ||
          cosineAt(g.points[v], g.points[nbr[v][0]], g.points[u]) > kLoopEndCos)
        continue;
      lengths.clear();
      std::size_t metAfter = 0;
      walk(u, v, lengths, metAfter);
      if (metAfter > 0 && metAfter < 3) continue;
      if (metAfter == 0) walk(v, u, lengths, metAfter);
      std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
      const double median = lengths[lengths.size() / 2];
      const double gap = std::sqrt(squaredDistance(g.points[u], g.points[v]));
      if (gap > 2 * median) continue;
      const std::uint32_t best = partner[u];
      if (best == none || gap < partnerGap[u] ||
          (gap == partnerGap[u] && pointLess(g.points[v], g.points[best])))
        partner[u] = v, partnerGap[u] = gap;
    }
  }
  std::vector<Edge> closing;
  for (std::uint32_t u = 0; u < n; ++u)
    if (partner[u] != none && u < partner[u] && partner[partner[u]] == u)
      closing.emplace_back(u, partner[u]);
  edges.insert(edges.end(), closing.begin(), closing.end());
  return closing;
}

enum class Denoise { off = 0, automatic = 1, on = 2 };

// Which vertices lie in a piece of `edges` that noise broke: a connected piece with a
// zigzagging leaf or too short a chain (isolated samples included), and, since noise
// also closes spurious little loops that have no leaf at all, every piece within
// kNoisyReach of a broken one (by a Delaunay edge no longer than kNoisyReach times the
// sum of its ends' nearest-neighbour distances, each at least its piece's spacing), until
// no more join, and every piece with a loop too small to be a curve. Empty when none.
std::vector<std::uint32_t> noisyRegion(const DelaunayGraph& g, const sig::Lengths& lengths,
                                       const std::vector<Edge>& edges, Denoise mode) {
  const auto n = static_cast<std::uint32_t>(g.vertexCount());
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0u);
  if (mode == Denoise::on) return all;
  if (mode == Denoise::off) return {};
  const std::vector<double> zigzag = noisy::zigzagAtLeaves(g, edges);
  std::vector<std::uint32_t> rank(n, 0), parent(all);
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> pieces(rank.data(), parent.data());
  for (const auto& [a, b] : edges) pieces.union_set(a, b);
  std::vector<char> broken(n, 0);
  bool any = false;
  for (std::uint32_t v = 0; v < n; ++v)
    if (zigzag[v] > noisy::kZigzag) broken[pieces.find_set(v)] = 1, any = true;
  if (!any) return {};
  // Beside such pieces, a piece with a loop of fewer than kMinLoopSamples samples is noise's
  // doing too: it cannot be a smooth closed curve sampled finely enough for the clean rule.
  // Its nearest-neighbour distances are those of samples the noise pushed together, so the
  // reach below would not bring it in.
  std::vector<std::uint32_t> pieceVertices(n, 0), pieceEdges(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) ++pieceVertices[pieces.find_set(v)];
  for (const auto& [a, b] : edges) ++pieceEdges[pieces.find_set(a)];
  for (std::uint32_t v = 0; v < n; ++v)
    if (pieceEdges[v] >= pieceVertices[v] && pieceVertices[v] > 0 &&
        pieceVertices[v] < kMinLoopSamples)
      broken[v] = 1;
  // Each piece's spacing: the median nearest-neighbour distance of its samples. Where noise
  // pushed two samples together their nearest distances say nothing about the spacing
  // along the curve, so each end of an edge reaches at least its piece's spacing.
  std::vector<std::uint32_t> byPiece(n);
  std::iota(byPiece.begin(), byPiece.end(), 0u);
  std::sort(byPiece.begin(), byPiece.end(), [&](std::uint32_t u, std::uint32_t v) {
    const std::uint32_t pu = pieces.find_set(u), pv = pieces.find_set(v);
    if (pu != pv) return pu < pv;
    return lengths.nearest[u] < lengths.nearest[v];
  });
  std::vector<double> spacing(n, 0);  // by piece root
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t root = pieces.find_set(byPiece[i]);
    std::size_t j = i;
    while (j < n && pieces.find_set(byPiece[j]) == root) ++j;
    spacing[root] = lengths.nearest[byPiece[i + (j - i) / 2]];
    i = j;
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
      const auto [a, b] = g.edges[e];
      const std::uint32_t pa = pieces.find_set(a), pb = pieces.find_set(b);
      if (broken[pa] == broken[pb]) continue;
      const double reach = kNoisyReach * (std::max(lengths.nearest[a], spacing[pa]) +
                                          std::max(lengths.nearest[b], spacing[pb]));
      if (lengths.squared[e] > reach * reach) continue;
      broken[pa] = broken[pb] = 1;
      grew = true;
    }
  }
  std::vector<std::uint32_t> region;
  for (std::uint32_t v = 0; v < n; ++v)
    if (broken[pieces.find_set(v)]) region.push_back(v);
  return region;
}

// The regions stage: the clean rule's edges, with the samples treated as noisy marked.
void recordRegions(const DelaunayGraph& g, const std::vector<Edge>& edges,
                   const std::vector<std::uint32_t>& region, Denoise mode, StageRecorder& stages) {
  std::vector<Point> noisy;
  noisy.reserve(region.size());
  for (const std::uint32_t v : region) noisy.push_back(g.points[v]);
  const std::string counts =
      std::to_string(region.size()) + " of " + std::to_string(g.vertexCount());
  std::string caption;
  if (mode == Denoise::off)
    caption = "Regions: denoise is off, so every sample keeps the clean rule's edges";
  else if (region.empty())
    caption = "Regions: every sample looks clean, so the clean rule's edges stand";
  else if (mode == Denoise::on)
    caption = "Regions: denoise is on, so every sample (marked) is ordered along a proxy";
  else if (region.size() == g.vertexCount())
    caption = "Regions: all " + std::to_string(region.size()) +
              " samples (marked) lie in pieces that noise broke (zigzagging or very short "
              "ends), so all are ordered along a proxy";
  else
    caption = "Regions: " + counts +
              " samples (marked) lie in pieces that noise broke (zigzagging or very short "
              "ends) and are ordered along a proxy; the rest keep the clean rule's edges";
  stages.record("regions", caption, edges, {}, std::move(noisy));
}

// The clean rule, its repairs and the noisy regions' order, on samples with no stray ones.
AlgorithmOutput runCurves(const DelaunayGraph& g, Denoise mode, StageRecorder* stages) {
  AlgorithmOutput out;
  const sig::Lengths lengths = sig::measure(g);
  out.edges = sig::initialGraph(g, lengths, kCleanReach, stages).edges(g);
  if (g.dimension == 2) {
    Adjacency nbr = adjacency(g.vertexCount(), out.edges);
    const std::size_t between =
        crossing::crossBetweenSamples(g, std::vector<char>(g.vertexCount(), 0), nbr);
    if (between > 0) out.edges = edgesOf(nbr);
    if (stages)
      stages->record("crossings",
                     "Crossings between samples: " + std::to_string(between) +
                         " found; each gets the two edges that cross there, which no Delaunay "
                         "edges can be",
                     out.edges);
  }
  const std::vector<std::uint32_t> region = noisyRegion(g, lengths, out.edges, mode);
  out.readsWholePieces |= !region.empty();
  if (g.dimension == 2) {
    std::vector<char> noisy(g.vertexCount(), 0);
    for (const std::uint32_t v : region) noisy[v] = 1;
    Adjacency nbr = adjacency(g.vertexCount(), out.edges);
    const std::size_t crossings = joinCrossings(g, noisy, nbr, out.edges);
    const std::size_t after = crossing::crossBetweenSamples(g, noisy, nbr);
    if (after > 0) out.edges = edgesOf(nbr);
    const std::vector<Edge> gaps = closeStraightGaps(g, noisy, nbr, out.edges);
    if (stages) {
      // The two ends of each gap closed, in pairs, so that a curve's inspection can say
      // which of its edges this repair made.
      std::vector<Point> ends;
      for (const auto& [u, v] : gaps) ends.push_back(g.points[u]), ends.push_back(g.points[v]);
      stages->record("repairs",
                     "Repairs: " + std::to_string(crossings) +
                         " crossing samples get both curves' passes back, " +
                         std::to_string(after) + " more crossings between samples are made, " +
                         std::to_string(gaps.size()) +
                         " gaps aimed at from both ends are closed (their ends marked; clean "
                         "samples only)",
                     out.edges, {}, std::move(ends));
    }
  }
  if (stages) recordRegions(g, out.edges, region, mode, *stages);
  // Fewer than four samples have nothing to order along a proxy (the clusters of one
  // need more), so they keep the clean rule's edges without a word: three clicks are not
  // noise.
  if (region.size() < stray::kMinCurveSamples || g.dimension < 2) return out;

  // The region as a triangulation of its own, unless it is everything.
  const bool whole = region.size() == g.vertexCount();
  DelaunayGraph part;
  if (!whole) {
    std::vector<Point> points;
    points.reserve(region.size());
    for (const std::uint32_t v : region) points.push_back(g.points[v]);
    part = triangulate(points, false, VertexOrder::input);
  }
  const DelaunayGraph& on = whole ? g : part;
  const std::optional<noisy::CoarseCurve> coarse = noisy::orderNoisySamples(on);
  if (!coarse) {
    out.warnings.push_back(
        "auto: some samples look noisy, but no cluster radius up to 64 spacings gave a clean "
        "coarse curve; they keep the clean rule's edges");
    return out;
  }
  // Vertex of `on` -> vertex of g.
  auto original = [&](std::uint32_t u) { return whole ? u : region[on.inputIndex[u]]; };
  std::vector<char> inRegion(g.vertexCount(), 0);
  for (const std::uint32_t v : region) inRegion[v] = 1;
  std::vector<Edge> kept;
  for (const Edge& e : out.edges)
    if (!inRegion[e.first]) kept.push_back(e);  // pieces are whole: both ends agree
  for (const auto& [a, b] : coarse->edges) {
    const std::uint32_t p = original(a), q = original(b);
    kept.emplace_back(std::min(p, q), std::max(p, q));
  }
  if (stages) {
    std::vector<Edge> ordered(kept.end() - static_cast<std::ptrdiff_t>(coarse->edges.size()),
                              kept.end());
    std::vector<Circle> clusters;
    clusters.reserve(coarse->centroids.size());
    for (const Point& c : coarse->centroids) clusters.push_back({c, coarse->radius});
    stages->record("proxy",
                   "Proxy: the noisy samples' clusters (circles) at the smallest radius whose "
                   "centroids make a clean curve; the samples are joined in order along it",
                   std::move(ordered), std::move(clusters), coarse->centroids);
    stages->record(
        "result", "Result: the clean pieces' edges, and the noisy samples in order along the proxy",
        kept);
  }
  out.edges = std::move(kept);
  out.proxyPoints = coarse->centroids;
  out.proxyEdges = coarse->curve;
  return out;
}

// Maps the output of a run over `part` (a triangulation of some of g's vertices, in the
// order of `kept`) back to g's vertex ids.
void toWhole(const DelaunayGraph& part, const std::vector<std::uint32_t>& kept,
             std::vector<Edge>& edges) {
  for (auto& [a, b] : edges) {
    const std::uint32_t p = kept[part.inputIndex[a]], q = kept[part.inputIndex[b]];
    a = std::min(p, q), b = std::max(p, q);
  }
}

AlgorithmOutput runAuto(const DelaunayGraph& g, const Params& params, StageRecorder* stages) {
  const auto mode = static_cast<Denoise>(static_cast<int>(paramOr(params, "denoise", 1)));
  const bool findStray = paramOr(params, "outliers", 1) != 0;
  bool byMajority = false;
  std::vector<std::uint32_t> strays =
      findStray ? stray::strayVertices(g, &byMajority) : std::vector<std::uint32_t>{};
  if (stages && findStray) {
    std::vector<Point> marked;
    for (const std::uint32_t v : strays) marked.push_back(g.points[v]);
    stages->record("outliers",
                   strays.empty() ? "Outliers: none; every sample has neighbours at its own spacing"
                                  : "Outliers: " + std::to_string(strays.size()) +
                                        " samples (marked) lie further than " +
                                        formatNumber(stray::kSpacingJump) +
                                        " local spacings from every curve, on no piece of " +
                                        std::to_string(stray::kMinCurveSamples) +
                                        " or more samples that runs smoothly, and are left out",
                   {}, {}, std::move(marked));
  }
  if (strays.empty()) {
    AlgorithmOutput out = runCurves(g, mode, stages);
    out.readsWholePieces |= byMajority;
    return out;
  }
  // The curves are read from the Delaunay graph with the stray points and their edges taken
  // out, not from a new triangulation of the rest. Taking a point out of a triangulation
  // only adds edges inside its star, across the empty space it leaves; a stray point is
  // more than its reach from every curve, so what is added there spans that space, and the
  // clean rule, which joins samples at their own spacing, does not take it. (On every case
  // of seeds 1 to 8 and on the vendored real sets the edges are the same as with a new
  // triangulation.) A new triangulation would cost as much as the first one on samples
  // along a curve, whose near co-circular fans need exact in-circle tests.
  std::vector<char> keep(g.vertexCount(), 1);
  for (const std::uint32_t v : strays) keep[v] = 0;
  std::vector<std::uint32_t> kept;
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v)
    if (keep[v]) kept.push_back(v);
  const DelaunayGraph part = withoutVertices(g, keep);
  StageRecorder partStages;
  AlgorithmOutput out = runCurves(part, mode, stages ? &partStages : nullptr);
  toWhole(part, kept, out.edges);
  toWhole(part, kept, out.graphEdges);
  if (stages)
    for (Stage& stage : partStages.stages()) {
      toWhole(part, kept, stage.edges);
      stages->record(std::move(stage.id), std::move(stage.caption), std::move(stage.edges),
                     std::move(stage.circles), std::move(stage.points));
    }
  out.outliers = std::move(strays);
  return out;
}

}  // namespace

const Algorithm& autoAlgorithm() {
  static const Algorithm algorithm{
      {
          "auto",
          "Auto",
          "Needs no choices: keeps corners, junctions and open ends where the samples are clean, "
          "and orders noisy stretches along a denoised proxy of the curve.",
          {{"denoise", "denoise (0 off, 1 auto, 2 on)",
            "Whether samples are ordered along the denoised proxy: never, only where the clean "
            "rule's curves end in a zigzag (auto), or everywhere.",
            1, 0, 2, false,
            RECURVE_ABOUT("Whether noisy stretches are ordered along the proxy: 0 never (only the "
                          "clean rule), 1 where the clean rule ends in a zigzag (the default; "
                          "leave it there), 2 everywhere (for samples you know are noisy "
                          "throughout)."),
            std::nullopt},
           {"outliers", "outliers (0 off, 1 auto)",
            "Whether stray points, which no curve at the local spacing passes through, are left "
            "out (auto, the default) or taken to lie on a curve (off).",
            1, 0, 1, false,
            RECURVE_ABOUT("Whether stray points are left out: 1, the default, leaves out every "
                          "point that no curve at the local spacing passes through (more than "
                          "three of a curve’s spacings from it, or four where it does not "
                          "continue the curve, and on no piece of four or more samples that runs "
                          "smoothly); they get no edge, are drawn as hollow grey rings, and the "
                          "status counts them. Where noise is as large as the spacing, no point "
                          "is left out. 0 takes every point to lie on a curve."),
            std::nullopt}},
          RECURVE_ABOUT("Picks a rule from the points themselves: on clean samples it follows the "
                        "spheres-of-influence graph on the Delaunay triangulation and keeps an "
                        "end open where the edge that would close it is longer than the local "
                        "spacing, so corners, junctions, open curves and several curves come out "
                        "right. Where a piece ends in a zigzag, the samples are taken as noisy "
                        "and ordered along a coarse, denoised proxy of the curve instead (the N "
                        "layer shows it)."),
          RECURVE_ABOUT("This project’s own combination (docs/auto.md), built on the SIG rule of "
                        "“SIG-based Curve Reconstruction” and on CNCUR’s idea of comparing an "
                        "edge with the spacing around it."),
          // Cost: near-linear (Delaunay plus local work): the wasm bench has it at about 0.2 s
          // for 1e5 points and 2.3-2.8 s for 1e6 on a curve (this prior: 0.24 s and 3 s);
          // n^1.1 so that extrapolating up from small drawings errs on the slow side.
          {1.1, 7.5e-4},
          {0, ""},               // no point limit
          {false, false, false}  // dependsOnOrder, closedCurvesOnly, simplifies
      },
      false,
      runAuto,
      nullptr,
      1e-150,
      kWindowReach};
  return algorithm;
}

}  // namespace recurve
