// Free vibration of the 4-mode AGARD 445.6 model in vacuum, released from the static deflection
// under the store's weight: frequencies, energy conservation (ts = 1e-4 s, 1e5 steps).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/structure/silms.hpp"
#include "engine/structure/static_deflection.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

// Frequency [Hz] of a sampled oscillation from its zero crossings (linear interpolation between
// samples, least-squares line through crossing time against crossing index = half periods).
double zero_crossing_frequency_hz(const std::vector<double>& x, double time_step_s) {
  std::vector<double> crossings;
  for (std::size_t n = 0; n + 1 < x.size(); ++n) {
    if ((x[n] < 0.0) != (x[n + 1] < 0.0)) {
      crossings.push_back((static_cast<double>(n) + x[n] / (x[n] - x[n + 1])) * time_step_s);
    }
  }
  const auto count = static_cast<double>(crossings.size());
  double sk = 0.0, st = 0.0, skk = 0.0, skt = 0.0;
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const auto kk = static_cast<double>(k);
    sk += kk;
    st += crossings[k];
    skk += kk * kk;
    skt += kk * crossings[k];
  }
  const double half_period_s = (count * skt - sk * st) / (count * skk - sk * sk);
  return 0.5 / half_period_s;
}

TEST(SilmsAgardFreeVibration, FrequenciesAndEnergyAtTs1em4) {
  const ModalModel model = test::agard_model(4);
  const StaticDeflection released(model, test::store_attachment_m(),
                                  {0.0, 0.0, -test::store_weight_n});
  const double ts = 1e-4;
  const long steps = 100000;
  SilmsIntegrator silms(model, ts);
  silms.reset(released.xi(), Eigen::VectorXd::Zero(4));
  const Eigen::VectorXd no_force = Eigen::VectorXd::Zero(4);
  std::vector<std::vector<double>> history(4, std::vector<double>{});
  for (auto& h : history) h.reserve(steps + 1);
  const double energy0 = modal_energy(model, silms.xi(), silms.xi_dot());
  double drift = 0.0;
  for (long n = 0; n <= steps; ++n) {
    for (int i = 0; i < 4; ++i) history[i].push_back(silms.xi()(i));
    drift = std::max(drift, std::abs(modal_energy(model, silms.xi(), silms.xi_dot()) - energy0));
    if (n < steps) silms.step(no_force);
  }
  const double relative_drift = drift / energy0;
  RecordProperty("energy_drift_relative", test::sci(relative_drift));
  EXPECT_LT(relative_drift, 1e-6);
  for (int i = 0; i < 4; ++i) {
    const double f = zero_crossing_frequency_hz(history[i], ts);
    const double reference = agard445::frequencies_hz[i];
    const double error = std::abs(f - reference) / reference;
    // The trapezoidal rule's own frequency: omega_h = (2 / ts) atan(omega ts / 2).
    const double omega = std::sqrt(agard445::generalized_stiffness[i]);
    const double scheme_hz = 2.0 / ts * std::atan(0.5 * omega * ts) / (2.0 * std::numbers::pi);
    RecordProperty("mode" + std::to_string(i + 1) + "_frequency_hz", test::sci(f));
    RecordProperty("mode" + std::to_string(i + 1) + "_relative_error", test::sci(error));
    EXPECT_LT(error, 5e-4) << "mode " << i + 1 << ": " << f << " Hz";
    EXPECT_NEAR(f, scheme_hz, 1e-7 * scheme_hz) << "mode " << i + 1;
    std::printf("mode %d: %.6f Hz (reference %.4f, error %.3e %%, scheme %.6f)\n", i + 1, f,
                reference, 100.0 * error, scheme_hz);
  }
  std::printf("energy drift over %ld steps: %.3e relative\n", steps, relative_drift);
}

}  // namespace
}  // namespace mtsflow::structure
