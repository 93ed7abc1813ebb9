// Stability of the SILMS scheme. The structural part (trapezoidal) is A-stable; a force that
// depends on the state is extrapolated explicitly and bounds the step:
//   explicit damping  Q = -c xi_dot (no stiffness):  stable for c dt / m < 1 (AB2 on the real
//   axis), explicit spring   Q = -kappa xi (no damping):     weakly unstable at every step,
//                     rho = 1 + (kappa dt^2)^2 / 8 + ...,
//   explicit spring with implicit structural damping: stable below a step dt*, unstable above.
// Each limit is tested with the integrator itself just below and just above it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/structure/silms.hpp"
#include "engine/structure/silms_stability.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

Eigen::MatrixXd scalar(double v) {
  return Eigen::MatrixXd::Constant(1, 1, v);
}

SilmsLinearProblem scalar_problem(double m, double g, double k, double ke, double ge) {
  return {scalar(m), scalar(g), scalar(k), scalar(ke), scalar(ge)};
}

// Runs the integrator with Q = -Ke xi - Ge v from xi = 1, v = omega (omega^2 = K + Ke + 1);
// returns max |(xi, v / omega)| over the last tenth of the run divided by its initial value.
double growth(const SilmsLinearProblem& p, double dt, long steps) {
  SilmsIntegrator silms(p.mass, p.damping, p.stiffness, dt);
  const double v_scale = std::sqrt((p.stiffness(0, 0) + p.explicit_stiffness(0, 0)) + 1.0);
  silms.reset(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, v_scale));
  double late = 0.0;
  for (long n = 0; n < steps; ++n) {
    silms.step([&](double, const Eigen::VectorXd& xi, const Eigen::VectorXd& v) {
      return Eigen::VectorXd(-p.explicit_stiffness * xi - p.explicit_damping * v);
    });
    if (n >= steps - steps / 10) {
      late = std::max(late, std::hypot(silms.xi()(0), silms.xi_dot()(0) / v_scale));
    }
  }
  return late / std::sqrt(2.0);
}

TEST(SilmsStability, StructuralPartIsAStable) {
  // Stiff undamped and damped modes at omega dt up to 2e4: rho <= 1, energy kept (to round-off,
  // which grows with omega dt through the conditioning of S).
  Eigen::MatrixXd m(2, 2), k(2, 2);
  m << 1.0, 0.2, 0.2, 0.5;
  k << 1e4, -2e3, -2e3, 4e6;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, 2);
  for (const double dt : {1e-4, 1e-2, 1.0, 10.0}) {
    for (const double c : {0.0, 0.1, 100.0}) {
      const SilmsLinearProblem p{m, c * m, k, zero, zero};
      EXPECT_LE(silms_spectral_radius(p, dt), 1.0 + 1e-12) << "dt " << dt << " c " << c;
    }
    SilmsIntegrator silms(m, zero, k, dt);
    silms.reset(Eigen::Vector2d(1.0, 0.01), Eigen::Vector2d(0.0, 5.0));
    const auto energy = [&] {
      return 0.5 * silms.xi_dot().dot(m * silms.xi_dot()) + 0.5 * silms.xi().dot(k * silms.xi());
    };
    const double e0 = energy();
    for (int n = 0; n < 1000; ++n) silms.step(Eigen::VectorXd::Zero(2));
    EXPECT_NEAR(energy(), e0, 1e-9 * e0) << "dt " << dt;
  }
  const SilmsLinearProblem p{m, zero, k, zero, zero};
  EXPECT_EQ(silms_stability_limit_s(p, 100.0), 100.0);
}

TEST(SilmsStability, ExplicitDampingLimitIsTheAb2Interval) {
  const double m = 2.0, c = 40.0;  // limit dt = m / c = 0.05 s
  const SilmsLinearProblem p = scalar_problem(m, 0.0, 0.0, 0.0, c);
  const double limit = silms_stability_limit_s(p, 1.0);
  RecordProperty("explicit_damping_limit_s", test::sci(limit));
  EXPECT_NEAR(limit, m / c, 1e-8 * m / c);
  // The integrator: a released free mass with explicit damping comes to rest below the limit
  // and blows up above it (v alternates in sign with growing amplitude).
  EXPECT_LT(growth(p, 0.98 * limit, 2000), 1.5);
  EXPECT_GT(growth(p, 1.02 * limit, 2000), 1e6);
}

TEST(SilmsStability, ExplicitSpringIsWeaklyUnstable) {
  const double kappa = 400.0;
  const SilmsLinearProblem p = scalar_problem(1.0, 0.0, 0.0, kappa, 0.0);
  for (const double z : {1e-2, 4e-2}) {
    const double dt = std::sqrt(z / kappa);
    const double rho = silms_spectral_radius(p, dt);
    EXPECT_NEAR(rho - 1.0, z * z / 8.0, 0.1 * z * z / 8.0) << "kappa dt^2 " << z;
  }
  // The integrator grows as predicted: amplitude ~ rho^n over n steps.
  const double dt = std::sqrt(4e-2 / kappa);
  const double rho = silms_spectral_radius(p, dt);
  const long steps = 20000;
  const double predicted = std::pow(rho, static_cast<double>(steps));
  const double measured = growth(p, dt, steps);
  RecordProperty("spring_growth_measured", test::sci(measured));
  EXPECT_GT(measured, 0.8 * predicted * std::pow(rho, -0.1 * static_cast<double>(steps)));
  EXPECT_LT(measured, 1.2 * predicted);
  EXPECT_GT(measured, 5.0);
}

TEST(SilmsStability, DampedExplicitSpringBoundedBelowLimitGrowsAbove) {
  // A 10 Hz mode with 2 % structural damping (implicit) and an equal explicit spring.
  const double omega = 2.0 * std::numbers::pi * 10.0, zeta = 0.02;
  const SilmsLinearProblem p =
      scalar_problem(1.0, 2.0 * zeta * omega, omega * omega, omega * omega, 0.0);
  const double limit = silms_stability_limit_s(p, 1.0);
  RecordProperty("damped_spring_limit_s", test::sci(limit));
  std::printf("explicit spring + 2%% damping: step limit %.6e s (omega dt = %.4f)\n", limit,
              omega * limit);
  EXPECT_GT(limit, 5e-3);
  EXPECT_LT(limit, 1e-2);
  EXPECT_LT(silms_spectral_radius(p, 0.95 * limit), 1.0);
  EXPECT_GT(silms_spectral_radius(p, 1.05 * limit), 1.0);
  EXPECT_LT(growth(p, 0.95 * limit, 20000), 1e-2);
  EXPECT_GT(growth(p, 1.05 * limit, 20000), 1e3);
  // Smaller steps stay stable (the stable set is an interval from 0).
  for (const double dt : {1e-5, 1e-4, 1e-3, 0.5 * limit}) {
    EXPECT_LT(silms_spectral_radius(p, dt), 1.0) << dt;
  }
}

}  // namespace
}  // namespace mtsflow::structure
