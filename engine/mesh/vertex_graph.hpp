#pragma once
// The vertex graph of the edge list: each vertex's neighbours with the connecting edge and its
// orientation (compressed rows, neighbours in ascending order), and a vertex colouring for
// parallel Gauss-Seidel sweeps: no two neighbours share a colour, so the vertices of one colour
// update independently; colours are swept in order, forward then backward (multicolour LU-SGS).
// Both are fixed by the mesh alone (first-fit in ascending vertex order).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/mesh/edges.hpp"

namespace mtsflow::mesh {

struct VertexGraph {
  std::vector<std::int64_t> first;  ///< neighbours of v are entries first[v]..first[v+1]
  std::vector<Index> neighbour;     ///< ascending within a vertex
  std::vector<Index> edge;          ///< the edge to that neighbour
  std::vector<std::int8_t> sign;    ///< +1 when v is the edge's lower end i (area points v -> j)

  Index vertex_count() const { return static_cast<Index>(first.size()) - 1; }
  std::int64_t begin(Index v) const { return first[v]; }
  std::int64_t end(Index v) const { return first[v + 1]; }
};

VertexGraph vertex_graph(const EdgeList& edges, Index vertex_count);

struct VertexColouring {
  std::vector<std::uint16_t> colour;  ///< colour of each vertex
  std::vector<Index> first;           ///< vertices of colour c are order[first[c] .. first[c+1])
  std::vector<Index> order;           ///< vertex ids grouped by colour, ascending within a colour
  int colour_count() const { return static_cast<int>(first.size()) - 1; }
  std::span<const Index> vertices_of(int c) const {
    return {order.data() + first[c], order.data() + first[c + 1]};
  }
};

/// First-fit colouring in ascending vertex order (at most max degree + 1 colours).
VertexColouring colour_vertices(const VertexGraph& graph);

/// True when no edge joins two vertices of one colour.
bool is_valid_colouring(const VertexGraph& graph, const VertexColouring& c);

}  // namespace mtsflow::mesh
