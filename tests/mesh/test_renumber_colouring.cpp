// Reverse Cuthill-McKee renumbering and edge colouring.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/colouring.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/renumber.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::mesh {
namespace {

// A mesh numbered badly on purpose: a fixed shuffle of a tet box.
Mesh shuffled_box() {
  BoxSpec s;
  s.cells = {8, 7, 6};
  s.pattern = BoxPattern::mixed;
  s.perturbation = 0.1;
  Mesh m = make_box_mesh(s);
  std::vector<Index> p(m.point_count());
  std::iota(p.begin(), p.end(), 0);
  for (std::size_t k = p.size() - 1; k > 0; --k) std::swap(p[k], p[(k * 7919u + 13u) % (k + 1)]);
  m.permute_points(p);
  prepare_boundary(m, "shuffled");
  return m;
}

TEST(Renumber, RcmIsAPermutationAndCutsTheBandwidth) {
  Mesh m = shuffled_box();
  const EdgeList edges = extract_edges(m);
  std::vector<Index> p = rcm_permutation(edges, m.point_count());
  std::vector<Index> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (Index k = 0; k < m.point_count(); ++k) ASSERT_EQ(sorted[k], k);

  const double volume_before = summarize_quality(m, compute_cell_quality(m)).total_volume;
  const RenumberReport r = renumber_rcm(m);
  EXPECT_LT(r.bandwidth_after * 5, r.bandwidth_before);  // shuffled: bandwidth ~ n
  // A 9x8x7 vertex lattice (plus block centres) has an RCM bandwidth of a few planes' width.
  EXPECT_LT(r.bandwidth_after, 3 * 9 * 8);
  const double volume_after = summarize_quality(m, compute_cell_quality(m)).total_volume;
  EXPECT_NEAR(volume_before, volume_after, 1e-13);
  EXPECT_LT(max_closure_error(m, build_median_dual(m)), 1e-12);
}

TEST(Renumber, IsDeterministic) {
  Mesh a = shuffled_box(), b = shuffled_box();
  renumber_rcm(a);
  renumber_rcm(b);
  ASSERT_EQ(a.point_count(), b.point_count());
  for (Index v = 0; v < a.point_count(); ++v) ASSERT_EQ(a.point(v), b.point(v));
  ASSERT_TRUE(std::equal(a.cell_nodes().begin(), a.cell_nodes().end(), b.cell_nodes().begin()));
}

TEST(Renumber, HandlesDisconnectedComponents) {
  Mesh m;
  for (int c = 0; c < 2; ++c) {
    const double dx = 5.0 * c;
    const Index o = m.point_count();
    m.add_point({dx, 0, 0});
    m.add_point({dx + 1, 0, 0});
    m.add_point({dx, 1, 0});
    m.add_point({dx, 0, 1});
    m.add_cell(CellType::tet, std::array<Index, 4>{o, o + 1, o + 2, o + 3});
  }
  const std::vector<Index> p = rcm_permutation(extract_edges(m), m.point_count());
  std::vector<Index> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (Index k = 0; k < m.point_count(); ++k) EXPECT_EQ(sorted[k], k);
}

TEST(Colouring, NoTwoEdgesOfAColourShareAVertex) {
  Mesh m = shuffled_box();
  renumber_rcm(m);
  const EdgeList edges = extract_edges(m);
  const EdgeColouring c = colour_edges(edges, m.point_count());
  EXPECT_TRUE(is_valid_colouring(edges, m.point_count(), c));
  // Every edge appears exactly once.
  std::vector<Index> all = c.order;
  std::sort(all.begin(), all.end());
  for (Index e = 0; e < edges.size(); ++e) ASSERT_EQ(all[e], e);
  // First fit needs at least max degree and at most 2 * max degree - 1 colours.
  const auto degree = vertex_degrees(edges, m.point_count());
  const Index max_degree = *std::max_element(degree.begin(), degree.end());
  EXPECT_GE(c.colour_count(), max_degree);
  EXPECT_LE(c.colour_count(), 2 * max_degree - 1);
}

TEST(Colouring, DetectsAnInvalidColouring) {
  Mesh m = shuffled_box();
  const EdgeList edges = extract_edges(m);
  EdgeColouring c = colour_edges(edges, m.point_count());
  // Move an edge into the colour of an edge that shares its lower vertex.
  const Index e0 = 0;
  const Index e1 = 1;  // edges 0 and 1 share vertex edges.i[0] (sorted by i)
  ASSERT_EQ(edges.i[e0], edges.i[e1]);
  c.colour[e1] = c.colour[e0];
  c = EdgeColouring{c.colour, {}, {}};
  int count = 0;
  for (auto col : c.colour) count = std::max(count, col + 1);
  c.first.assign(count + 1, 0);
  for (auto col : c.colour) ++c.first[col + 1];
  for (std::size_t k = 1; k < c.first.size(); ++k) c.first[k] += c.first[k - 1];
  c.order.resize(edges.size());
  std::vector<Index> next(c.first.begin(), c.first.end() - 1);
  for (Index e = 0; e < edges.size(); ++e) c.order[next[c.colour[e]]++] = e;
  EXPECT_FALSE(is_valid_colouring(edges, m.point_count(), c));
}

}  // namespace
}  // namespace mtsflow::mesh
