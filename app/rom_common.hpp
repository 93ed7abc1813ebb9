#pragma once
// Shared by the `mtsflow rom` subcommands: the case's [rom] table, where their files go, and the
// plots (tools/plot_rom.py through Debian's python3-matplotlib; a missing plotter only warns).
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "engine/rom/lag_model.hpp"
#include "io/case/case.hpp"

namespace mtsflow::app {

std::filesystem::path output_folder(const io::Case& c, const GlobalOptions& options);

/// The case's [rom] table; InputError naming the case file when it has none.
const io::RomSpec& rom_spec(const io::Case& c);

/// Folder of a case's ROM files: <output>/rom.
std::filesystem::path rom_folder(const io::Case& c, const GlobalOptions& options);

/// The [rom.reference_model] as a lag model of n modes (lengths checked by the case reader).
rom::LagModel reference_lag_model(const io::RomSpec::ReferenceModel& r, Eigen::Index n);

/// Runs tools/plot_rom.py with `arguments` (already quoted); warns when it fails.
void plot_rom(const std::string& arguments, const std::filesystem::path& png);

/// Writes equal-length columns as CSV with a header (17 significant digits); RunError on failure.
void write_table_csv(const std::filesystem::path& path, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& columns);

/// Quotes a path for the shell (single quotes).
std::string shell_quoted(const std::filesystem::path& p);

}  // namespace mtsflow::app
