#pragma once
// Reader of a modal deflection table in CSV (e.g. data/agard445/modes_121node_dz.csv):
//   # comment lines anywhere (first character '#'), blank lines ignored
//   node,x_m,y_m,dz_mode1,...,dz_modeK      optional header (first field not a number)
//   1,0.000000,0.000000,-0.003098,...       one row per node: integer id, x [m], y [m], K values
// Every row has the same number of fields (that of the header, else of the first row). Nodes lie
// on the plane z = 0. Errors are InputError "file:line:column: what, expected ..., found ...".
#include <filesystem>

#include "engine/structure/modal_model.hpp"

namespace mtsflow::io {

/// Reads the first mode_count modes. Throws InputError naming file, line and column for: a
/// missing or unreadable file, a wrong field count, a non-numeric value or node id, fewer mode
/// columns than mode_count, a node id or position given twice, a file without data rows.
structure::ModeShapes read_modes_csv(const std::filesystem::path& file, int mode_count);

}  // namespace mtsflow::io
