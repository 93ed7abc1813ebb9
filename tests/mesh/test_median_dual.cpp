// Median-dual checks on whole meshes of every element type and on mixed meshes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <set>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::mesh {
namespace {

struct Case {
  BoxPattern pattern;
  double perturbation;
  const char* name;
};

Mesh make(const Case& c) {
  BoxSpec s;
  s.min_m = {-0.5, 0.0, 1.0};
  s.max_m = {1.5, 1.2, 1.9};
  s.cells = {5, 4, 6};
  s.pattern = c.pattern;
  s.perturbation = c.perturbation;
  Mesh m = make_box_mesh(s);
  prepare_boundary(m, c.name);
  return m;
}
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}
constexpr double box_volume = 2.0 * 1.2 * 0.9;

class MedianDualTest : public ::testing::TestWithParam<Case> {};

TEST_P(MedianDualTest, ControlVolumesAreClosed) {
  const Mesh m = make(GetParam());
  const MedianDual d = build_median_dual(m);
  EXPECT_LT(max_closure_error(m, d), 1e-12);
}

TEST_P(MedianDualTest, DualVolumesSumToMeshVolume) {
  const Mesh m = make(GetParam());
  const MedianDual d = build_median_dual(m);
  double sum = 0.0;
  for (double v : d.volume) {
    EXPECT_GT(v, 0.0);
    sum += v;
  }
  const QualityReport q = summarize_quality(m, compute_cell_quality(m));
  EXPECT_NEAR(sum, box_volume, 1e-12 * box_volume);
  EXPECT_NEAR(q.total_volume, box_volume, 1e-12 * box_volume);
  EXPECT_TRUE(q.inverted.empty());
}

TEST_P(MedianDualTest, NoEdgeIsCountedTwice) {
  const Mesh m = make(GetParam());
  const MedianDual d = build_median_dual(m);
  std::set<std::pair<Index, Index>> seen;
  for (Index e = 0; e < d.edges.size(); ++e) {
    EXPECT_LT(d.edges.i[e], d.edges.j[e]);
    EXPECT_TRUE(seen.insert({d.edges.i[e], d.edges.j[e]}).second) << "edge " << e;
  }
  // Every cell edge is in the list, and the list holds nothing else.
  std::set<std::pair<Index, Index>> from_cells;
  for (Index c = 0; c < m.cell_count(); ++c) {
    const auto v = m.cell(c);
    for (const LocalEdge& e : topology(m.cell_type(c)).edges)
      from_cells.insert({std::min(v[e.a], v[e.b]), std::max(v[e.a], v[e.b])});
  }
  EXPECT_EQ(seen, from_cells);
}

TEST_P(MedianDualTest, BoundaryAreasSumToTheBoxFaces) {
  const Mesh m = make(GetParam());
  const MedianDual d = build_median_dual(m);
  const std::map<std::string, Vec3> expected = {{"xmin", {-1.08, 0, 0}}, {"xmax", {1.08, 0, 0}},
                                                {"ymin", {0, -1.8, 0}},  {"ymax", {0, 1.8, 0}},
                                                {"zmin", {0, 0, -2.4}},  {"zmax", {0, 0, 2.4}}};
  ASSERT_EQ(d.boundary.size(), 6u);
  for (const BoundaryMetrics& b : d.boundary) {
    Vec3 sum;
    for (const Vec3& a : b.area) sum += a;
    const Vec3 e = expected.at(b.marker);
    EXPECT_LT(norm(sum - e), 1e-13) << b.marker;
  }
}

TEST_P(MedianDualTest, SameBitsOnOneAndTwoThreads) {
  const Mesh m = make(GetParam());
  MedianDual one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = build_median_dual(m);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = build_median_dual(m);
  }
  ASSERT_EQ(one.edge_area.size(), two.edge_area.size());
  EXPECT_EQ(0, std::memcmp(one.edge_area.data(), two.edge_area.data(),
                           one.edge_area.size() * sizeof(Vec3)));
  EXPECT_EQ(0,
            std::memcmp(one.volume.data(), two.volume.data(), one.volume.size() * sizeof(double)));
}

INSTANTIATE_TEST_SUITE_P(Meshes, MedianDualTest,
                         ::testing::Values(Case{BoxPattern::tet, 0.0, "tet"},
                                           Case{BoxPattern::pyramid, 0.0, "pyramid"},
                                           Case{BoxPattern::prism, 0.0, "prism"},
                                           Case{BoxPattern::hex, 0.0, "hex"},
                                           Case{BoxPattern::mixed, 0.0, "mixed"},
                                           Case{BoxPattern::tet, 0.25, "tet_perturbed"},
                                           Case{BoxPattern::pyramid, 0.2, "pyramid_perturbed"},
                                           Case{BoxPattern::prism, 0.25, "prism_perturbed"},
                                           Case{BoxPattern::hex, 0.25, "hex_perturbed"},
                                           Case{BoxPattern::mixed, 0.2, "mixed_perturbed"}),
                         [](const auto& p) { return std::string(p.param.name); });

// On a uniform hexahedral grid the median dual is the staggered grid: exact values.
TEST(MedianDualExact, UniformHexGridIsTheStaggeredGrid) {
  BoxSpec s;
  s.cells = {3, 3, 3};
  s.max_m = {3.0, 3.0, 3.0};
  s.pattern = BoxPattern::hex;
  Mesh m = make_box_mesh(s);
  prepare_boundary(m, "hex");
  const MedianDual d = build_median_dual(m);
  // Vertex (1,1,1) is interior: unit dual volume; corner (0,0,0): 1/8.
  EXPECT_NEAR(d.volume[1 + 4 * (1 + 4 * 1)], 1.0, 1e-15);
  EXPECT_NEAR(d.volume[0], 0.125, 1e-15);
  const Index e = d.edges.find(1 + 4 * (1 + 4 * 1), 2 + 4 * (1 + 4 * 1));
  ASSERT_GE(e, 0);
  EXPECT_LT(norm(d.edge_area[e] - Vec3{1.0, 0.0, 0.0}), 1e-15);
  EXPECT_EQ(d.edges.size(), 3 * 3 * 4 * 4);
}

TEST(MedianDualExact, MixedMeshHoldsEveryCellType) {
  BoxSpec s;
  s.cells = {6, 6, 3};
  s.pattern = BoxPattern::mixed;
  const Mesh m = make_box_mesh(s);
  for (Index count : m.cell_type_counts()) EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace mtsflow::mesh
