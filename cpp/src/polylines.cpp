#include "recurve/polylines.hpp"

namespace recurve {

std::vector<Polyline> extractPolylines(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const auto& [a, b] : edges) {
    ++offset[a + 1];
    ++offset[b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<std::uint32_t> incident(offset[n]);  // edge ids, grouped by vertex
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (std::uint32_t id = 0; id < edges.size(); ++id) {
      incident[fill[edges[id].first]++] = id;
      incident[fill[edges[id].second]++] = id;
    }
  }
  auto degree = [&](std::uint32_t v) { return offset[v + 1] - offset[v]; };
  std::vector<char> used(edges.size(), 0);
  auto other = [&](std::uint32_t id, std::uint32_t v) {
    return edges[id].first == v ? edges[id].second : edges[id].first;
  };
  auto nextUnused = [&](std::uint32_t v) -> std::int64_t {
    for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k) {
      if (!used[incident[k]]) return incident[k];
    }
    return -1;
  };
  // Follows unused edges from `start` along `first` until a vertex of degree != 2 or
  // the start again.
  auto walk = [&](std::uint32_t start, std::uint32_t first) {
    Polyline line;
    line.indices.push_back(start);
    std::uint32_t v = start, id = first;
    for (;;) {
      used[id] = 1;
      v = other(id, v);
      if (v == start) {  // back where it began: a loop, whatever the start's degree
        line.closed = true;
        break;
      }
      line.indices.push_back(v);
      if (degree(v) != 2) break;
      const std::int64_t next = nextUnused(v);
      if (next < 0) break;
      id = static_cast<std::uint32_t>(next);
    }
    return line;
  };

  std::vector<Polyline> lines;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (degree(v) == 2) continue;
    for (std::int64_t id; (id = nextUnused(v)) >= 0;)
      lines.push_back(walk(v, static_cast<std::uint32_t>(id)));
  }
  // What is left are cycles through degree-2 vertices only.
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::int64_t id = nextUnused(v);
    if (id >= 0) lines.push_back(walk(v, static_cast<std::uint32_t>(id)));
  }
  return lines;
}

}  // namespace recurve
