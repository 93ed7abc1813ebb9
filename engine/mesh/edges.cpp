#include "engine/mesh/edges.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

VertexCells vertex_cells(const Mesh& mesh) {
  VertexCells vc;
  vc.first.assign(static_cast<std::size_t>(mesh.point_count()) + 1, 0);
  for (Index v : mesh.cell_nodes()) ++vc.first[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 1; v < vc.first.size(); ++v) vc.first[v] += vc.first[v - 1];
  vc.cell.resize(mesh.cell_nodes().size());
  vc.local.resize(mesh.cell_nodes().size());
  std::vector<std::int64_t> next(vc.first.begin(), vc.first.end() - 1);
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    const auto nodes = mesh.cell(c);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const auto slot = next[nodes[k]]++;
      vc.cell[slot] = c;
      vc.local[slot] = static_cast<std::uint8_t>(k);
    }
  }
  return vc;
}

EdgeList extract_edges(const Mesh& mesh) {
  return extract_edges(mesh, vertex_cells(mesh));
}

namespace {
/// The higher-numbered neighbours of vertex v, ascending and unique.
void upper_neighbours(const Mesh& mesh, const VertexCells& around, Index v,
                      std::vector<Index>& out) {
  out.clear();
  for (auto k = around.first[v]; k < around.first[v + 1]; ++k) {
    const Index c = around.cell[k];
    const int local = around.local[k];
    const auto nodes = mesh.cell(c);
    for (const LocalEdge& e : topology(mesh.cell_type(c)).edges) {
      const int other = e.a == local ? e.b : (e.b == local ? e.a : -1);
      if (other >= 0 && nodes[other] > v) out.push_back(nodes[other]);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}
}  // namespace

EdgeList extract_edges(const Mesh& mesh, const VertexCells& around) {
  const Index n = mesh.point_count();
  EdgeList edges;
  edges.first.assign(static_cast<std::size_t>(n) + 1, 0);
  // Two passes over the vertices: count, then fill; each vertex owns its row.
  tbb::parallel_for(tbb::blocked_range<Index>(0, n, 2048), [&](const auto& r) {
    std::vector<Index> nb;
    for (Index v = r.begin(); v != r.end(); ++v) {
      upper_neighbours(mesh, around, v, nb);
      edges.first[static_cast<std::size_t>(v) + 1] = static_cast<std::int64_t>(nb.size());
    }
  });
  for (std::size_t v = 1; v < edges.first.size(); ++v) edges.first[v] += edges.first[v - 1];
  edges.i.resize(static_cast<std::size_t>(edges.first[n]));
  edges.j.resize(edges.i.size());
  tbb::parallel_for(tbb::blocked_range<Index>(0, n, 2048), [&](const auto& r) {
    std::vector<Index> nb;
    for (Index v = r.begin(); v != r.end(); ++v) {
      upper_neighbours(mesh, around, v, nb);
      const auto base = static_cast<std::size_t>(edges.first[v]);
      for (std::size_t k = 0; k < nb.size(); ++k) {
        edges.i[base + k] = v;
        edges.j[base + k] = nb[k];
      }
    }
  });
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
