#include "app/rom_common.hpp"

#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>

#include "engine/core/error.hpp"

namespace mtsflow::app {

namespace {

Eigen::MatrixXd square(const std::vector<double>& row_major, Eigen::Index n) {
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = row_major[static_cast<std::size_t>(i * n + j)];
  return m;
}

}  // namespace

rom::LagModel reference_lag_model(const io::RomSpec::ReferenceModel& r, Eigen::Index n) {
  rom::LagModel m;
  m.lag_rates_per_s = Eigen::Map<const Eigen::VectorXd>(r.lag_rates_per_s.data(), n);
  m.steady_gain = square(r.steady_gain, n);
  m.lag_gain = square(r.lag_gain, n);
  if (!r.static_force.empty())
    m.static_force = Eigen::Map<const Eigen::VectorXd>(r.static_force.data(), n);
  return m;
}

const io::RomSpec& rom_spec(const io::Case& c) {
  if (!c.rom) throw InputError(c.file.string() + ": expected a [rom] table for `mtsflow rom`");
  return *c.rom;
}

std::filesystem::path rom_folder(const io::Case& c, const GlobalOptions& options) {
  return output_folder(c, options) / "rom";
}

void write_table_csv(const std::filesystem::path& path, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& columns) {
  std::filesystem::create_directories(path.parent_path());
  std::string text;
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) text.push_back(',');
    text.append(names[c]);
  }
  text += "\n";
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      text += fmt::format("{}{:.17g}", c ? "," : "", columns[c][r]);
    text += "\n";
  }
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw RunError(tmp.string() + ": cannot write the table");
  }
  std::filesystem::rename(tmp, path);
}

std::string shell_quoted(const std::filesystem::path& p) {
  return fmt::format("'{}'", p.string());
}

void plot_rom(const std::string& arguments, const std::filesystem::path& png) {
  const std::string cmd = fmt::format("/usr/bin/python3 '{}/tools/plot_rom.py' {} --out {}",
                                      MTSFLOW_SOURCE_DIR, arguments, shell_quoted(png));
  if (std::system(cmd.c_str()) != 0) {
    spdlog::warn("could not plot {} (needs /usr/bin/python3 with python3-matplotlib): {}",
                 png.string(), cmd);
    return;
  }
  spdlog::info("plotted {}", png.string());
}

}  // namespace mtsflow::app
