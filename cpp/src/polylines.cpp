#include "recurve/polylines.hpp"

namespace recurve {
namespace {

// Adjacency in compressed rows with the "edge already walked" flag kept in the top bit
// of each neighbour entry: a walk along a curve touches vertices in no particular memory
// order, so keeping the flag beside the neighbour halves the cache misses per step.
constexpr std::uint32_t kUsed = 0x80000000u;

}  // namespace

std::vector<Polyline> extractPolylines(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const auto& [a, b] : edges) {
    ++offset[a + 1];
    ++offset[b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<std::uint32_t> slot(offset[n]);
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (const auto& [a, b] : edges) {
      slot[fill[a]++] = b;
      slot[fill[b]++] = a;
    }
  }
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
  auto walk = [&](std::uint32_t start, std::uint32_t k) {
    Polyline line;
    line.indices.push_back(start);
    std::uint32_t prev = start;
    for (;;) {
      const std::uint32_t v = slot[k];
      slot[k] |= kUsed;
      markSlot(v, prev);
      if (v == start) {  // back where it began: a loop, whatever the start's degree
        line.closed = true;
        break;
      }
      line.indices.push_back(v);
      if (degree(v) != 2) break;
      const std::int64_t next = nextUnused(v);
      if (next < 0) break;
      k = static_cast<std::uint32_t>(next);
      prev = v;
    }
    return line;
  };

  std::vector<Polyline> lines;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (degree(v) == 2) continue;
    for (std::int64_t k; (k = nextUnused(v)) >= 0;) {
      lines.push_back(walk(v, static_cast<std::uint32_t>(k)));
    }
  }
  // What is left are cycles through degree-2 vertices only.
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::int64_t k = nextUnused(v);
    if (k >= 0) lines.push_back(walk(v, static_cast<std::uint32_t>(k)));
  }
  return lines;
}

}  // namespace recurve
