// Single-element checks of the median-dual kernel: exact volumes and closure on every cell type.
#include <gtest/gtest.h>

#include <vector>

#include "engine/mesh/cell_dual.hpp"

namespace mtsflow::mesh {
namespace {

std::vector<Vec3> reference(CellType t) {
  switch (t) {
    case CellType::tet:
      return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case CellType::pyramid:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
    case CellType::prism:
      return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    case CellType::hex:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  }
  return {};
}

// A fixed affine map with positive determinant, so shapes are general but volumes are known.
Vec3 affine(const Vec3& p) {
  return {1.3 * p.x + 0.2 * p.y - 0.1 * p.z + 0.5, -0.3 * p.x + 0.9 * p.y + 0.25 * p.z - 1.0,
          0.1 * p.x - 0.2 * p.y + 1.1 * p.z + 2.0};
}
constexpr double affine_det = 1.3 * (0.9 * 1.1 + 0.25 * 0.2) - 0.2 * (-0.3 * 1.1 - 0.25 * 0.1) +
                              -0.1 * (-0.3 * -0.2 - 0.9 * 0.1);

class CellDualTest : public ::testing::TestWithParam<CellType> {};

TEST_P(CellDualTest, ReferenceVolumesAreExact) {
  const double exact[] = {1.0 / 6.0, 1.0 / 3.0, 0.5, 1.0};
  const CellType t = GetParam();
  EXPECT_NEAR(cell_volume(t, reference(t)), exact[static_cast<int>(t)], 1e-15);
  std::vector<Vec3> x = reference(t);
  for (Vec3& p : x) p = affine(p);
  EXPECT_NEAR(cell_volume(t, x), affine_det * exact[static_cast<int>(t)], 1e-14);
}

TEST_P(CellDualTest, EverySubVolumeIsPositiveAndEdgeAreasPointAlongEdges) {
  const CellType t = GetParam();
  std::vector<Vec3> x = reference(t);
  for (Vec3& p : x) p = affine(p);
  const CellDual d = compute_cell_dual(t, x);
  for (int k = 0; k < d.sub_tet_count; ++k) EXPECT_GT(d.sub_tet_volume[k], 0.0);
  const auto& edges = topology(t).edges;
  for (std::size_t e = 0; e < edges.size(); ++e)
    EXPECT_GT(dot(d.edge_area[e], x[edges[e].b] - x[edges[e].a]), 0.0) << "edge " << e;
}

// Each local vertex's part of the cell is closed: outward dual-face areas plus its share of the
// cell's outer faces sum to zero.
TEST_P(CellDualTest, EachSubCellIsClosed) {
  const CellType t = GetParam();
  std::vector<Vec3> x = reference(t);
  for (Vec3& p : x) p = affine(p);
  const CellDual d = compute_cell_dual(t, x);
  const CellTopology& topo = topology(t);
  std::vector<Vec3> residual(x.size());
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    residual[topo.edges[e].a] += d.edge_area[e];
    residual[topo.edges[e].b] -= d.edge_area[e];
  }
  for (const LocalFace& f : topo.faces) {
    Vec3 cf;
    for (int k = 0; k < f.size; ++k) cf += x[f.v[k]];
    cf *= 1.0 / f.size;
    for (int k = 0; k < f.size; ++k) {
      const int p = f.v[k], q = f.v[(k + 1) % f.size];
      const Vec3 m = 0.5 * (x[p] + x[q]);
      residual[p] += 0.5 * cross(m - x[p], cf - x[p]);
      residual[q] += 0.5 * cross(x[q] - m, cf - m);
    }
  }
  for (const Vec3& r : residual) EXPECT_LT(norm(r), 1e-15);
}

TEST_P(CellDualTest, FaceCyclesUseEachEdgeOnceInEachDirection) {
  const CellType t = GetParam();
  const CellTopology& topo = topology(t);
  std::vector<int> forward(topo.edges.size(), 0), backward(topo.edges.size(), 0);
  for (const LocalFace& f : topo.faces)
    for (int k = 0; k < f.size; ++k) {
      const int e = local_edge(t, f.v[k], f.v[(k + 1) % f.size]);
      ASSERT_NE(e, 0);
      (e > 0 ? forward[e - 1] : backward[-e - 1])++;
    }
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    EXPECT_EQ(forward[e], 1);
    EXPECT_EQ(backward[e], 1);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTypes, CellDualTest,
                         ::testing::Values(CellType::tet, CellType::pyramid, CellType::prism,
                                           CellType::hex),
                         [](const auto& p) { return std::string(topology(p.param).name); });

}  // namespace
}  // namespace mtsflow::mesh
