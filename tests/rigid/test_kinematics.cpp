// Eq. 9 kinematics, quaternions and the CFD / earth frames.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "engine/rigid/attitude.hpp"
#include "engine/rigid/frames.hpp"
#include "rigid_test_util.hpp"

namespace mtsflow::rigid {
namespace {

using test::rotation_exp;
using test::skew;

std::vector<Eigen::Vector3d> random_angles() {
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> roll(-3.0, 3.0), pitch(-1.5, 1.5);
  std::vector<Eigen::Vector3d> e;
  for (int k = 0; k < 40; ++k) e.emplace_back(roll(gen), pitch(gen), roll(gen));
  return e;
}

// R = Rz(psi) Ry(theta) Rx(phi): the 3-2-1 sequence, printed in Eq. 9.
TEST(AttitudeKinematics, Eq9MatrixIsTheYawPitchRollSequence) {
  for (const Eigen::Vector3d& e : random_angles()) {
    const Eigen::Matrix3d r =
        rotation_exp({0, 0, e(2)}) * rotation_exp({0, e(1), 0}) * rotation_exp({e(0), 0, 0});
    EXPECT_LT((rotation_from_euler(e) - r).norm(), 1e-14);
    EXPECT_LT((rotation_from_quaternion(quaternion_from_euler(e)) - r).norm(), 1e-14);
    EXPECT_LT((euler_from_quaternion(quaternion_from_euler(e)) - e).norm(), 1e-12);
  }
  // Nose up (theta > 0) lifts the body x axis: its earth z (down) component is negative.
  EXPECT_NEAR(rotation_from_euler({0, 0.3, 0})(2, 0), -std::sin(0.3), 1e-16);
  // Right wing down (phi > 0) moves the body y axis down.
  EXPECT_NEAR(rotation_from_euler({0.3, 0, 0})(2, 1), std::sin(0.3), 1e-16);
}

// dR/dt = R [w]x for the Euler rates of Eq. 9 and for the quaternion rate.
TEST(AttitudeKinematics, EulerAndQuaternionRatesTurnTheAxesWithTheBodyRate) {
  const Eigen::Vector3d w(0.7, -1.3, 0.4);
  const double h = 1e-6;
  for (const Eigen::Vector3d& e : random_angles()) {
    const Eigen::Vector3d de = euler_rates(e, w);
    const Eigen::Matrix3d dr =
        (rotation_from_euler(e + h * de) - rotation_from_euler(e - h * de)) / (2.0 * h);
    const Eigen::Matrix3d exact = rotation_from_euler(e) * skew(w);
    EXPECT_LT((dr - exact).norm(), 1e-7 * (1.0 + de.norm()));
    const Eigen::Vector4d q = quaternion_from_euler(e);
    const Eigen::Vector4d dq = quaternion_rate(q, w);
    const Eigen::Matrix3d drq =
        (rotation_from_quaternion(q + h * dq) - rotation_from_quaternion(q - h * dq)) / (2.0 * h);
    EXPECT_LT((drq - exact).norm(), 1e-7);
    EXPECT_NEAR(q.dot(dq), 0.0, 1e-15);  // |q| stays constant
  }
}

TEST(AttitudeKinematics, ConversionAtGimbalLockKeepsTheRotation) {
  for (double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const Eigen::Vector3d e(0.4, pitch, -0.9);
    const Eigen::Vector4d q = quaternion_from_euler(e);
    const Eigen::Vector3d back = euler_from_quaternion(q);
    EXPECT_NEAR(back(1), pitch, 1e-7);
    EXPECT_LT((rotation_from_euler(back) - rotation_from_quaternion(q)).norm(), 1e-7);
  }
  const Attitude a = make_attitude(AttitudeKind::euler, 0.1, 0.2, 0.3);
  const Attitude b = convert_attitude(a, AttitudeKind::quaternion);
  EXPECT_EQ(b.kind, AttitudeKind::quaternion);
  EXPECT_LT((body_to_earth(a) - body_to_earth(b)).norm(), 1e-15);
  EXPECT_LT((convert_attitude(b, AttitudeKind::euler).value - a.value).norm(), 1e-14);
}

// CFD frame (x aft, y right wing, z up) against earth axes (x forward, y right, z down).
TEST(AttitudeFrames, CfdFrameIsTheEarthFrameTurnedHalfAboutY) {
  const Eigen::Matrix3d t = cfd_to_earth_rotation();
  EXPECT_NEAR(t.determinant(), 1.0, 1e-15);  // proper rotation: moments transform like forces
  EXPECT_LT((t - rotation_exp({0, std::numbers::pi, 0})).norm(), 1e-15);
  EXPECT_LT((t * t - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  // A store falling in the CFD frame (z decreasing) moves down in earth axes (z increasing).
  EXPECT_EQ(cfd_to_earth({0, 0, -4.5}), Eigen::Vector3d(0, 0, 4.5));
  // The free stream blows aft (+x CFD); the aircraft flies forward (+x earth).
  EXPECT_EQ(cfd_to_earth({1, 0, 0}), Eigen::Vector3d(-1, 0, 0));
  const Eigen::Vector3d origin(1.0, 2.0, -0.3), x(0.5, 2.5, -1.0);
  EXPECT_LT((earth_point_to_cfd(cfd_point_to_earth(x, origin), origin) - x).norm(), 1e-15);
  // Cross products commute with the frame change (moments r x F).
  const Eigen::Vector3d r(0.3, -0.2, 0.1), f(1, 2, 3);
  EXPECT_LT((cfd_to_earth(r.cross(f)) - cfd_to_earth(r).cross(cfd_to_earth(f))).norm(), 1e-15);
  // Level store (identity attitude): body x forward = CFD -x, body z down = CFD -z.
  const Eigen::Matrix3d b = body_to_cfd(Eigen::Matrix3d::Identity());
  EXPECT_EQ(Eigen::Vector3d(b.col(0)), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(Eigen::Vector3d(b.col(2)), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(to_eigen(to_vec3({1, 2, 3})), Eigen::Vector3d(1, 2, 3));
}

}  // namespace
}  // namespace mtsflow::rigid
