#include "recurve/polylines.hpp"

#include <algorithm>

namespace recurve {
namespace {

// Adjacency in compressed rows with the "edge already walked" flag kept in the top bit
// of each neighbour entry: unless the vertex ids are numbered spatially, a walk along a
// curve touches vertices in no particular memory order, so keeping the flag beside the
// neighbour halves the cache misses per step.
constexpr std::uint32_t kUsed = 0x80000000u;

// Chains over vertex ids, stored flat: the vertices of chain c are
// vertices[chains[c].begin .. chains[c].end).
struct Chain {
  std::size_t begin, end;
  bool closed;
  bool cycle;  // through degree-2 vertices only
};

// Walks the rows (offset, slot) into maximal chains: first from every vertex of degree
// != 2, each unwalked row entry in row order, then the cycles left, from their first
// vertex by id. Marks walked entries with kUsed.
void walkChains(std::size_t n, const std::vector<std::uint32_t>& offset,
                std::vector<std::uint32_t>& slot, std::vector<std::uint32_t>& vertices,
                std::vector<Chain>& chains) {
  auto degree = [&](std::uint32_t v) { return offset[v + 1] - offset[v]; };
  // Marks the slot of `to` in the row of `from` as walked.
  auto markSlot = [&](std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = offset[from]; k < offset[from + 1]; ++k) {
      if (slot[k] == to) {
        slot[k] |= kUsed;
        return;
      }
    }
  };
  auto nextUnused = [&](std::uint32_t v) -> std::int64_t {
    for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k) {
      if (!(slot[k] & kUsed)) return k;
    }
    return -1;
  };
  // Follows the unwalked slot k of `start` until a vertex of degree != 2 or the start.
  auto walk = [&](std::uint32_t start, std::uint32_t k, bool cycle) {
    Chain chain{vertices.size(), 0, false, cycle};
    vertices.push_back(start);
    std::uint32_t prev = start;
    for (;;) {
      const std::uint32_t v = slot[k];
      slot[k] |= kUsed;
      markSlot(v, prev);
      if (v == start) {  // back where it began: a loop, whatever the start's degree
        chain.closed = true;
        break;
      }
      vertices.push_back(v);
      if (degree(v) != 2) break;
      const std::int64_t next = nextUnused(v);
      if (next < 0) break;
      k = static_cast<std::uint32_t>(next);
      prev = v;
    }
    chain.end = vertices.size();
    chains.push_back(chain);
  };
  for (std::uint32_t v = 0; v < n; ++v) {
    if (degree(v) == 2) continue;
    for (std::int64_t k; (k = nextUnused(v)) >= 0;) walk(v, static_cast<std::uint32_t>(k), false);
  }
  // What is left are cycles through degree-2 vertices only.
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::int64_t k = nextUnused(v);
    if (k >= 0) walk(v, static_cast<std::uint32_t>(k), true);
  }
}

// Compressed rows: the neighbours of v are slot[offset[v] .. offset[v+1]), in edge order.
void buildRows(std::size_t n, const std::vector<Edge>& edges, bool dropLoops,
               std::vector<std::uint32_t>& offset, std::vector<std::uint32_t>& slot) {
  offset.assign(n + 1, 0);
  for (const auto& [a, b] : edges) {
    if (dropLoops && a == b) continue;
    ++offset[a + 1];
    ++offset[b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  slot.resize(offset[n]);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (const auto& [a, b] : edges) {
    if (dropLoops && a == b) continue;
    slot[fill[a]++] = b;
    slot[fill[b]++] = a;
  }
}

}  // namespace

std::vector<Polyline> extractPolylines(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::uint32_t> offset, slot;
  buildRows(n, edges, false, offset, slot);
  std::vector<std::uint32_t> vertices;
  std::vector<Chain> chains;
  walkChains(n, offset, slot, vertices, chains);
  std::vector<Polyline> lines(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    lines[c].indices.assign(vertices.begin() + chains[c].begin, vertices.begin() + chains[c].end);
    lines[c].closed = chains[c].closed;
  }
  return lines;
}

std::vector<Polyline> extractPolylines(std::size_t n, const std::vector<Edge>& edges,
                                       const std::vector<std::uint32_t>& label) {
  // Compressed rows over the ids, each row then sorted and deduplicated in place.
  std::vector<std::uint32_t> offset, slot;
  buildRows(n, edges, true, offset, slot);
  {
    std::uint32_t out = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const auto first = slot.begin() + offset[v], last = slot.begin() + offset[v + 1];
      std::sort(first, last);
      const auto kept = std::unique(first, last);
      offset[v] = out;
      out = static_cast<std::uint32_t>(std::copy(first, kept, slot.begin() + out) - slot.begin());
    }
    offset[n] = out;
    slot.resize(out);
  }
  std::vector<std::uint32_t> vertices;
  vertices.reserve(slot.size() / 2 + 1);
  std::vector<Chain> chains;
  walkChains(n, offset, slot, vertices, chains);

  // Relabel, then start and orient each chain as extractPolylines does over the sorted
  // labelled edges, and put the chains in its order (see polylines.hpp).
  struct Placed {
    std::uint32_t group, first, second;  // the sort key
    std::size_t chain;
  };
  std::vector<Polyline> lines(chains.size());
  std::vector<Placed> order(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const Chain& chain = chains[c];
    std::vector<std::uint32_t>& ids = lines[c].indices;
    ids.resize(chain.end - chain.begin);
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = label[vertices[chain.begin + i]];
    lines[c].closed = chain.closed;
    const std::size_t k = ids.size();
    if (!chain.closed) {
      // Open: from its end with the smaller label.
      if (ids[k - 1] < ids[0]) std::reverse(ids.begin(), ids.end());
    } else {
      // Closed: from its one vertex of degree != 2, or the smallest label of a cycle,
      // towards the smaller of its two neighbours along the chain.
      if (chain.cycle) {
        std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
      }
      if (k > 2 && ids[k - 1] < ids[1]) std::reverse(ids.begin() + 1, ids.end());
    }
    order[c] = {chain.cycle ? 1u : 0u, ids[0], k > 1 ? ids[1] : 0u, c};
  }
  std::sort(order.begin(), order.end(), [](const Placed& x, const Placed& y) {
    if (x.group != y.group) return x.group < y.group;
    if (x.first != y.first) return x.first < y.first;
    return x.second < y.second;
  });
  std::vector<Polyline> sorted;
  sorted.reserve(lines.size());
  for (const Placed& p : order) sorted.push_back(std::move(lines[p.chain]));
  return sorted;
}

}  // namespace recurve
