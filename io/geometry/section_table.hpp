#pragma once
// A symmetric aerofoil section given as a half-thickness table (x/c and z/c in percent).
#include <filesystem>
#include <string>
#include <vector>

namespace mtsflow::geometry {

struct SectionTable {
  std::vector<double> x_over_c;               ///< ascending, 0 ... 1
  std::vector<double> half_thickness_over_c;  ///< >= 0, 0 at both ends (closed trailing edge)
  std::string source;                         ///< file name, for messages
};

/// Reads "x_over_c_percent,half_thickness_percent" rows ('#' comment lines and one header line
/// are skipped). InputError naming the file and line: unreadable file, malformed number, x not
/// strictly ascending from 0 to 100, negative thickness, open trailing edge (last value not 0),
/// fewer than 5 rows.
SectionTable read_section_table(const std::filesystem::path& file);

/// Linear interpolation of the half thickness over chord at chord fraction xi (clamped to 0..1).
double half_thickness(const SectionTable& section, double xi);

/// Index of the row with the largest half thickness (the first one on ties).
std::size_t max_thickness_row(const SectionTable& section);

/// The file's bytes (for input hashes); InputError if it cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

}  // namespace mtsflow::geometry
