#include "engine/mesh/edges.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstdint>

namespace mtsflow::mesh {

Index EdgeList::find(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  if (a < 0 || static_cast<std::size_t>(a) + 1 >= first.size()) return -1;
  const auto begin = j.begin() + first[a], end = j.begin() + first[a + 1];
  const auto it = std::lower_bound(begin, end, b);
  return (it != end && *it == b) ? static_cast<Index>(it - j.begin()) : -1;
}

EdgeList extract_edges(const Mesh& mesh) {
  std::vector<std::uint64_t> keys;
  std::size_t count = 0;
  for (CellType t : mesh.cell_types()) count += topology(t).edges.size();
  keys.reserve(count);
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    const auto nodes = mesh.cell(c);
    for (const LocalEdge& e : topology(mesh.cell_type(c)).edges) {
      auto a = static_cast<std::uint64_t>(nodes[e.a]), b = static_cast<std::uint64_t>(nodes[e.b]);
      if (a > b) std::swap(a, b);
      keys.push_back(a << 32 | b);
    }
  }
  tbb::parallel_sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  EdgeList edges;
  edges.i.resize(keys.size());
  edges.j.resize(keys.size());
  edges.first.assign(static_cast<std::size_t>(mesh.point_count()) + 1, 0);
  for (std::size_t e = 0; e < keys.size(); ++e) {
    edges.i[e] = static_cast<Index>(keys[e] >> 32);
    edges.j[e] = static_cast<Index>(keys[e] & 0xffffffffu);
    ++edges.first[static_cast<std::size_t>(edges.i[e]) + 1];
  }
  for (std::size_t v = 1; v < edges.first.size(); ++v) edges.first[v] += edges.first[v - 1];
  return edges;
}

Index bandwidth(const EdgeList& edges) {
  Index b = 0;
  for (Index e = 0; e < edges.size(); ++e) b = std::max(b, edges.j[e] - edges.i[e]);
  return b;
}

std::vector<Index> vertex_degrees(const EdgeList& edges, Index vertex_count) {
  std::vector<Index> degree(vertex_count, 0);
  for (Index e = 0; e < edges.size(); ++e) {
    ++degree[edges.i[e]];
    ++degree[edges.j[e]];
  }
  return degree;
}

}  // namespace mtsflow::mesh
