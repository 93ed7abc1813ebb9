// Observed order of accuracy of the 6-DOF integrator on problems with exact solutions, each on
// four step sizes (halved), both attitude representations.
#include <gtest/gtest.h>

#include <functional>

#include "engine/rigid/integrator.hpp"
#include "rigid_test_util.hpp"

namespace mtsflow::rigid {
namespace {

using test::ExactState;
using test::rotation_exp;
using test::skew;

const Eigen::Vector3d gravity(0.0, 0.0, standard_gravity_m_per_s2);
const std::vector<int> steps = {25, 50, 100, 200};

// Loads at t_n for the coupled form (step), given the time.
using LoadsAt = std::function<Loads(double time_s)>;

struct Problem {
  RigidBody body;
  RigidState initial;
  double end_time_s;
  LoadsAt loads;
  std::function<ExactState(double)> exact;
};

std::vector<double> errors(const Problem& p, AttitudeKind kind) {
  std::vector<double> e;
  for (int n : steps) {
    RigidState s0 = p.initial;
    s0.attitude = convert_attitude(s0.attitude, kind);
    RigidIntegrator integ(p.body, s0);
    const double dt = p.end_time_s / n;
    for (int k = 0; k < n; ++k) integ.step(p.loads(k * dt), dt);
    e.push_back(test::state_error(integ.state(), p.exact(p.end_time_s)));
  }
  return e;
}

void expect_second_order(const Problem& p, const std::string& name) {
  for (AttitudeKind kind : {AttitudeKind::euler, AttitudeKind::quaternion}) {
    const std::vector<double> e = errors(p, kind);
    const std::string label = name + (kind == AttitudeKind::euler ? " (euler)" : " (quaternion)");
    test::report(label, steps, e);
    for (double order : test::observed_orders(e)) EXPECT_GE(order, 1.9) << label;
    EXPECT_LT(e.back(), 1e-2) << label;  // 200 steps over 2 s, metres and radians
  }
}

// Diagonal inertia, spin about the principal x axis, constant earth-axis force and gravity: the
// attitude turns uniformly, the centre of mass follows a parabola, and the body-axis velocity
// (the integrated variable) rotates through the w x V term.
TEST(SixDofOrder, ConstantEarthForceWithPrincipalSpin) {
  MassProperties m;
  m.ixz_kg_m2 = 0.0;
  const RigidBody body = make_rigid_body(m);
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::euler, 0.1, 0.2, 0.3);
  s0.velocity_m_per_s = {10.0, 1.0, -0.5};
  s0.angular_velocity_rad_per_s = {3.0, 0.0, 0.0};
  const Eigen::Vector3d force_earth(2.0, -1.0, 3.0);
  const Eigen::Matrix3d r0 = body_to_earth(s0.attitude);
  const Eigen::Vector3d v0 = r0 * s0.velocity_m_per_s, a = force_earth / m.mass_kg + gravity;
  Problem p{body, s0, 2.0,
            [&](double) {
              Loads l;
              l.force_earth_N = force_earth;
              return l;
            },
            [&](double t) {
              const Eigen::Matrix3d r = r0 * rotation_exp(t * s0.angular_velocity_rad_per_s);
              return ExactState{v0 * t + 0.5 * a * t * t, r.transpose() * (v0 + a * t),
                                s0.angular_velocity_rad_per_s, r};
            }};
  expect_second_order(p, "earth force + principal spin");
}

// Spherical body spinning steadily about a skew axis with a constant body-axis force: the force
// turns with the body, x(t) = x0 + V0 t + g t^2 / 2 + R0 A2(t) F / m in closed form.
TEST(SixDofOrder, BodyForceWithSkewSpin) {
  const RigidBody body = make_rigid_body({2.0, 0.1, 0.1, 0.1, 0.0, 0.0, 0.0});
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::euler, -0.3, 0.4, 1.0);
  s0.velocity_m_per_s = {5.0, -1.0, 2.0};
  s0.angular_velocity_rad_per_s = {0.8, -1.1, 0.6};
  const Eigen::Vector3d force_body(1.0, 2.0, -0.5);
  const Eigen::Vector3d w = s0.angular_velocity_rad_per_s;
  const double wn = w.norm();
  const Eigen::Matrix3d k = skew(w / wn), i3 = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d r0 = body_to_earth(s0.attitude);
  const Eigen::Vector3d v0 = r0 * s0.velocity_m_per_s, fm = force_body / 2.0;
  Problem p{
      body, s0, 2.0,
      [&](double) {
        Loads l;
        l.force_body_N = force_body;
        return l;
      },
      [&](double t) {
        const double c = std::cos(wn * t), s = std::sin(wn * t);
        const Eigen::Matrix3d a1 = t * i3 + (1.0 - c) / wn * k + (t - s / wn) * k * k;
        const Eigen::Matrix3d a2 = 0.5 * t * t * i3 + (t / wn - s / (wn * wn)) * k +
                                   (0.5 * t * t - (1.0 - c) / (wn * wn)) * k * k;
        const Eigen::Matrix3d r = r0 * rotation_exp(t * w);
        const Eigen::Vector3d ve = v0 + gravity * t + r0 * a1 * fm;
        return ExactState{v0 * t + 0.5 * gravity * t * t + r0 * a2 * fm, r.transpose() * ve, w, r};
      }};
  expect_second_order(p, "body force + skew spin");
}

// Torque-free axially symmetric body whose symmetry axis is skew to the body axes (all three
// products of inertia non-zero): the angular velocity precesses (gyroscopic coupling of Eq. 8),
// R(t) = exp(t [h_e / J]x) R0 exp(t lambda [e]x), and gravity acts on the centre of mass.
TEST(SixDofOrder, TorqueFreeSymmetricTopWithFullTensor) {
  const double ia = 0.05, jt = 0.12;
  const Eigen::Vector3d e = Eigen::Vector3d(1.0, 0.3, -0.4).normalized();
  const Eigen::Matrix3d tensor = jt * Eigen::Matrix3d::Identity() + (ia - jt) * e * e.transpose();
  const RigidBody body = make_rigid_body(mass_properties_from_tensor(4.0, tensor));
  EXPECT_GT(std::abs(body.mass.ixy_kg_m2), 1e-3);
  EXPECT_GT(std::abs(body.mass.iyz_kg_m2), 1e-3);
  EXPECT_GT(std::abs(body.mass.ixz_kg_m2), 1e-3);
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::euler, 0.2, -0.3, 0.5);
  s0.velocity_m_per_s = {20.0, 0.0, 1.0};
  s0.angular_velocity_rad_per_s = {2.0, 0.7, -0.5};
  const Eigen::Matrix3d r0 = body_to_earth(s0.attitude);
  const Eigen::Vector3d h_earth = r0 * tensor * s0.angular_velocity_rad_per_s;
  const double lambda = (1.0 - ia / jt) * e.dot(s0.angular_velocity_rad_per_s);
  const Eigen::Vector3d v0 = r0 * s0.velocity_m_per_s;
  Problem p{body, s0, 2.0, [](double) { return Loads{}; },
            [&](double t) {
              const Eigen::Matrix3d r =
                  rotation_exp(t * h_earth / jt) * r0 * rotation_exp(t * lambda * e);
              return ExactState{v0 * t + 0.5 * gravity * t * t, r.transpose() * (v0 + gravity * t),
                                body.inverse_inertia * r.transpose() * h_earth, r};
            }};
  expect_second_order(p, "torque-free symmetric top");
}

// Time-varying loads through the coupled form: loads are known only at t_n and extrapolated to
// the midpoint (first step held constant). Earth-axis force F0 sin(W t) and a body-axis moment
// M0 cos(W t) n along the spin axis n of a spherical body.
TEST(SixDofOrder, ExtrapolatedTimeVaryingLoads) {
  const double mass = 3.0, inertia = 0.2, big_w = 4.0, w0 = 1.5, m0 = 0.3;
  const RigidBody body = make_rigid_body({mass, inertia, inertia, inertia, 0.0, 0.0, 0.0});
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 0.2, -0.5).normalized();
  const Eigen::Vector3d f0(6.0, -3.0, 9.0);
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::euler, 0.3, 0.1, -0.2);
  s0.velocity_m_per_s = {8.0, 0.5, 0.0};
  s0.angular_velocity_rad_per_s = w0 * n;
  const Eigen::Matrix3d r0 = body_to_earth(s0.attitude);
  const Eigen::Vector3d v0 = r0 * s0.velocity_m_per_s;
  Problem p{
      body, s0, 2.0,
      [&](double t) {
        Loads l;
        l.force_earth_N = f0 * std::sin(big_w * t);
        l.moment_body_N_m = m0 * std::cos(big_w * t) * n;
        return l;
      },
      [&](double t) {
        // I dw/dt = M0 cos(W t) n: w = (w0 + M0 sin(W t) / (I W)) n about a fixed axis.
        const double angle = w0 * t + m0 * (1.0 - std::cos(big_w * t)) / (inertia * big_w * big_w);
        const double rate = w0 + m0 * std::sin(big_w * t) / (inertia * big_w);
        const Eigen::Matrix3d r = r0 * rotation_exp(angle * n);
        const Eigen::Vector3d ve =
            v0 + gravity * t + f0 / mass * (1.0 - std::cos(big_w * t)) / big_w;
        const Eigen::Vector3d x = v0 * t + 0.5 * gravity * t * t +
                                  f0 / mass * (t / big_w - std::sin(big_w * t) / (big_w * big_w));
        return ExactState{x, r.transpose() * ve, rate * n, r};
      }};
  expect_second_order(p, "extrapolated time-varying loads");
}

}  // namespace
}  // namespace mtsflow::rigid
