#pragma once
// Edge colouring for race-free parallel edge loops: no two edges of one colour share a vertex.
// Greedy first-fit in ascending edge order, so the colouring is fixed by the mesh alone and every
// vertex receives its edge contributions in the same order on any number of threads.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/mesh/edges.hpp"

namespace mtsflow::mesh {

struct EdgeColouring {
  std::vector<std::uint16_t> colour;  ///< colour of each edge
  std::vector<Index> first;           ///< edges of colour c are order[first[c] .. first[c+1])
  std::vector<Index> order;           ///< edge ids grouped by colour, ascending within a colour
  int colour_count() const { return static_cast<int>(first.size()) - 1; }
  std::span<const Index> edges_of(int c) const {
    return {order.data() + first[c], order.data() + first[c + 1]};
  }
};

EdgeColouring colour_edges(const EdgeList& edges, Index vertex_count);

/// True when no two edges of one colour share a vertex.
bool is_valid_colouring(const EdgeList& edges, Index vertex_count, const EdgeColouring& c);

}  // namespace mtsflow::mesh
