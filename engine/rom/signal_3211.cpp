#include "engine/rom/signal_3211.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

long pulse_width_steps(const Signal3211Options& o) {
  if (!(o.time_step_s > 0.0) || !std::isfinite(o.time_step_s)) {
    throw InputError("rom.signal.time_step_s: expected a positive time step, found " +
                     std::to_string(o.time_step_s));
  }
  if (!(o.max_frequency_hz > 0.0) || !std::isfinite(o.max_frequency_hz)) {
    throw InputError("rom.signal.max_frequency_hz: expected a positive frequency, found " +
                     std::to_string(o.max_frequency_hz));
  }
  const double width_s = 1.0 / (2.0 * o.max_frequency_hz);
  const long steps = std::lround(width_s / o.time_step_s);
  if (steps < 1) {
    throw InputError(
        "rom.signal.max_frequency_hz: pulse width 1/(2 f_max) = " + std::to_string(width_s) +
        " s is shorter than the time step " + std::to_string(o.time_step_s) + " s");
  }
  return steps;
}

Samples make_signal_3211(const Signal3211Options& o) {
  const long unit = pulse_width_steps(o);
  if (o.amplitude_ratios.empty()) {
    throw InputError("rom.signal.amplitude_ratios: expected one ratio per mode, found none");
  }
  for (const double r : o.amplitude_ratios) {
    if (!std::isfinite(r) || r == 0.0) {
      throw InputError("rom.signal.amplitude_ratios: expected finite non-zero ratios, found " +
                       std::to_string(r));
    }
  }
  if (!(o.gap_units >= 0.0) || !(o.lead_units >= 0.0)) {
    throw InputError("rom.signal.gap_units/lead_units: expected non-negative values");
  }
  const long lead = std::lround(o.lead_units * static_cast<double>(unit));
  const long gap = std::lround(o.gap_units * static_cast<double>(unit));
  const long train = 7 * unit;
  const auto modes = static_cast<Eigen::Index>(o.amplitude_ratios.size());
  const long steps = lead + modes * (train + gap) + 1;
  Samples s;
  s.name = "3211 training signal";
  s.time_step_s = o.time_step_s;
  s.u = Eigen::MatrixXd::Zero(steps, modes);
  constexpr int widths[4] = {3, 2, 1, 1};
  constexpr double signs[4] = {1.0, -1.0, 1.0, -1.0};
  for (Eigen::Index j = 0; j < modes; ++j) {
    long k = lead + j * (train + gap);
    const double a = o.amplitude * o.amplitude_ratios[static_cast<size_t>(j)];
    for (int p = 0; p < 4; ++p) {
      for (long q = 0; q < widths[p] * unit; ++q) s.u(k++, j) = signs[p] * a;
    }
  }
  return s;
}

Spectrum amplitude_spectrum(const Eigen::VectorXd& signal, double time_step_s) {
  const auto n = static_cast<size_t>(signal.size());
  if (n < 2 || !(time_step_s > 0.0)) {
    throw InputError("amplitude_spectrum: expected at least 2 samples and a positive time step");
  }
  std::vector<double> in(signal.data(), signal.data() + n);
  std::vector<std::complex<double>> out;
  Eigen::FFT<double> fft;
  fft.fwd(out, in);
  const size_t half = n / 2 + 1;
  Spectrum s;
  s.frequency_hz.resize(static_cast<Eigen::Index>(half));
  s.amplitude.resize(static_cast<Eigen::Index>(half));
  const double nd = static_cast<double>(n);
  for (size_t k = 0; k < half; ++k) {
    const bool single = (k == 0) || (n % 2 == 0 && k == n / 2);
    const auto i = static_cast<Eigen::Index>(k);
    s.frequency_hz(i) = static_cast<double>(k) / (nd * time_step_s);
    s.amplitude(i) = std::abs(out[k]) * (single ? 1.0 : 2.0) / nd;
  }
  return s;
}

double energy_fraction_below(const Spectrum& s, double frequency_hz) {
  const double total = s.amplitude.squaredNorm();
  if (total == 0.0) return 1.0;
  double below = 0.0;
  for (Eigen::Index k = 0; k < s.amplitude.size(); ++k) {
    if (s.frequency_hz(k) <= frequency_hz) below += s.amplitude(k) * s.amplitude(k);
  }
  return below / total;
}

Samples make_free_vibration(const Eigen::VectorXd& frequencies_hz,
                            const Eigen::VectorXd& damping_ratios,
                            const Eigen::VectorXd& initial_rates, double time_step_s, long steps) {
  const Eigen::Index modes = frequencies_hz.size();
  if (damping_ratios.size() != modes || initial_rates.size() != modes || steps < 1 ||
      !(time_step_s > 0.0)) {
    throw InputError(
        "make_free_vibration: expected one frequency, damping ratio and initial rate "
        "per mode, a positive step count and time step");
  }
  for (Eigen::Index j = 0; j < modes; ++j) {
    if (!(frequencies_hz(j) > 0.0) || !(damping_ratios(j) >= 0.0) || !(damping_ratios(j) < 1.0)) {
      throw InputError("make_free_vibration: mode " + std::to_string(j + 1) +
                       ": expected frequency > 0 and 0 <= damping ratio < 1");
    }
  }
  Samples s;
  s.name = "free-vibration verifying signal";
  s.time_step_s = time_step_s;
  s.u.resize(steps, modes);
  for (Eigen::Index j = 0; j < modes; ++j) {
    const double w = 2.0 * std::numbers::pi * frequencies_hz(j);
    const double z = damping_ratios(j);
    const double wd = w * std::sqrt(1.0 - z * z);
    for (long k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * time_step_s;
      s.u(k, j) = initial_rates(j) / wd * std::exp(-z * w * t) * std::sin(wd * t);
    }
  }
  return s;
}

}  // namespace mtsflow::rom
