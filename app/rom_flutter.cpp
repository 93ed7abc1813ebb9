// `mtsflow rom flutter ROM CASE`: eigenvalues of the aeroelastic state space (structure of the
// case's [structure] + the ROM's continuous form, Eq. 12) versus dynamic pressure at the ROM's
// Mach number; damping and frequency curves, the flutter point, its speed, frequency ratio and
// flutter speed index V / (b_s omega_alpha sqrt(mu)).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>

#include "app/modal.hpp"
#include "app/rom_common.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/flutter.hpp"
#include "io/rom/rom_file.hpp"

namespace mtsflow::app {

int rom_flutter_command(const std::filesystem::path& rom_file,
                        const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const io::RomSpec& spec = rom_spec(c);
  if (!c.structure)
    throw InputError(c.file.string() + ": `rom flutter` needs [structure] (the modal model)");
  const structure::ModalModel model = load_model(*c.structure);
  const rom::RomRecord r = io::read_rom(rom_file.string());
  rom::require_compatible(r, rom_file.string(), spec.time_step_s, model.mode_count(),
                          "the case " + c.file.string());
  if (!(std::abs(r.condition.mach - spec.mach) <= 1e-9 * std::max(1.0, spec.mach))) {
    throw InputError(
        fmt::format("{}: trained at Mach {}, but the case's rom.mach is {} (a ROM "
                    "holds at its training Mach number only)",
                    rom_file.string(), r.condition.mach, spec.mach));
  }
  const rom::RomStateSpace continuous = rom::continuous_state_space(r.model);
  coupling::FlutterOptions o;
  o.q_min_pa = spec.flutter.q_min_pa;
  o.q_max_pa = spec.flutter.q_max_pa;
  o.scan_points = spec.flutter.scan_points;
  const double q_train = r.condition.dynamic_pressure_pa;
  const coupling::FlutterResult f = coupling::find_flutter(model, continuous, q_train, o);

  // Curves: the structural branches (the 2 n poles of largest frequency at q = 0 are not enough
  // to tell them apart as q grows), so every pole with a frequency is written, sorted by frequency.
  const std::size_t count = f.curve.empty() ? 0 : f.curve.front().poles.size();
  std::vector<std::string> names{"q_pa"};
  std::vector<std::vector<double>> columns(1 + 2 * count);
  for (std::size_t j = 0; j < count; ++j) {
    names.push_back(fmt::format("frequency_hz_{}", j + 1));
    names.push_back(fmt::format("damping_{}", j + 1));
  }
  for (const coupling::FlutterCurvePoint& point : f.curve) {
    columns[0].push_back(point.q_pa);
    for (std::size_t j = 0; j < count; ++j) {
      const bool has = j < point.poles.size();
      columns[1 + 2 * j].push_back(has ? point.poles[j].frequency_hz : std::nan(""));
      columns[2 + 2 * j].push_back(has ? point.poles[j].damping_ratio : std::nan(""));
    }
  }
  const std::filesystem::path folder = rom_folder(c, options);
  write_table_csv(folder / "flutter.csv", names, columns);
  spdlog::info("wrote {} ({} dynamic pressures in [{}, {}] Pa)", (folder / "flutter.csv").string(),
               f.curve.size(), o.q_min_pa, o.q_max_pa);
  std::string title = "no flutter in the scan";
  if (!f.found) {
    spdlog::warn("no flutter for q in [{}, {}] Pa", o.q_min_pa, o.q_max_pa);
  } else {
    const double v = std::sqrt(2.0 * f.q_pa / r.condition.density_kg_m3);
    const int torsion = spec.flutter.torsion_mode;
    const double omega_alpha = std::sqrt(model.stiffness(torsion - 1, torsion - 1));
    const double ratio = 2.0 * std::numbers::pi * f.frequency_hz / omega_alpha;
    spdlog::info(
        "flutter: q_f = {:.6g} Pa, V_f = {:.6g} m/s (rho = {} kg/m^3), f_f = {:.5g} Hz, "
        "f_f / f_alpha = {:.4f} (mode {})",
        f.q_pa, v, r.condition.density_kg_m3, f.frequency_hz, ratio, torsion);
    title = fmt::format("flutter q = {:.5g} Pa, f = {:.4g} Hz", f.q_pa, f.frequency_hz);
    if (spec.flutter.mass_ratio > 0.0) {
      const double fsi = coupling::flutter_speed_index(f.q_pa, r.condition.density_kg_m3,
                                                       spec.flutter.semi_chord_m, omega_alpha,
                                                       spec.flutter.mass_ratio);
      spdlog::info(
          "flutter speed index V_f / (b_s omega_alpha sqrt(mu)) = {:.4f} (b_s = {} m, "
          "mu = {})",
          fsi, spec.flutter.semi_chord_m, spec.flutter.mass_ratio);
    }
  }
  if (spec.reference_model) {
    const rom::RomStateSpace exact = rom::lag_model_state_space(
        reference_lag_model(*spec.reference_model, model.mode_count()), q_train);
    const coupling::FlutterResult e = coupling::find_flutter(model, exact, q_train, o);
    if (e.found && f.found)
      spdlog::info(
          "[rom.reference_model] itself (exact, continuous): q_f = {:.6g} Pa, f_f = {:.5g} "
          "Hz; the ROM differs by {:.3e} and {:.3e} relative",
          e.q_pa, e.frequency_hz, (f.q_pa - e.q_pa) / e.q_pa,
          (f.frequency_hz - e.frequency_hz) / e.frequency_hz);
    else
      spdlog::info("[rom.reference_model] itself: {}",
                   e.found ? fmt::format("q_f = {:.6g} Pa", e.q_pa) : "no flutter in the scan");
  }
  plot_rom(fmt::format("flutter {} --title {}{}", shell_quoted(folder / "flutter.csv"),
                       shell_quoted(title),
                       f.found ? fmt::format(" --flutter-q {}", f.q_pa) : std::string()),
           folder / "flutter.png");
  return 0;
}

}  // namespace mtsflow::app
