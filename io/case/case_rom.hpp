#pragma once
// Internal to io/case: the [rom] table's checks across keys and its reading into RomSpec.
#include <toml++/toml.h>
#include <filesystem>

#include "io/case/case.hpp"
#include "io/case/problems.hpp"

namespace mtsflow::io {

/// Checks of [rom] that the schema cannot express: array lengths against the mode count (the
/// length of signal.amplitude_ratios), [structure].mode_count, the flutter scan and sample files.
void check_rom(const toml::table& doc, const std::filesystem::path& folder, Problems& problems);

/// Reads a validated [rom] table with its defaults applied.
RomSpec read_rom_spec(const toml::table& rom, const std::filesystem::path& folder,
                      bool has_reference_model);

}  // namespace mtsflow::io
