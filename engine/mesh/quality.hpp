#pragma once
// Element quality: volume, equiangle skewness and edge aspect ratio of every cell, the summary
// report, and the check that rejects meshes with inverted elements.
#include <array>
#include <string>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct CellQuality {
  std::vector<double> volume;        ///< cell volume (face-centroid decomposition)
  std::vector<double> skewness;      ///< equiangle skewness in [0, 1], 0 for a regular cell
  std::vector<double> aspect_ratio;  ///< longest / shortest edge
  std::vector<Index> inverted;       ///< cells with a non-positive decomposition tetrahedron
};

CellQuality compute_cell_quality(const Mesh& mesh);

struct QualityReport {
  std::array<Index, cell_type_count> cell_counts{};
  Index point_count = 0;
  double total_volume = 0.0, min_volume = 0.0, max_volume = 0.0;
  double max_skewness = 0.0, mean_skewness = 0.0;
  double max_aspect_ratio = 0.0, mean_aspect_ratio = 0.0;
  std::vector<Index> inverted;
};

QualityReport summarize_quality(const Mesh& mesh, const CellQuality& q);

/// Throws InputError listing the inverted cells (up to 20 ids and the count) of mesh `source`.
void require_no_inverted(const QualityReport& report, const std::string& source);

}  // namespace mtsflow::mesh
