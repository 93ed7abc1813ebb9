#include "engine/mesh/vertex_graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace mtsflow::mesh {

VertexGraph vertex_graph(const EdgeList& edges, Index vertex_count) {
  VertexGraph g;
  g.first.assign(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (Index e = 0; e < edges.size(); ++e) {
    ++g.first[edges.i[e] + 1];
    ++g.first[edges.j[e] + 1];
  }
  for (std::size_t v = 1; v < g.first.size(); ++v) g.first[v] += g.first[v - 1];
  const auto total = static_cast<std::size_t>(g.first.back());
  g.neighbour.resize(total);
  g.edge.resize(total);
  g.sign.resize(total);
  std::vector<std::int64_t> next(g.first.begin(), g.first.end() - 1);
  // Edges are sorted by (i, j): vertex v sees its lower neighbours (v as j) in ascending i when
  // scanning all edges, and its upper neighbours (v as i) in ascending j; lower ones come first
  // since they are smaller than v, so every row ends up ascending.
  for (Index e = 0; e < edges.size(); ++e) {
    const Index i = edges.i[e], j = edges.j[e];
    const auto at_j = static_cast<std::size_t>(next[j]++);
    g.neighbour[at_j] = i;
    g.edge[at_j] = e;
    g.sign[at_j] = -1;
  }
  for (Index e = 0; e < edges.size(); ++e) {
    const Index i = edges.i[e], j = edges.j[e];
    const auto at_i = static_cast<std::size_t>(next[i]++);
    g.neighbour[at_i] = j;
    g.edge[at_i] = e;
    g.sign[at_i] = +1;
  }
  return g;
}

VertexColouring colour_vertices(const VertexGraph& g) {
  const Index n = g.vertex_count();
  VertexColouring c;
  c.colour.assign(static_cast<std::size_t>(n), 0);
  std::vector<Index> mark;  // mark[colour] == v: colour used by a neighbour of v
  int count = 0;
  for (Index v = 0; v < n; ++v) {
    for (std::int64_t k = g.begin(v); k < g.end(v); ++k) {
      const Index u = g.neighbour[static_cast<std::size_t>(k)];
      if (u < v) {
        const std::uint16_t cu = c.colour[static_cast<std::size_t>(u)];
        if (mark.size() <= cu) mark.resize(cu + 1u, -1);
        mark[cu] = v;
      }
    }
    std::size_t colour = 0;
    while (colour < mark.size() && mark[colour] == v) ++colour;
    if (colour > 65535) throw std::runtime_error("colour_vertices: vertex degree too large");
    c.colour[static_cast<std::size_t>(v)] = static_cast<std::uint16_t>(colour);
    count = std::max(count, static_cast<int>(colour) + 1);
  }
  c.first.assign(static_cast<std::size_t>(count) + 1, 0);
  for (auto col : c.colour) ++c.first[col + 1u];
  for (std::size_t k = 1; k < c.first.size(); ++k) c.first[k] += c.first[k - 1];
  c.order.resize(static_cast<std::size_t>(n));
  std::vector<Index> next(c.first.begin(), c.first.end() - 1);
  for (Index v = 0; v < n; ++v) c.order[static_cast<std::size_t>(next[c.colour[v]]++)] = v;
  return c;
}

bool is_valid_colouring(const VertexGraph& g, const VertexColouring& c) {
  if (c.colour.size() != static_cast<std::size_t>(g.vertex_count())) return false;
  for (Index v = 0; v < g.vertex_count(); ++v)
    for (std::int64_t k = g.begin(v); k < g.end(v); ++k)
      if (c.colour[static_cast<std::size_t>(g.neighbour[static_cast<std::size_t>(k)])] ==
          c.colour[static_cast<std::size_t>(v)])
        return false;
  return true;
}

}  // namespace mtsflow::mesh
