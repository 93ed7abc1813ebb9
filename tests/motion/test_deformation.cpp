// The analytic box deformation: the box's faces stay put, the centre moves along the bulge's
// direction, the twist turns the displacement's direction in space, the velocity is the time
// derivative of the position, the displacement gradient stays under its bound, and a perturbed
// mixed grid deformed with it keeps every cell valid over a whole cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/motion/deformation.hpp"
#include "engine/motion/prescribed_motion.hpp"

namespace mtsflow::motion {
namespace {

BoxDeformation deformation() {
  BoxDeformation d;
  d.min_m = {-0.5, 0.0, 1.0};
  d.max_m = {1.5, 1.2, 1.9};
  d.amplitude_m = 0.05;
  d.angular_frequency_rad_per_s = 3.0;
  return d;
}

TEST(BoxDeformation, FacesStayPutAndTheCentreMovesAlongTheDirection) {
  const BoxDeformation d = deformation();
  const double t = 0.4;
  for (const Vec3& x : {Vec3{-0.5, 0.6, 1.3}, Vec3{1.5, 0.2, 1.7}, Vec3{0.3, 0.0, 1.1},
                        Vec3{0.9, 1.2, 1.5}, Vec3{0.1, 0.5, 1.0}, Vec3{1.2, 0.8, 1.9}})
    EXPECT_LT(norm(d.displacement(x, t)), 1e-15) << x.x << " " << x.y << " " << x.z;
  const Vec3 centre = 0.5 * (d.min_m + d.max_m);
  const Vec3 expected = (d.amplitude_m * std::sin(d.angular_frequency_rad_per_s * t)) * d.direction;
  EXPECT_LT(norm(d.displacement(centre, t) - expected), 1e-16);
  EXPECT_EQ(d.position(centre, 0.0), centre);
}

TEST(BoxDeformation, TheTwistTurnsTheDisplacement) {
  BoxDeformation d = deformation();
  const Vec3 a{0.0, 0.3, 1.3}, b{1.1, 0.9, 1.6};
  const double t = 0.4;
  // Not parallel: the sine of the angle between the displacements of two points.
  const Vec3 da = d.displacement(a, t), db = d.displacement(b, t);
  EXPECT_GT(norm(cross(da, db)) / (norm(da) * norm(db)), 0.1);
  // Without it every point moves along e, by a sin(omega t) phi(x0).
  d.twist = 0.0;
  const double phi = std::sin(std::numbers::pi * 0.25) * std::sin(std::numbers::pi * 0.25) *
                     std::sin(std::numbers::pi / 3.0);
  const Vec3 expected =
      (d.amplitude_m * std::sin(d.angular_frequency_rad_per_s * t) * phi) * d.direction;
  EXPECT_LT(norm(d.displacement(a, t) - expected), 1e-15);
}

TEST(BoxDeformation, VelocityIsTheTimeDerivative) {
  const BoxDeformation d = deformation();
  const Vec3 x0{0.2, 0.7, 1.4};
  const double h = 1e-5;
  for (double t : {0.0, 0.3, 1.1}) {
    const Vec3 fd = (1.0 / (2.0 * h)) * (d.position(x0, t + h) - d.position(x0, t - h));
    EXPECT_LT(norm(fd - d.velocity(x0, t)), 1e-9 * norm(d.velocity(x0, 0.0)));
  }
}

TEST(BoxDeformation, DisplacementGradientStaysUnderItsBound) {
  const BoxDeformation d = deformation();
  const double t = std::numbers::pi / (2.0 * d.angular_frequency_rad_per_s);  // sin = 1
  const double h = 1e-6;
  double worst = 0.0;
  for (int i = 1; i < 10; ++i)
    for (int j = 1; j < 10; ++j)
      for (int k = 1; k < 10; ++k) {
        const Vec3 x{-0.5 + 0.2 * i, 0.12 * j, 1.0 + 0.09 * k};
        // |grad d| = |e| |grad phi| a: the Frobenius norm of the rank-one gradient.
        double g2 = 0.0;
        for (const Vec3& dx : {Vec3{h, 0, 0}, Vec3{0, h, 0}, Vec3{0, 0, h}}) {
          const Vec3 col =
              (1.0 / (2.0 * h)) * (d.displacement(x + dx, t) - d.displacement(x - dx, t));
          g2 += dot(col, col);
        }
        worst = std::max(worst, std::sqrt(g2));
      }
  EXPECT_LE(worst, d.max_displacement_gradient() * (1.0 + 1e-6));
  EXPECT_GT(worst, 0.25 * d.max_displacement_gradient());
  EXPECT_LT(d.max_displacement_gradient(), 1.0);
}

TEST(BoxDeformation, APerturbedMixedGridStaysValidOverACycle) {
  const BoxDeformation d = deformation();
  mesh::BoxSpec s;
  s.min_m = d.min_m;
  s.max_m = d.max_m;
  s.cells = {5, 4, 6};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.2;
  mesh::Mesh m = mesh::make_box_mesh(s);
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  const double period = 2.0 * std::numbers::pi / d.angular_frequency_rad_per_s;
  for (int n = 0; n <= 16; ++n) {
    apply_deformation(d, x0, n * period / 16.0, m.points());
    EXPECT_TRUE(mesh::compute_cell_quality(m).inverted.empty()) << n;
  }
}

TEST(BoxDeformation, NothingMovesOutsideTheBox) {
  const BoxDeformation d = deformation();
  for (const Vec3& x : {Vec3{-0.6, 0.6, 1.3}, Vec3{1.6, 0.2, 1.7}, Vec3{0.3, -0.1, 1.1},
                        Vec3{0.9, 1.3, 1.5}, Vec3{0.1, 0.5, 0.9}, Vec3{1.2, 0.8, 2.5}}) {
    EXPECT_EQ(norm(d.displacement(x, 0.4)), 0.0);
    EXPECT_EQ(norm(d.velocity(x, 0.4)), 0.0);
  }
}

TEST(PrescribedMotion, CheckDeformationRefusesCellsThatFold) {
  // Box 1 x 1 x 1: G = sqrt(3), bound = a pi sqrt(3) |e| = 0.2 pi sqrt(3) = 1.088 (e = z, b = 0).
  mesh::DeformMotion d{{-0.5, -0.5, 0.0}, {0.5, 0.5, 1.0}, 0.2, 5.0, {0.0, 0.0, 1.0}, 0.0};
  std::string m;
  try {
    check_deformation(d, "dir/bad.toml: key 'grid[1].motion.amplitude_m'");
  } catch (const InputError& e) {
    m = e.what();
  }
  EXPECT_EQ(m,
            "dir/bad.toml: key 'grid[1].motion.amplitude_m': expected a deformation that keeps "
            "cells from folding (displacement-gradient bound a pi G (|e| + 2 sqrt(3) |b|) < 1), "
            "found a bound of 1.088 for a = 0.2 m");
  d.amplitude_m = 0.01;
  EXPECT_NO_THROW(check_deformation(d, "a"));
  d.twist = 0.5;  // 0.01 pi sqrt(3) (1 + sqrt(3)) = 0.149
  EXPECT_NO_THROW(check_deformation(d, "a"));
  d.twist = 4.0;  // 0.01 pi sqrt(3) (1 + 8 sqrt(3)) = 0.81
  EXPECT_NO_THROW(check_deformation(d, "a"));
  d.twist = 5.0;  // 0.01 pi sqrt(3) (1 + 10 sqrt(3)) = 0.997
  EXPECT_NO_THROW(check_deformation(d, "a"));
  d.twist = 5.1;  // 1.016
  EXPECT_THROW(check_deformation(d, "a"), InputError);
}

TEST(PrescribedMotion, DeformKindMovesAndReportsItsPointVelocities) {
  mesh::ComponentGrid g;
  g.name = "wing";
  g.motion = mesh::MotionKind::deform;
  g.deform = {{-0.5, 0.0, 1.0},
              {1.5, 1.2, 1.9},
              0.05,
              3.0 / (2.0 * std::numbers::pi),
              {1.0, 0.5, -0.3},
              0.5};
  EXPECT_TRUE(moves(g));
  EXPECT_TRUE(deforms(g));
  const BoxDeformation d = box_deformation(g.deform);
  EXPECT_DOUBLE_EQ(d.angular_frequency_rad_per_s, 3.0);
  const std::vector<Vec3> x0{{0.2, 0.7, 1.4}, {1.0, 0.3, 1.2}, {3.0, 0.5, 1.5}};
  std::vector<Vec3> x(x0.size()), v(x0.size());
  const double t = 0.3;
  move_grid(g, x0, t, x);
  point_velocities(g, x0, t, v);
  for (std::size_t k = 0; k < x0.size(); ++k) {
    EXPECT_EQ(x[k], d.position(x0[k], t));
    EXPECT_EQ(v[k], d.velocity(x0[k], t));
  }
  EXPECT_EQ(x[2], x0[2]);  // outside the box
  EXPECT_THROW(grid_velocity(g, t), std::logic_error);
  // For a rigid kind, the point velocities are the rigid field at the moved points.
  g.motion = mesh::MotionKind::pitch;
  g.pitch = {{0.0, 1.0, 0.0}, {0.1, 0.0, 0.0}, 0.1, 2.0};
  EXPECT_FALSE(deforms(g));
  move_grid(g, x0, t, x);
  point_velocities(g, x0, t, v);
  const RigidVelocity r = grid_velocity(g, t);
  for (std::size_t k = 0; k < x0.size(); ++k) EXPECT_EQ(v[k], r.at(x[k]));
}

}  // namespace
}  // namespace mtsflow::motion
