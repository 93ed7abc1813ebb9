#pragma once
// Plain-text tables printed by the command line.
#include <string>
#include <vector>

#include "app/grids.hpp"

namespace mtsflow::app {

/// One row per grid: vertices, cells by type, markers, quality and meshing time.
std::string grid_table(const std::vector<PreparedGrid>& grids);

/// Meshed volume (sum of cell volumes) against the dual volume sum, and the closure error.
std::string volume_check(const PreparedGrid& g);

/// Markers of one grid with their face counts and total area vector.
std::string marker_table(const PreparedGrid& g);

}  // namespace mtsflow::app
