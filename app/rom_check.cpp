// `mtsflow rom check ROM SAMPLES`: the ROM's prediction (simulation mode: its own outputs fed
// back after the first max(na, nb - 1) measured rows) against a sample file, with the relative RMS
// error per generalized force and overall, a CSV of both and a plot.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "app/rom_common.hpp"
#include "engine/core/error.hpp"
#include "io/rom/rom_file.hpp"
#include "io/rom/sample_file.hpp"

namespace mtsflow::app {

int rom_check_command(const std::filesystem::path& rom_file, const std::filesystem::path& samples,
                      const GlobalOptions& options) {
  const rom::RomRecord r = io::read_rom(rom_file.string());
  const rom::Samples s = io::read_samples(samples.string());
  rom::require_compatible(r, rom_file.string(), s.time_step_s, static_cast<int>(s.u.cols()),
                          "the sample file " + samples.string());
  if (s.y.cols() != r.model.output_count()) {
    throw InputError(
        fmt::format("{}: expected {} force columns fa_1.. (the ROM's outputs), found {}",
                    samples.string(), r.model.output_count(), s.y.cols()));
  }
  const Eigen::Index p = r.model.history();
  if (s.step_count() <= p) {
    throw InputError(
        fmt::format("{}: expected more than {} time levels (the ROM's history), "
                    "found {}",
                    samples.string(), p, s.step_count()));
  }
  const Eigen::MatrixXd predicted = rom::simulate_arx(r.model, s.u, s.y.topRows(p));
  spdlog::info("ROM {} (na = {}, nb = {}, trained at M = {}, q = {} Pa; data hash {})",
               rom_file.string(), r.model.orders.na, r.model.orders.nb, r.condition.mach,
               r.condition.dynamic_pressure_pa, rom::hash_hex(r.training_hash));
  if (rom::sample_hash(s) == r.training_hash)
    spdlog::warn("{} is the ROM's own training data: this is not a verification", samples.string());
  std::vector<std::string> names{"time_s"};
  std::vector<std::vector<double>> columns(1);
  for (Eigen::Index k = 0; k < s.step_count(); ++k)
    columns[0].push_back(static_cast<double>(k) * s.time_step_s);
  for (Eigen::Index j = 0; j < s.y.cols(); ++j) {
    const double e = rom::relative_rms_error(predicted.col(j), s.y.col(j), p);
    spdlog::info("f_a{}: relative RMS error {:.3e}", j + 1, e);
    names.push_back(fmt::format("fa_{}", j + 1));
    names.push_back(fmt::format("fa_{}_rom", j + 1));
    columns.emplace_back(s.y.col(j).begin(), s.y.col(j).end());
    columns.emplace_back(predicted.col(j).begin(), predicted.col(j).end());
  }
  const double error = rom::relative_rms_error(predicted, s.y, p);
  spdlog::info("all forces: relative RMS error {:.3e} over {} steps", error, s.step_count() - p);
  const std::filesystem::path folder =
      options.output ? *options.output : std::filesystem::absolute(rom_file).parent_path();
  const std::string stem = "check_" + samples.stem().string();
  write_table_csv(folder / (stem + ".csv"), names, columns);
  spdlog::info("wrote {}", (folder / (stem + ".csv")).string());
  plot_rom(fmt::format("check {} --title {}", shell_quoted(folder / (stem + ".csv")),
                       shell_quoted(fmt::format("relative RMS error {:.3e}", error))),
           folder / (stem + ".png"));
  return 0;
}

}  // namespace mtsflow::app
