// SILMS: observed order of accuracy against exact solutions (forced damped oscillator; coupled
// modes with a state-dependent force), consistency with Eq. 6, restart and input checks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/structure/silms.hpp"
#include "engine/structure/state_space.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

// xi'' + 2 zeta w xi' + w^2 xi = F0 cos(W t + phase), xi(0) = x0, xi'(0) = v0 (underdamped).
struct ForcedOscillator {
  double omega = 2.0 * std::numbers::pi * 1.5, zeta = 0.05;
  double force = 3.0, forcing_omega = 2.0 * std::numbers::pi * 2.3, phase = 0.7;
  double x0 = 0.2, v0 = -1.0;

  std::complex<double> amplitude() const {
    return force * std::polar(1.0, phase) /
           std::complex<double>(omega * omega - forcing_omega * forcing_omega,
                                2.0 * zeta * omega * forcing_omega);
  }
  // Exact displacement and velocity: particular solution plus the decaying transient.
  std::array<double, 2> exact(double t) const {
    const std::complex<double> i(0.0, 1.0);
    const auto xp = [&](double s) {
      return (amplitude() * std::exp(i * forcing_omega * s)).real();
    };
    const auto vp = [&](double s) {
      return (i * forcing_omega * amplitude() * std::exp(i * forcing_omega * s)).real();
    };
    const double sigma = zeta * omega, wd = omega * std::sqrt(1.0 - zeta * zeta);
    const double c1 = x0 - xp(0.0), c2 = (v0 - vp(0.0) + sigma * c1) / wd;
    const double e = std::exp(-sigma * t), c = std::cos(wd * t), s = std::sin(wd * t);
    return {xp(t) + e * (c1 * c + c2 * s),
            vp(t) + e * ((-sigma * c1 + wd * c2) * c + (-sigma * c2 - wd * c1) * s)};
  }
};

std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t k = 1; k < errors.size(); ++k) {
    orders.push_back(std::log2(errors[k - 1] / errors[k]));
  }
  return orders;
}

TEST(SilmsOrder, ForcedDampedOscillatorIsSecondOrder) {
  const ForcedOscillator p;
  const double final_time_s = 2.0;
  const Eigen::MatrixXd m = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Constant(1, 1, 2.0 * p.zeta * p.omega);
  const Eigen::MatrixXd k = Eigen::MatrixXd::Constant(1, 1, p.omega * p.omega);
  const SilmsIntegrator::ForceFunction force = [&](double t, const Eigen::VectorXd&,
                                                   const Eigen::VectorXd&) {
    return Eigen::VectorXd::Constant(1, p.force * std::cos(p.forcing_omega * t + p.phase));
  };
  std::vector<double> errors;
  for (const long steps : {100L, 200L, 400L, 800L}) {
    SilmsIntegrator silms(m, g, k, final_time_s / static_cast<double>(steps));
    silms.reset(Eigen::VectorXd::Constant(1, p.x0), Eigen::VectorXd::Constant(1, p.v0));
    silms.advance(force, steps);
    ASSERT_NEAR(silms.time_s(), final_time_s, 1e-12);
    const auto exact = p.exact(final_time_s);
    errors.push_back(
        std::hypot(silms.xi()(0) - exact[0], (silms.xi_dot()(0) - exact[1]) / p.omega));
  }
  const std::vector<double> orders = observed_orders(errors);
  for (std::size_t j = 0; j < orders.size(); ++j) {
    RecordProperty("order_" + std::to_string(j), test::sci(orders[j]));
    std::printf("forced oscillator: error %.3e -> %.3e, order %.4f\n", errors[j], errors[j + 1],
                orders[j]);
    EXPECT_GE(orders[j], 1.9);
    EXPECT_LE(orders[j], 2.1);
  }
}

// Three coupled modes (non-diagonal M, G, K) with an explicit, state-dependent force
// Q = -Ke xi - Ge xi_dot (non-symmetric, like aerodynamic stiffness and damping): the exact
// solution is exp(Ac t) x0 with Ac the state matrix of the combined system.
TEST(SilmsOrder, CoupledModesWithStateDependentForceAreSecondOrder) {
  Eigen::MatrixXd m(3, 3), k(3, 3), ke(3, 3), ge(3, 3);
  m << 2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0;
  k << 400.0, -50.0, 10.0, -50.0, 900.0, -30.0, 10.0, -30.0, 2500.0;
  ke << 50.0, 20.0, 0.0, -10.0, 30.0, 5.0, 0.0, 8.0, 40.0;
  ge << 0.5, 0.1, 0.0, -0.1, 0.3, 0.0, 0.0, 0.2, 0.4;
  const Eigen::MatrixXd g = 0.01 * k + 0.2 * m;
  const StateSpace combined = modal_state_space(m, g + ge, k + ke);
  Eigen::VectorXd x0(6);
  x0 << 0.1, -0.05, 0.02, 0.0, 1.0, -0.5;
  const double final_time_s = 1.0;
  const Eigen::VectorXd exact = (combined.a * final_time_s).exp() * x0;
  const SilmsIntegrator::ForceFunction force = [&](double, const Eigen::VectorXd& xi,
                                                   const Eigen::VectorXd& v) {
    return Eigen::VectorXd(-ke * xi - ge * v);
  };
  std::vector<double> errors;
  for (const long steps : {200L, 400L, 800L, 1600L}) {
    SilmsIntegrator silms(m, g, k, final_time_s / static_cast<double>(steps));
    silms.reset(x0.head(3), x0.tail(3));
    silms.advance(force, steps);
    errors.push_back((silms.xi() - exact.head(3)).norm() +
                     (silms.xi_dot() - exact.tail(3)).norm() / 50.0);
  }
  for (const double order : observed_orders(errors)) {
    std::printf("coupled modes, explicit state-dependent force: order %.4f\n", order);
    EXPECT_GE(order, 1.9);
  }
}

// One post-start-up step is the trapezoidal rule of Eq. 6 with the extrapolated force.
TEST(SilmsOrder, StepIsTrapezoidalRuleOfTheStateSpace) {
  Eigen::MatrixXd m(2, 2), g(2, 2), k(2, 2);
  m << 1.5, 0.2, 0.2, 1.0;
  g << 0.3, 0.05, 0.05, 0.2;
  k << 200.0, -20.0, -20.0, 500.0;
  const double dt = 0.01;
  SilmsIntegrator silms(m, g, k, dt);
  SilmsState state;
  state.xi = Eigen::Vector2d(0.1, -0.2);
  state.xi_dot = Eigen::Vector2d(1.0, 0.4);
  state.previous_force = Eigen::Vector2d(3.0, -1.0);
  silms.set_state(state);
  const Eigen::Vector2d q(2.0, 0.5);
  silms.step(q);
  const StateSpace s = modal_state_space(m, g, k);
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(4, 4);
  Eigen::VectorXd x(4);
  x << state.xi, state.xi_dot;
  const Eigen::VectorXd q_star = 1.5 * q - 0.5 * state.previous_force;
  const Eigen::VectorXd expected =
      (id - 0.5 * dt * s.a).lu().solve((id + 0.5 * dt * s.a) * x + dt * s.b * q_star);
  EXPECT_LT((silms.xi() - expected.head(2)).norm(), 1e-14);
  EXPECT_LT((silms.xi_dot() - expected.tail(2)).norm(), 1e-12);
  EXPECT_EQ(silms.step_count(), 1);
  EXPECT_DOUBLE_EQ(silms.time_s(), dt);
}

TEST(SilmsRestart, SavedStateContinuesBitForBit) {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Zero(2, 2);
  const Eigen::MatrixXd k = Eigen::Vector2d(100.0, 400.0).asDiagonal();
  const SilmsIntegrator::ForceFunction force = [](double t, const Eigen::VectorXd& xi,
                                                  const Eigen::VectorXd&) {
    return Eigen::VectorXd(Eigen::Vector2d(std::sin(3.0 * t) - 5.0 * xi(1), 0.5 - 2.0 * xi(0)));
  };
  SilmsIntegrator straight(m, g, k, 1e-3);
  straight.reset(Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.0, 1.0), 0.25);
  straight.advance(force, 500);
  const SilmsState saved = straight.state();
  straight.advance(force, 500);
  SilmsIntegrator restarted(m, g, k, 1e-3);
  restarted.set_state(saved);
  restarted.advance(force, 500);
  EXPECT_EQ(restarted.xi(), straight.xi());
  EXPECT_EQ(restarted.xi_dot(), straight.xi_dot());
  EXPECT_EQ(restarted.time_s(), straight.time_s());
  EXPECT_DOUBLE_EQ(straight.time_s(), 1.25);
  // The force as a vector gives the same bits as the callback.
  SilmsIntegrator by_vector(m, g, k, 1e-3);
  by_vector.set_state(saved);
  for (int n = 0; n < 500; ++n) {
    by_vector.step(force(by_vector.time_s(), by_vector.xi(), by_vector.xi_dot()));
  }
  EXPECT_EQ(by_vector.xi(), straight.xi());
}

TEST(SilmsErrors, BadSizesAndStepsAreRunErrors) {
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(SilmsIntegrator(id, id, Eigen::MatrixXd::Identity(3, 3), 1e-3), RunError);
  EXPECT_THROW(SilmsIntegrator(id, id, id, 0.0), RunError);
  EXPECT_THROW(SilmsIntegrator(id, id, id, std::nan("")), RunError);
  EXPECT_THROW(SilmsIntegrator(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 2),
                               Eigen::MatrixXd::Zero(2, 2), 1e-3),
               RunError);
  SilmsIntegrator silms(id, id, id, 1e-3);
  EXPECT_THROW(silms.step(Eigen::VectorXd::Zero(3)), RunError);
  EXPECT_THROW(silms.reset(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)), RunError);
}

}  // namespace
}  // namespace mtsflow::structure
