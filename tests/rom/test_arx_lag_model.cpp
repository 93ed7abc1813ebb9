// A known continuous linear aerodynamic model on 4 modes (a rational-function approximation
// with one lag state per mode), sampled at ts under zero-order hold, stands in for CFD:
//   x_l' = -diag(beta) x_l + xi,   f_a = q (A_0 xi + A_1 x_l) + f_a0.
// Its exact discrete form is an ARX model of na = 1, nb = 2 (A_1 C^-1 similarity, see rom.md).
#include <gtest/gtest.h>

#include <iostream>

#include "engine/rom/arx_order_search.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "engine/rom/signal_3211.hpp"
#include "rom_test_support.hpp"

namespace mtsflow::rom {
namespace {

using test::Random;

constexpr double kTimeStep = 1e-4;

RomStateSpace lag_model() {
  Random rng(31);
  RomStateSpace c;
  c.continuous = true;
  const Eigen::Vector4d beta(60.0, 150.0, 300.0, 500.0);  // lag rates [1/s]
  c.a = -Eigen::MatrixXd(beta.asDiagonal());
  c.b = Eigen::MatrixXd::Identity(4, 4);
  const double q = 4154.0;  // dynamic pressure [Pa]
  c.c = q * (rng.matrix(4, 4, 0.5) + 2.0 * Eigen::MatrixXd::Identity(4, 4));
  c.d = q * rng.matrix(4, 4);
  c.f_a0 = Eigen::Vector4d(120.0, -30.0, 8.0, 1.5);
  return c;
}

Samples sample(const RomStateSpace& discrete, Samples s) {
  s.y = simulate_state_space(discrete, s.u);
  return s;
}

Samples verifying_free_vibration() {
  const Eigen::Vector4d f(9.5992, 38.1660, 48.3482, 91.5448), zeta(0.01, 0.02, 0.02, 0.03);
  const Eigen::Vector4d v0 = 2.0 * std::numbers::pi * 1e-3 * f;  // comparable amplitudes 1e-3
  return make_free_vibration(f, zeta, v0, kTimeStep, 3000);
}

TEST(ArxAerodynamicModel, PredictsDisjointFreeVibrationNoiseFree) {
  const RomStateSpace truth = discrete_from_continuous(lag_model(), kTimeStep);
  Signal3211Options o;
  o.time_step_s = kTimeStep;
  const Samples training = sample(truth, make_signal_3211(o));
  const Samples verifying = sample(truth, verifying_free_vibration());
  require_disjoint(training, verifying);
  const ArxModel m = fit_arx(training, {1, 2});
  const double err = relative_rms_error(simulate_arx(m, verifying.u, verifying.y), verifying.y);
  std::cout << "noise-free verifying relative RMS error = " << err << "\n";
  EXPECT_LT(err, 1e-6);
  EXPECT_LT((static_force(m) - truth.f_a0).norm() / truth.f_a0.norm(), 1e-8);
  // Eq. 12 of the identified model recovers the continuous lag poles -beta.
  const StabilityReport poles = stability_report(continuous_state_space(m));
  std::vector<double> s;
  for (const Pole& p : poles.poles) s.push_back(p.s.real());
  std::sort(s.begin(), s.end());
  const double beta[4] = {500.0, 300.0, 150.0, 60.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s[static_cast<size_t>(i)], -beta[i], 1e-6 * beta[i]);
}

TEST(ArxAerodynamicModel, OrderSearchPicksTheExactOrders) {
  const RomStateSpace truth = discrete_from_continuous(lag_model(), kTimeStep);
  Signal3211Options o;
  o.time_step_s = kTimeStep;
  const Samples training = sample(truth, make_signal_3211(o));
  const Samples verifying = sample(truth, verifying_free_vibration());
  OrderSearchOptions so;
  so.na_max = 3;
  so.nb_max = 3;
  const OrderSearchResult r = search_arx_orders(training, verifying, so);
  std::cout << format_order_table(r);
  EXPECT_EQ(r.best.na, 1);
  EXPECT_EQ(r.best.nb, 2);
}

TEST(ArxAerodynamicModel, MeasurementNoiseStaysWithinTheStatedBound) {
  const RomStateSpace truth = discrete_from_continuous(lag_model(), kTimeStep);
  Signal3211Options o;
  o.time_step_s = kTimeStep;
  Samples training = sample(truth, make_signal_3211(o));
  const Samples verifying = sample(truth, verifying_free_vibration());
  // Gaussian noise of 1e-4 of each output's standard deviation on the training outputs.
  Random rng(32);
  for (Eigen::Index j = 0; j < training.y.cols(); ++j) {
    const auto col = training.y.col(j);
    const double sigma = 1e-4 * std::sqrt((col.array() - col.mean()).square().mean());
    for (Eigen::Index k = 0; k < training.y.rows(); ++k) training.y(k, j) += sigma * rng.normal();
  }
  const ArxModel m = fit_arx(training, {1, 2});
  const double err = relative_rms_error(simulate_arx(m, verifying.u, verifying.y), verifying.y);
  std::cout << "noise 1e-4: verifying relative RMS error = " << err << "\n";
  EXPECT_LT(err, 5e-2);  // measured 9.7e-3: the lag pole near z = 1 amplifies the noise
}

}  // namespace
}  // namespace mtsflow::rom
