// Euler-angle against quaternion attitude: agreement away from the singularity, and the
// behaviour at theta = 90 deg (quaternion passes, Euler is refused).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/rigid/integrator.hpp"
#include "rigid_test_util.hpp"

namespace mtsflow::rigid {
namespace {

using test::rotation_exp;

// The store under gravity, a body force and an earth-axis moment (so that the body rates depend on
// the attitude too), tumbling from a moderate attitude.
RigidState run_store(AttitudeKind kind, double dt, double end_time_s) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  RigidState s0;
  s0.attitude = make_attitude(kind, 0.1, 0.2, 0.3);
  s0.velocity_m_per_s = {30.0, 1.0, -2.0};
  s0.angular_velocity_rad_per_s = {1.0, 0.5, 0.3};
  RigidIntegrator integ(body, s0);
  const int n = static_cast<int>(std::lround(end_time_s / dt));
  Loads loads;
  loads.force_body_N = {5.0, -2.0, -30.0};
  loads.moment_earth_N_m = {0.01, -0.02, 0.005};
  for (int k = 0; k < n; ++k) integ.step(loads, dt);
  EXPECT_LT(std::abs(euler_angles_rad(integ.state().attitude)(1)), 1.2);
  return integ.state();
}

TEST(AttitudeAgreement, EulerAndQuaternionAgreeToTheSchemeAccuracy) {
  double previous = 0.0;
  for (double dt : {4e-3, 2e-3, 1e-3}) {
    const RigidState e = run_store(AttitudeKind::euler, dt, 2.0);
    const RigidState q = run_store(AttitudeKind::quaternion, dt, 2.0);
    const Eigen::Vector3d d = euler_angles_rad(e.attitude) - euler_angles_rad(q.attitude);
    const double angles =
        d.unaryExpr([](double a) { return std::remainder(a, 2.0 * std::numbers::pi); }).norm();
    const double position = (e.position_m - q.position_m).norm();
    const double rates = (e.angular_velocity_rad_per_s - q.angular_velocity_rad_per_s).norm();
    std::printf(
        "[ measure  ] euler vs quaternion, dt = %.0e s, 2 s: angles %.3e rad, position "
        "%.3e m, body rates %.3e rad/s\n",
        dt, angles, position, rates);
    EXPECT_LT(angles, 2e-4 * (dt / 4e-3) * (dt / 4e-3));
    EXPECT_LT(position, 1e-3 * (dt / 4e-3) * (dt / 4e-3));
    EXPECT_LT(rates, 1e-4 * (dt / 4e-3) * (dt / 4e-3));
    // The difference is a discretisation difference: it falls as dt^2.
    if (previous > 0.0) {
      EXPECT_GT(previous / angles, 3.6);
    }
    previous = angles;
  }
}

// Spherical body turning steadily nose-over through the vertical (exact: R0 exp(t [w]x)).
struct Loop {
  RigidBody body = make_rigid_body({1.0, 0.1, 0.1, 0.1, 0.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  RigidState initial;
  Loop(double roll_rate) {
    initial.angular_velocity_rad_per_s = {roll_rate, 1.0, 0.0};
    initial.attitude =
        make_attitude(AttitudeKind::quaternion, 0.0, 80.0 * std::numbers::pi / 180, 0.0);
  }
  Eigen::Matrix3d exact(double t) const {
    return body_to_earth(initial.attitude) * rotation_exp(t * initial.angular_velocity_rad_per_s);
  }
};

TEST(AttitudeSingularity, QuaternionPassesThroughNinetyDegreesPitch) {
  for (double roll_rate : {0.0, 0.05}) {
    const Loop loop(roll_rate);
    RigidIntegrator integ(loop.body, loop.initial);
    const double dt = 1e-3;
    double worst = 0.0, steepest = 0.0;
    for (int k = 1; k <= 400; ++k) {
      integ.step(Loads{}, dt);
      worst = std::max(worst, test::attitude_error(integ.state(), loop.exact(k * dt)));
      steepest = std::max(steepest, std::abs(euler_angles_rad(integ.state().attitude)(1)));
    }
    std::printf(
        "[ measure  ] quaternion through the vertical (roll rate %.2f rad/s): steepest "
        "pitch %.4f deg, largest attitude error %.2e\n",
        roll_rate, steepest * 180 / std::numbers::pi, worst);
    EXPECT_GT(steepest, 88.5 * std::numbers::pi / 180);  // 0.05 rad/s roll misses by about 0.5 deg
    EXPECT_LT(worst, 1e-6);
    EXPECT_NEAR(integ.state().attitude.value.norm(), 1.0, 1e-15);
    // The nose went over the top: its forward (earth x) component changed sign.
    EXPECT_LT(body_to_earth(integ.state().attitude)(0, 0), -0.1);
  }
}

TEST(AttitudeSingularity, EulerIsRefusedBeforeGimbalLockAndKeepsTheLastState) {
  const Loop loop(0.05);
  RigidState s0 = loop.initial;
  s0.attitude = convert_attitude(s0.attitude, AttitudeKind::euler);
  RigidIntegrator integ(loop.body, s0);
  const double dt = 1e-3;
  std::string message;
  int k = 0;
  try {
    for (; k < 400; ++k) integ.step(Loads{}, dt);
  } catch (const RunError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "Euler attitude was not refused";
  EXPECT_NE(message.find("gimbal lock"), std::string::npos) << message;
  EXPECT_NE(message.find("quaternion"), std::string::npos) << message;
  // Refused at 89 deg (about 0.157 s), with the last good state kept and still accurate.
  EXPECT_NEAR(integ.time_s(), k * dt, 1e-12);
  EXPECT_NEAR(integ.time_s(), 0.157, 2e-3);
  EXPECT_LT(integ.state().attitude.value(1), 89.0 * std::numbers::pi / 180);
  EXPECT_LT(test::attitude_error(integ.state(), loop.exact(integ.time_s())), 1e-6);
}

// Without the refusal the Euler kinematics lose their accuracy near the vertical (rates grow as
// 1 / cos theta): the error no longer falls with the step, where the quaternion's falls as dt^2.
double vertical_pass_error(AttitudeKind kind, double dt) {
  const Loop loop(0.05);
  RigidState s0 = loop.initial;
  s0.attitude = convert_attitude(s0.attitude, kind);
  IntegratorOptions no_limit;
  no_limit.euler_pitch_limit_rad = 10.0;
  RigidIntegrator integ(loop.body, s0, 0.0, no_limit);
  double worst = 0.0;
  const int n = static_cast<int>(std::lround(0.4 / dt));
  for (int k = 1; k <= n; ++k) {
    integ.step(Loads{}, dt);
    worst = std::max(worst, test::attitude_error(integ.state(), loop.exact(integ.time_s())));
  }
  return worst;
}

TEST(AttitudeSingularity, EulerWithoutTheLimitLosesItsAccuracyNearTheVertical) {
  const double e_coarse = vertical_pass_error(AttitudeKind::euler, 1e-2);
  const double e_fine = vertical_pass_error(AttitudeKind::euler, 1e-3);
  const double q_coarse = vertical_pass_error(AttitudeKind::quaternion, 1e-2);
  const double q_fine = vertical_pass_error(AttitudeKind::quaternion, 1e-3);
  std::printf(
      "[ measure  ] through the vertical without the limit, largest attitude error at dt = "
      "1e-2 / 1e-3 s: euler %.2e / %.2e, quaternion %.2e / %.2e\n",
      e_coarse, e_fine, q_coarse, q_fine);
  EXPECT_GT(q_coarse / q_fine, 90.0);  // second order
  EXPECT_LT(e_coarse / e_fine, 10.0);  // not even first order
  EXPECT_GT(e_fine, 1000.0 * q_fine);
}

}  // namespace
}  // namespace mtsflow::rigid
