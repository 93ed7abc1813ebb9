// The vertex graph (neighbours with edge and orientation) and the vertex colouring of the
// multicolour Gauss-Seidel sweeps.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/edges.hpp"
#include "engine/mesh/vertex_graph.hpp"

namespace mtsflow::mesh {
namespace {

Mesh mixed_box() {
  BoxSpec s;
  s.cells = {6, 5, 4};
  s.pattern = BoxPattern::mixed;
  s.perturbation = 0.1;
  return make_box_mesh(s);
}

TEST(VertexGraph, RowsListEveryEdgeTwiceAscendingWithOrientation) {
  const Mesh m = mixed_box();
  const EdgeList edges = extract_edges(m);
  const VertexGraph g = vertex_graph(edges, m.point_count());
  ASSERT_EQ(g.vertex_count(), m.point_count());
  ASSERT_EQ(g.neighbour.size(), 2u * static_cast<std::size_t>(edges.size()));
  std::vector<int> seen(static_cast<std::size_t>(edges.size()), 0);
  for (Index v = 0; v < g.vertex_count(); ++v) {
    for (std::int64_t k = g.begin(v); k < g.end(v); ++k) {
      const auto s = static_cast<std::size_t>(k);
      const Index e = g.edge[s], u = g.neighbour[s];
      if (k > g.begin(v)) {
        EXPECT_LT(g.neighbour[s - 1], u);
      }
      EXPECT_EQ(g.sign[s] > 0 ? edges.i[e] : edges.j[e], v);
      EXPECT_EQ(g.sign[s] > 0 ? edges.j[e] : edges.i[e], u);
      ++seen[static_cast<std::size_t>(e)];
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 2; }));
}

TEST(VertexColouring, NeighboursNeverShareAColourAndEveryVertexIsListedOnce) {
  const Mesh m = mixed_box();
  const VertexGraph g = vertex_graph(extract_edges(m), m.point_count());
  const VertexColouring c = colour_vertices(g);
  EXPECT_TRUE(is_valid_colouring(g, c));
  std::int64_t max_degree = 0;
  for (Index v = 0; v < g.vertex_count(); ++v)
    max_degree = std::max(max_degree, g.end(v) - g.begin(v));
  EXPECT_LE(c.colour_count(), max_degree + 1);
  std::vector<Index> all(c.order);
  std::sort(all.begin(), all.end());
  for (Index v = 0; v < m.point_count(); ++v) ASSERT_EQ(all[static_cast<std::size_t>(v)], v);
  for (int col = 0; col < c.colour_count(); ++col)
    for (Index v : c.vertices_of(col)) EXPECT_EQ(c.colour[static_cast<std::size_t>(v)], col);
  VertexColouring broken = c;
  const Index v = 0, u = g.neighbour[0];
  broken.colour[static_cast<std::size_t>(u)] = broken.colour[static_cast<std::size_t>(v)];
  EXPECT_FALSE(is_valid_colouring(g, broken));
}

}  // namespace
}  // namespace mtsflow::mesh
