#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/rigid_motion.hpp"

namespace mtsflow::motion {
namespace {

TEST(RigidMotion, QuarterTurnAboutZ) {
  const Vec3 r = rotate({0, 0, std::numbers::pi / 2}, {1, 0, 0});
  EXPECT_NEAR(r.x, 0.0, 1e-15);
  EXPECT_NEAR(r.y, 1.0, 1e-15);
  EXPECT_NEAR(r.z, 0.0, 1e-15);
}

TEST(RigidMotion, CentreTranslatesAndDistancesArePreserved) {
  mesh::RigidMotion m{{0, 0, -1}, {0.3, -0.2, 0.5}, {1, 2, 3}};
  const Vec3 c = rigid_position(m, m.centre_m, 2.0);
  EXPECT_LT(norm(c - Vec3{1, 2, 1}), 1e-15);
  const Vec3 p0{1.5, 1.0, 3.2};
  const Vec3 p = rigid_position(m, p0, 2.0);
  EXPECT_NEAR(norm(p - c), norm(p0 - m.centre_m), 1e-14);
  // The rotation axis itself does not turn.
  const Vec3 on_axis = m.centre_m + m.angular_velocity_rad_per_s;
  EXPECT_LT(norm(rigid_position(m, on_axis, 2.0) - (c + m.angular_velocity_rad_per_s)), 1e-14);
}

// Median-dual metrics follow the grid: volumes are invariant and area vectors rotate.
TEST(RigidMotion, DualVolumesAreInvariantAndAreasRotate) {
  mesh::BoxSpec s;
  s.pattern = mesh::BoxPattern::mixed;
  s.cells = {6, 6, 3};
  s.perturbation = 0.1;
  mesh::Mesh m = mesh::make_box_mesh(s);
  mesh::prepare_boundary(m, "box");
  const mesh::MedianDual before = mesh::build_median_dual(m);
  const mesh::RigidMotion motion{{0.1, 0.0, -2.0}, {0.4, 0.9, -0.3}, {0.5, 0.5, 0.5}};
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  apply_rigid_motion(motion, x0, 0.7, m.points());
  const mesh::MedianDual after = mesh::build_median_dual(m);
  const Vec3 phi = 0.7 * motion.angular_velocity_rad_per_s;
  for (std::size_t v = 0; v < before.volume.size(); ++v)
    ASSERT_NEAR(after.volume[v], before.volume[v], 1e-14);
  for (std::size_t e = 0; e < before.edge_area.size(); ++e)
    ASSERT_LT(norm(after.edge_area[e] - rotate(phi, before.edge_area[e])), 1e-14);
}

}  // namespace
}  // namespace mtsflow::motion
