// The 3211 training signal, its spectrum and the free-vibration verifying signal (paper 3.2).
#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/rom/signal_3211.hpp"

namespace mtsflow::rom {
namespace {

TEST(Signal3211, PulseTrainShapeAndAmplitudeRatios) {
  Signal3211Options o;  // ts = 1e-4 s, f_max = 200 Hz: dt_p = 2.5 ms = 25 steps
  EXPECT_EQ(pulse_width_steps(o), 25);
  const Samples s = make_signal_3211(o);
  ASSERT_EQ(s.u.cols(), 4);
  const long unit = 25, lead = 25, period = 14 * unit;
  EXPECT_EQ(s.u.rows(), lead + 4 * period + 1);
  for (Eigen::Index j = 0; j < 4; ++j) {
    const double a = o.amplitude_ratios[static_cast<size_t>(j)];
    EXPECT_DOUBLE_EQ(s.u.col(j).cwiseAbs().maxCoeff(), a);
    const long start = lead + j * period;
    EXPECT_EQ(s.u(start - 1, j), 0.0);
    EXPECT_EQ(s.u(start, j), a);  // 3 units up
    EXPECT_EQ(s.u(start + 3 * unit - 1, j), a);
    EXPECT_EQ(s.u(start + 3 * unit, j), -a);         // 2 units down
    EXPECT_EQ(s.u(start + 5 * unit, j), a);          // 1 unit up
    EXPECT_EQ(s.u(start + 6 * unit, j), -a);         // 1 unit down
    EXPECT_EQ(s.u(start + 7 * unit, j), 0.0);        // quiet gap
    EXPECT_NEAR(s.u.col(j).sum(), a * unit, 1e-12);  // (3 - 2 + 1 - 1) units
  }
  // Modes in sequence: at most one mode moves at any time.
  for (Eigen::Index k = 0; k < s.u.rows(); ++k) {
    EXPECT_LE((s.u.row(k).array() != 0.0).count(), 1) << "step " << k;
  }
}

TEST(Signal3211, SpectrumOfASineHasItsPeakAndAmplitude) {
  const double ts = 1e-3;
  Eigen::VectorXd x(1000);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    x(k) = 0.5 + 2.0 * std::sin(2.0 * std::numbers::pi * 50.0 * static_cast<double>(k) * ts);
  }
  const Spectrum sp = amplitude_spectrum(x, ts);
  ASSERT_EQ(sp.amplitude.size(), 501);
  EXPECT_NEAR(sp.frequency_hz(50), 50.0, 1e-12);
  EXPECT_NEAR(sp.amplitude(50), 2.0, 1e-10);
  EXPECT_NEAR(sp.amplitude(0), 0.5, 1e-10);
  EXPECT_NEAR(energy_fraction_below(sp, 49.0), 0.25 / (0.25 + 4.0), 1e-10);
  EXPECT_NEAR(energy_fraction_below(sp, 60.0), 1.0, 1e-10);
}

TEST(Signal3211, BandUpToMaxFrequencyHoldsMostEnergy) {
  const Samples s = make_signal_3211({});
  for (Eigen::Index j = 0; j < 4; ++j) {
    const Spectrum sp = amplitude_spectrum(s.u.col(j), s.time_step_s);
    const double below = energy_fraction_below(sp, 200.0);
    std::cout << "mode " << j + 1 << ": energy fraction below 200 Hz = " << below
              << ", below 400 Hz = " << energy_fraction_below(sp, 400.0) << "\n";
    EXPECT_GT(below, 0.75);                             // measured 0.782
    EXPECT_GT(energy_fraction_below(sp, 400.0), 0.90);  // 2 f_max: main lobe of the 1-unit pulse
  }
}

TEST(Signal3211, BadInputIsRefused) {
  Signal3211Options o;
  o.max_frequency_hz = 2e4;  // dt_p = 25 us < ts = 100 us
  EXPECT_THROW(pulse_width_steps(o), InputError);
  o = {};
  o.amplitude_ratios = {1.0, 0.0};
  EXPECT_THROW(make_signal_3211(o), InputError);
  o = {};
  o.time_step_s = -1.0;
  EXPECT_THROW(make_signal_3211(o), InputError);
}

TEST(Signal3211, FreeVibrationVerifyingSamplesAreDisjointFromTraining) {
  const Samples training = make_signal_3211({});
  const Eigen::Vector4d f(9.5992, 38.1660, 48.3482, 91.5448), zeta(0.02, 0.02, 0.02, 0.02);
  const Eigen::Vector4d v0(0.001, 0.0, 0.0, 0.0);
  const Samples verifying = make_free_vibration(f, zeta, v0, 1e-4, 3000);
  EXPECT_NEAR(verifying.u(1, 0), 0.001 * 1e-4, 1e-10);  // xi ~ v0 t near t = 0
  EXPECT_EQ(shared_sample_count(training.u, verifying.u), 0);
  EXPECT_NO_THROW(require_disjoint(training, verifying));
  Samples reused = verifying;
  reused.u = training.u.middleRows(100, 200);
  EXPECT_EQ(shared_sample_count(training.u, reused.u), 100);  // 100 moving + 100 at rest
  EXPECT_THROW(require_disjoint(training, reused), InputError);
}

}  // namespace
}  // namespace mtsflow::rom
