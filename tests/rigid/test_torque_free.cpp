// Torque-free motion of the store (asymmetric, Ixz != 0): conservation of kinetic energy and
// angular momentum, and the intermediate-axis instability against stable spin about the major and
// minor axes.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/rigid/integrator.hpp"
#include "engine/rigid/invariants.hpp"
#include "rigid_test_util.hpp"

namespace mtsflow::rigid {
namespace {

RigidBody store_in_vacuum() {
  return make_rigid_body(store_mass_properties(), Eigen::Vector3d::Zero());
}

struct Drift {
  double energy, momentum_magnitude, momentum_earth;  // max relative deviation per unit time
};

Drift conservation(AttitudeKind kind, double dt, double end_time_s) {
  const RigidBody body = store_in_vacuum();
  RigidState s0;
  s0.attitude = make_attitude(kind, 0.2, -0.4, 0.7);
  s0.velocity_m_per_s = {3.0, -1.0, 0.5};
  s0.angular_velocity_rad_per_s = {4.0, 1.5, -2.0};
  RigidIntegrator integ(body, s0);
  const double e0 = kinetic_energy_J(body, s0);
  const Eigen::Vector3d h0 = angular_momentum_earth(body, s0);
  Drift d{0, 0, 0};
  const int n = static_cast<int>(std::lround(end_time_s / dt));
  for (int k = 0; k < n; ++k) {
    integ.step(Loads{}, dt);
    const RigidState& s = integ.state();
    d.energy = std::max(d.energy, std::abs(kinetic_energy_J(body, s) - e0) / e0);
    d.momentum_magnitude =
        std::max(d.momentum_magnitude,
                 std::abs(angular_momentum_body(body, s).norm() - h0.norm()) / h0.norm());
    d.momentum_earth =
        std::max(d.momentum_earth, (angular_momentum_earth(body, s) - h0).norm() / h0.norm());
  }
  d.energy /= end_time_s;
  d.momentum_magnitude /= end_time_s;
  d.momentum_earth /= end_time_s;
  return d;
}

// The implicit midpoint rule keeps the quadratic invariants w.Iw and |Iw|^2 of Euler's equations
// exactly (to the Newton tolerance); the earth-axis vector R I w depends on the attitude and is
// kept to the scheme's second-order accuracy.
TEST(SixDofTorqueFree, StoreConservesEnergyAndAngularMomentum) {
  // Fine step: every invariant to 1e-8 relative per second. The h_earth error oscillates with
  // the tumble (bounded, no drift), so it is measured over 2 s, several tumbling periods.
  const Drift d = conservation(AttitudeKind::quaternion, 5e-5, 2.0);
  std::printf(
      "[ measure  ] torque-free store (quaternion), dt = 5e-5 s, 2 s: energy %.2e, |h| %.2e, "
      "h_earth %.2e (relative per second)\n",
      d.energy, d.momentum_magnitude, d.momentum_earth);
  EXPECT_LT(d.energy, 1e-8);
  EXPECT_LT(d.momentum_magnitude, 1e-8);
  EXPECT_LT(d.momentum_earth, 1e-8);
  // At the coupled CFD/RBD step of the paper (0.01 s) the quadratic invariants still hold to
  // round-off, whatever the step and attitude form; h_earth to the scheme's accuracy.
  for (AttitudeKind kind : {AttitudeKind::quaternion, AttitudeKind::euler}) {
    const Drift coarse = conservation(kind, 1e-2, 10.0);
    std::printf(
        "[ measure  ] torque-free store (%s), dt = 1e-2 s, 10 s: energy %.2e, |h| %.2e, h_earth "
        "%.2e (relative per second)\n",
        kind == AttitudeKind::euler ? "euler" : "quaternion", coarse.energy,
        coarse.momentum_magnitude, coarse.momentum_earth);
    EXPECT_LT(coarse.energy, 1e-12);
    EXPECT_LT(coarse.momentum_magnitude, 1e-12);
    EXPECT_LT(coarse.momentum_earth, 1e-3);
  }
}

// Largest departure |w - (w.a) a| / |w| of the angular velocity from the initial spin axis a.
double departure(const RigidBody& body, const Eigen::Vector3d& axis, const Eigen::Vector3d& other,
                 double perturbation, double rate) {
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::quaternion, 0.0, 0.0, 0.0);
  s0.angular_velocity_rad_per_s = rate * (axis + perturbation * other);
  RigidIntegrator integ(body, s0);
  double worst = 0.0;
  for (int k = 0; k < 8000; ++k) {
    integ.step(Loads{}, 2e-3);
    const Eigen::Vector3d w = integ.state().angular_velocity_rad_per_s;
    worst = std::max(worst, (w - w.dot(axis) * axis).norm() / w.norm());
  }
  return worst;
}

TEST(SixDofTorqueFree, IntermediateAxisDepartsMajorAndMinorAxesDoNot) {
  const RigidBody body = store_in_vacuum();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.inertia_kg_m2);
  const Eigen::Matrix3d axes = eig.eigenvectors();  // minor, intermediate, major
  const double eps = 1e-6, rate = 2.0;
  const Eigen::Vector3d perturb = (axes.col(0) + axes.col(1) + axes.col(2)).normalized();
  const char* names[] = {"minor", "intermediate", "major"};
  double growth[3];
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d other = (perturb - perturb.dot(axes.col(a)) * axes.col(a)).normalized();
    const double d = departure(body, axes.col(a), other, eps, rate);
    growth[a] = d / eps;
    std::printf(
        "[ measure  ] spin %.1f rad/s about the %s axis (I = %.6f kg m^2), initial "
        "departure %.0e: largest departure in 16 s %.3e (x%.3g)\n",
        rate, names[a], eig.eigenvalues()(a), eps, d, growth[a]);
  }
  EXPECT_GT(growth[1], 1e4);  // grows by orders of magnitude (rate 0.63 w: e^25 before saturating)
  EXPECT_LT(growth[0], 3.0);  // stays on the perturbation's ellipse
  EXPECT_LT(growth[2], 3.0);
}

}  // namespace
}  // namespace mtsflow::rigid
