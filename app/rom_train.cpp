// `mtsflow rom train CASE`: identifies the ARX model (paper Eq. 10) from the case's training
// samples, choosing (na, nb) by the error on the verifying samples, reports its stability and
// writes the ROM file with its metadata (io/rom/rom_file.hpp).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "app/rom_common.hpp"
#include "engine/core/error.hpp"
#include "engine/rom/arx_order_search.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "engine/rom/rom_record.hpp"
#include "io/rom/rom_file.hpp"
#include "io/rom/sample_file.hpp"

namespace mtsflow::app {

namespace {

rom::Samples load(const std::filesystem::path& given, const std::filesystem::path& fallback,
                  const char* key, const io::RomSpec& spec, const io::Case& c) {
  const std::filesystem::path path = given.empty() ? fallback : given;
  if (given.empty() && !std::filesystem::exists(path)) {
    throw InputError(
        fmt::format("{}: rom.training.{} is not set and '{}' does not exist: run "
                    "`mtsflow rom signal` with [rom.reference_model] first, or name "
                    "a sample file",
                    c.file.string(), key, path.string()));
  }
  rom::Samples s = io::read_samples(path.string());
  if (s.y.cols() == 0) throw InputError(s.name + ": expected force columns fa_1.., found none");
  const auto n = static_cast<Eigen::Index>(spec.mode_count());
  if (s.u.cols() != n || s.y.cols() != n) {
    throw InputError(
        fmt::format("{}: expected {} xi and {} fa columns (one per mode of [rom]), "
                    "found {} and {}",
                    s.name, n, n, s.u.cols(), s.y.cols()));
  }
  if (!(std::abs(s.time_step_s - spec.time_step_s) <= 1e-6 * spec.time_step_s)) {
    throw InputError(fmt::format("{}: samples are {:.9g} s apart, but rom.time_step_s is {:.9g} s",
                                 s.name, s.time_step_s, spec.time_step_s));
  }
  s.time_step_s = spec.time_step_s;
  return s;
}

void report_stability(const rom::ArxModel& model) {
  const rom::StabilityReport r = rom::stability_report(rom::discrete_state_space(model));
  spdlog::info("Eq. 11 discrete state space: dimension {}, spectral radius {:.9f} ({})",
               rom::discrete_state_space(model).a.rows(), r.spectral_radius,
               r.stable ? "stable" : "UNSTABLE");
  std::string poles = "poles s = ln(z) / ts (1/s; frequency Hz, damping ratio):";
  for (const rom::Pole& p : r.poles) {
    if (std::abs(p.value) < 1e-12) continue;  // the pure delays of the xi blocks (z = 0)
    poles += p.frequency_hz > 0.0 ? fmt::format(" {:.5g}{:+.5g}i ({:.4g} Hz, {:.4g})", p.s.real(),
                                                p.s.imag(), p.frequency_hz, p.damping_ratio)
                                  : fmt::format(" {:.5g}", p.s.real());
  }
  spdlog::info("{}", poles);
  try {
    rom::continuous_state_space(model);
    spdlog::info("Eq. 12 continuous form exists (observer realization, matrix logarithm)");
  } catch (const std::exception& e) {
    spdlog::warn("Eq. 12 continuous form not available, `rom flutter` will refuse: {}", e.what());
  }
}

}  // namespace

int rom_train_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const io::RomSpec& spec = rom_spec(c);
  const std::filesystem::path out = rom_folder(c, options);
  const rom::Samples training = load(spec.training.training_samples, out / "training_samples.h5",
                                     "training_samples", spec, c);
  const rom::Samples verifying = load(spec.training.verifying_samples, out / "verifying_samples.h5",
                                      "verifying_samples", spec, c);
  rom::require_disjoint(training, verifying);
  rom::OrderSearchOptions o;
  o.na_max = spec.training.na_max;
  o.nb_max = spec.training.nb_max;
  o.fit.tikhonov = spec.training.tikhonov;
  o.fit.static_term = spec.training.static_term;
  const rom::OrderSearchResult search = rom::search_arx_orders(training, verifying, o);
  spdlog::info("order search on {} training and {} verifying steps:\n{}", training.step_count(),
               verifying.step_count(), rom::format_order_table(search));
  std::vector<std::vector<double>> table(4);
  for (const rom::OrderSearchRow& row : search.table) {
    table[0].push_back(row.orders.na);
    table[1].push_back(row.orders.nb);
    table[2].push_back(row.fitted ? row.training_error : std::nan(""));
    table[3].push_back(row.fitted ? row.verifying_error : std::nan(""));
  }
  write_table_csv(out / "order_search.csv", {"na", "nb", "training_error", "verifying_error"},
                  table);

  rom::RomRecord r;
  r.model = search.model;
  r.condition = {spec.mach, spec.angle_of_attack_deg, spec.dynamic_pressure_pa, spec.density_kg_m3};
  for (const rom::OrderSearchRow& row : search.table) {
    if (row.orders.na == search.best.na && row.orders.nb == search.best.nb) {
      r.training_error = row.training_error;
      r.verifying_error = row.verifying_error;
    }
  }
  r.training_hash = rom::sample_hash(training);
  r.training_steps = static_cast<long>(training.step_count());
  r.source = training.name + " | verified on " + verifying.name;
  report_stability(r.model);
  const std::filesystem::path file = output_folder(c, options) / spec.rom_file;
  std::filesystem::create_directories(file.parent_path());
  io::write_rom(file.string(), r);
  spdlog::info("ROM na = {}, nb = {}: training error {:.3e}, verifying error {:.3e}, data hash {}",
               r.model.orders.na, r.model.orders.nb, r.training_error, r.verifying_error,
               rom::hash_hex(r.training_hash));
  spdlog::info("wrote {}", file.string());
  return 0;
}

}  // namespace mtsflow::app
