// ALE face speeds of rigidly moving grids: around every dual cell the face speeds sum to zero to
// round-off (the geometric conservation law with constant volumes), a translation gives v . S,
// and the area moment of a flat dual face is its centroid cross its area vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/ale_face_speed.hpp"

namespace mtsflow::motion {
namespace {

struct Grid {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
};

Grid mixed_grid() {
  Grid g;
  mesh::BoxSpec s;
  s.cells = {5, 4, 3};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.2;
  g.mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(g.mesh, "box");
  g.dual = mesh::build_median_dual(g.mesh);
  return g;
}

TEST(AleFaceSpeed, RigidMotionSatisfiesTheGclAtEveryDualCell) {
  const Grid g = mixed_grid();
  const RigidVelocity m{{3.0, -1.0, 2.0}, {0.7, -1.3, 2.1}, {0.4, 0.6, -0.2}};
  std::vector<double> edge;
  std::vector<std::vector<double>> boundary;
  std::vector<Vec3> velocity;
  rigid_face_speeds(g.dual, g.mesh.points(), m, edge, boundary, velocity);
  const auto n = static_cast<std::size_t>(g.mesh.point_count());
  std::vector<double> sum(n, 0.0), scale(n, 0.0);
  for (std::size_t e = 0; e < edge.size(); ++e) {
    sum[g.dual.edges.i[e]] += edge[e];
    sum[g.dual.edges.j[e]] -= edge[e];
    scale[g.dual.edges.i[e]] += std::abs(edge[e]);
    scale[g.dual.edges.j[e]] += std::abs(edge[e]);
  }
  for (std::size_t b = 0; b < boundary.size(); ++b)
    for (std::size_t k = 0; k < boundary[b].size(); ++k) {
      sum[g.dual.boundary[b].vertices[k]] += boundary[b][k];
      scale[g.dual.boundary[b].vertices[k]] += std::abs(boundary[b][k]);
    }
  double worst = 0.0;
  for (std::size_t v = 0; v < n; ++v) worst = std::max(worst, std::abs(sum[v]) / scale[v]);
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(velocity.size(), n);
  EXPECT_NEAR(velocity[7].x, m.at(g.mesh.point(7)).x, 0.0);
}

TEST(AleFaceSpeed, TranslationIsVelocityDotArea) {
  const Grid g = mixed_grid();
  const RigidVelocity m{{3.0, -1.0, 2.0}, {}, {5.0, 5.0, 5.0}};
  std::vector<double> edge;
  std::vector<std::vector<double>> boundary;
  std::vector<Vec3> velocity;
  rigid_face_speeds(g.dual, g.mesh.points(), m, edge, boundary, velocity);
  for (std::size_t e = 0; e < edge.size(); ++e)
    EXPECT_DOUBLE_EQ(edge[e], dot(m.velocity_m_per_s, g.dual.edge_area[e]));
}

TEST(AleFaceSpeed, MomentOfAFlatDualFaceIsCentroidCrossArea) {
  // On an unperturbed hex box the dual face of an interior edge is the flat square through the
  // edge midpoint, so its moment must be midpoint x S exactly (an independent reference).
  mesh::BoxSpec s;
  s.cells = {4, 4, 4};
  s.pattern = mesh::BoxPattern::hex;
  mesh::Mesh m = mesh::make_box_mesh(s);
  mesh::prepare_boundary(m, "hex");
  const mesh::MedianDual d = mesh::build_median_dual(m);
  int checked = 0;
  for (std::size_t e = 0; e < d.edge_area.size(); ++e) {
    const Vec3 mid = 0.5 * (m.point(d.edges.i[e]) + m.point(d.edges.j[e]));
    const bool interior =
        std::min({mid.x, mid.y, mid.z}) > 0.2 && std::max({mid.x, mid.y, mid.z}) < 0.8;
    if (!interior) continue;
    const Vec3 expected = cross(mid, d.edge_area[e]);
    EXPECT_NEAR(norm(d.edge_moment[e] - expected), 0.0, 1e-15) << e;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace mtsflow::motion
