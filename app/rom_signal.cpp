// `mtsflow rom signal CASE`: the 3211 training signal and the free-vibration verifying signal of
// the case's [rom] table (paper section 3.2, Fig. 6-7), their amplitude spectra with the energy
// check, and, with [rom.reference_model], the forces of that known model (the stand-in for CFD).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>

#include "app/modal.hpp"
#include "app/rom_common.hpp"
#include "engine/core/error.hpp"
#include "engine/rom/lag_model.hpp"
#include "engine/rom/signal_3211.hpp"
#include "io/rom/sample_file.hpp"

namespace mtsflow::app {

namespace {

/// Free vibration of each mode at its natural frequency and damping with an amplitude of
/// `fraction` times its training amplitude (xi_j = v0_j / omega_dj e^(-zeta omega t) sin ...).
rom::Samples verifying_signal(const io::Case& c, const rom::Signal3211Options& o, double fraction,
                              long steps) {
  if (!c.structure) {
    throw InputError(c.file.string() +
                     ": `rom signal` needs [structure] for the verifying free vibration (the "
                     "modes' frequencies and damping)");
  }
  const io::StructureSpec& s = *c.structure;
  const Eigen::Index n = s.mode_count;
  Eigen::VectorXd f(n), zeta = Eigen::VectorXd::Constant(n, s.damping_ratio), v0(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double omega = std::sqrt(s.generalized_stiffness[static_cast<std::size_t>(j)]);
    f(j) = omega / (2.0 * std::numbers::pi);
    const double amplitude = o.amplitude * o.amplitude_ratios[static_cast<std::size_t>(j)];
    v0(j) = fraction * amplitude * omega * std::sqrt(1.0 - s.damping_ratio * s.damping_ratio);
  }
  return rom::make_free_vibration(f, zeta, v0, o.time_step_s, steps);
}

}  // namespace

int rom_signal_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const io::RomSpec& spec = rom_spec(c);
  const std::filesystem::path out = rom_folder(c, options);
  rom::Signal3211Options o;
  o.time_step_s = spec.time_step_s;
  o.max_frequency_hz = spec.signal.max_frequency_hz;
  o.amplitude = spec.signal.amplitude;
  o.amplitude_ratios = spec.signal.amplitude_ratios;
  o.gap_units = spec.signal.gap_units;
  o.lead_units = spec.signal.lead_units;
  rom::Samples training = rom::make_signal_3211(o);
  rom::Samples verifying = verifying_signal(c, o, spec.signal.verifying_amplitude_fraction,
                                            static_cast<long>(spec.signal.verifying_steps));
  training.name = "training signal";
  verifying.name = "verifying signal";
  rom::require_disjoint(training, verifying);
  const Eigen::Index n = spec.mode_count();
  spdlog::info("3211 signal: {} modes, {} steps of {} s ({:.4g} s), unit pulse {} steps", n,
               training.step_count(), o.time_step_s,
               static_cast<double>(training.step_count()) * o.time_step_s,
               rom::pulse_width_steps(o));
  if (spec.reference_model) {
    const rom::LagModel model = reference_lag_model(*spec.reference_model, n);
    for (rom::Samples* s : {&training, &verifying})
      s->y = rom::lag_model_response(model, spec.dynamic_pressure_pa, s->u, o.time_step_s);
    spdlog::info("forces from [rom.reference_model] at q = {} Pa (a known linear model, not CFD)",
                 spec.dynamic_pressure_pa);
  }
  io::write_samples((out / "training_samples.h5").string(), training);
  io::write_samples((out / "verifying_samples.h5").string(), verifying);

  std::vector<std::string> names{"frequency_hz"};
  std::vector<std::vector<double>> columns;
  for (Eigen::Index j = 0; j < n; ++j) {
    const rom::Spectrum sp = rom::amplitude_spectrum(training.u.col(j), o.time_step_s);
    if (j == 0) columns.emplace_back(sp.frequency_hz.begin(), sp.frequency_hz.end());
    columns.emplace_back(sp.amplitude.begin(), sp.amplitude.end());
    names.push_back(fmt::format("amplitude_{}", j + 1));
    const double fraction = rom::energy_fraction_below(sp, o.max_frequency_hz);
    spdlog::info(
        "mode {}: amplitude {:.3g}, spectral energy {:.1f} % at <= {} Hz, {:.1f} % at "
        "<= {} Hz (the shortest pulse's main lobe)",
        j + 1, o.amplitude * o.amplitude_ratios[static_cast<std::size_t>(j)], 100.0 * fraction,
        o.max_frequency_hz, 100.0 * rom::energy_fraction_below(sp, 2.0 * o.max_frequency_hz),
        2.0 * o.max_frequency_hz);
    if (fraction < 0.5)
      spdlog::warn("mode {}: less than half of the energy ({:.1f} %) lies below {} Hz", j + 1,
                   100.0 * fraction, o.max_frequency_hz);
  }
  write_table_csv(out / "training_spectrum.csv", names, columns);
  spdlog::info("wrote {}, {} and training_spectrum.csv", (out / "training_samples.h5").string(),
               (out / "verifying_samples.h5").string());
  plot_rom(fmt::format("signal {} {} --spectrum {} --max-frequency-hz {}",
                       shell_quoted(out / "training_samples.csv"),
                       shell_quoted(out / "verifying_samples.csv"),
                       shell_quoted(out / "training_spectrum.csv"), o.max_frequency_hz),
           out / "signal.png");
  return 0;
}

}  // namespace mtsflow::app
