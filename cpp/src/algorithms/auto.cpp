// auto: a reconstruction that needs no choices. It runs the clean-sample rule, then asks,
// region by region, whether noise broke that rule's result, and reorders only those
// regions along a denoised proxy (docs/auto.md explains each rule with its figures).
//  - Clean rule: the SIG graph of Delaunay edges, with degree reduction at corners and
//    junctions, and a curve end joined on only where the spheres of influence of both
//    samples touch. Open curves keep their ends: the reach comes from the local spacing,
//    so no δ is needed.
//  - Noisy regions: the pieces of that result with a zigzagging or very short end (see
//    noisy_order.hpp). Their samples are ordered along the coarse curve through cluster
//    centroids, at the smallest cluster radius whose coarse curve is itself clean.
// Every output edge joins two original samples, so the result interpolates them.
#include <cstdint>
#include <numeric>
#include <string>

#include <boost/pending/disjoint_sets.hpp>

#include "algorithms/algorithm.hpp"
#include "algorithms/noisy_order.hpp"
#include "algorithms/sig/sig_graph.hpp"

namespace recurve {
namespace {

// The clean rule's reach: a leaf joins on only where the spheres of influence touch.
constexpr double kCleanReach = 1.0;
// Pieces this close to a noisy one (in the same measure) belong to the noisy region.
constexpr double kNoisyReach = 2.0;

enum class Denoise { off = 0, automatic = 1, on = 2 };

// Which vertices lie in a piece of `edges` that noise broke: a connected piece with a
// zigzagging leaf or too short a chain (isolated samples included), and, since noise
// also closes spurious little loops that have no leaf at all, every piece within
// kNoisyReach of a broken one (by a Delaunay edge no longer than kNoisyReach times the
// sum of its ends' nearest-neighbour distances), until no more join. Empty when none.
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
  for (bool grew = true; grew;) {
    grew = false;
    for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
      const auto [a, b] = g.edges[e];
      const std::uint32_t pa = pieces.find_set(a), pb = pieces.find_set(b);
      if (broken[pa] == broken[pb]) continue;
      const double reach = kNoisyReach * (lengths.nearest[a] + lengths.nearest[b]);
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

AlgorithmOutput runAuto(const DelaunayGraph& g, const Params& params, StageRecorder* stages) {
  const auto mode = static_cast<Denoise>(static_cast<int>(paramOr(params, "denoise", 1)));
  AlgorithmOutput out;
  const sig::Lengths lengths = sig::measure(g);
  out.edges = sig::initialGraph(g, lengths, kCleanReach, stages).edges(g);
  const std::vector<std::uint32_t> region = noisyRegion(g, lengths, out.edges, mode);
  if (stages) recordRegions(g, out.edges, region, mode, *stages);
  if (region.empty() || g.dimension < 2) return out;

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

}  // namespace

const Algorithm& autoAlgorithm() {
  static const Algorithm algorithm{
      {"auto",
       "Auto",
       "Needs no choices: keeps corners, junctions and open ends where the samples are clean, "
       "and orders noisy stretches along a denoised proxy of the curve.",
       {{"denoise", "denoise (0 off, 1 auto, 2 on)",
         "Whether samples are ordered along the denoised proxy: never, only where the clean "
         "rule's curves end in a zigzag (auto), or everywhere.",
         1, 0, 2, false}}},
      false,
      runAuto};
  return algorithm;
}

}  // namespace recurve
