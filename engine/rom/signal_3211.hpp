#pragma once
// The "3211" multi-mode training signal (paper section 3.2, Fig. 6-7) and free-vibration
// verifying signals, as generalized displacements xi(t) sampled at the ROM step ts.
//
// Per mode: pulses of +3, -2, +1, -1 unit widths dt_p (a 3-2-1-1 train of alternating sign);
// modes excited one after the other, each train followed by a quiet gap so that the response to
// each mode is distinguishable; amplitudes a_j = amplitude * ratio_j (paper: 1 : 0.1 : 0.01 :
// 0.001). Unit width dt_p = 1 / (2 f_max), rounded to whole steps: the spectrum of the shortest
// (one-unit) pulse has its first zero at 1/dt_p = 2 f_max, so the band 0..f_max lies inside the
// main lobe of every pulse and holds most of the energy (measured by energy_fraction_below).
#include <Eigen/Dense>
#include <vector>

#include "engine/rom/samples.hpp"

namespace mtsflow::rom {

struct Signal3211Options {
  double time_step_s = 1e-4;                                    ///< ts
  double max_frequency_hz = 200.0;                              ///< f_max of the target band
  double amplitude = 1.0;                                       ///< amplitude of the first mode
  std::vector<double> amplitude_ratios{1.0, 0.1, 0.01, 0.001};  ///< one per mode
  double gap_units = 7.0;   ///< quiet time after each mode's train, in units dt_p
  double lead_units = 1.0;  ///< rest before the first pulse, in units dt_p
};

/// Unit pulse width dt_p = 1 / (2 f_max) rounded to a whole number of steps (>= 1), in steps.
/// Throws InputError when f_max or ts is not positive or dt_p < ts.
long pulse_width_steps(const Signal3211Options& options);

/// xi(t_k), k = 0..steps-1, one column per mode (mode count = amplitude_ratios.size()).
Samples make_signal_3211(const Signal3211Options& options);

/// One-sided amplitude spectrum of a uniformly sampled signal (Eigen FFT).
struct Spectrum {
  Eigen::VectorXd frequency_hz;  ///< k / (N ts), k = 0..N/2
  Eigen::VectorXd amplitude;     ///< |X_k| * 2/N (DC and Nyquist bins * 1/N)
};
Spectrum amplitude_spectrum(const Eigen::VectorXd& signal, double time_step_s);

/// Fraction of the spectral energy (sum of amplitude^2 over bins) at frequencies <= f.
double energy_fraction_below(const Spectrum& spectrum, double frequency_hz);

/// Free vibration of uncoupled damped modes from rest position with initial rates v0:
/// xi_j(t) = v0_j / omega_dj exp(-zeta_j omega_j t) sin(omega_dj t),
/// omega_dj = omega_j sqrt(1 - zeta_j^2) (paper: "disturbance velocity of the first mode 0.001").
Samples make_free_vibration(const Eigen::VectorXd& frequencies_hz,
                            const Eigen::VectorXd& damping_ratios,
                            const Eigen::VectorXd& initial_rates, double time_step_s, long steps);

}  // namespace mtsflow::rom
