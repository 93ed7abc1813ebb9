#include "engine/mesh/colouring.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace mtsflow::mesh {

EdgeColouring colour_edges(const EdgeList& edges, Index vertex_count) {
  const std::vector<Index> degree = vertex_degrees(edges, vertex_count);
  const Index max_degree = degree.empty() ? 0 : *std::max_element(degree.begin(), degree.end());
  // First-fit never needs more than 2 * max_degree - 1 colours.
  const std::size_t words = static_cast<std::size_t>(2 * max_degree) / 64 + 1;
  if (2 * static_cast<std::size_t>(max_degree) > 65535)
    throw std::runtime_error("colour_edges: vertex degree too large");
  std::vector<std::uint64_t> used(static_cast<std::size_t>(vertex_count) * words, 0);

  EdgeColouring c;
  c.colour.resize(edges.size());
  int count = 0;
  for (Index e = 0; e < edges.size(); ++e) {
    std::uint64_t* ui = &used[static_cast<std::size_t>(edges.i[e]) * words];
    std::uint64_t* uj = &used[static_cast<std::size_t>(edges.j[e]) * words];
    std::size_t w = 0;
    while (~(ui[w] | uj[w]) == 0) ++w;
    const int bit = std::countr_one(ui[w] | uj[w]);
    ui[w] |= std::uint64_t{1} << bit;
    uj[w] |= std::uint64_t{1} << bit;
    const int colour = static_cast<int>(w) * 64 + bit;
    c.colour[e] = static_cast<std::uint16_t>(colour);
    count = std::max(count, colour + 1);
  }
  c.first.assign(static_cast<std::size_t>(count) + 1, 0);
  for (auto col : c.colour) ++c.first[col + 1];
  for (std::size_t k = 1; k < c.first.size(); ++k) c.first[k] += c.first[k - 1];
  c.order.resize(edges.size());
  std::vector<Index> next(c.first.begin(), c.first.end() - 1);
  for (Index e = 0; e < edges.size(); ++e) c.order[next[c.colour[e]]++] = e;
  return c;
}

bool is_valid_colouring(const EdgeList& edges, Index vertex_count, const EdgeColouring& c) {
  if (c.colour.size() != static_cast<std::size_t>(edges.size())) return false;
  std::vector<int> seen(vertex_count, -1);
  for (int col = 0; col < c.colour_count(); ++col)
    for (Index e : c.edges_of(col)) {
      if (c.colour[e] != col) return false;
      if (seen[edges.i[e]] == col || seen[edges.j[e]] == col) return false;
      seen[edges.i[e]] = seen[edges.j[e]] = col;
    }
  return true;
}

}  // namespace mtsflow::mesh
