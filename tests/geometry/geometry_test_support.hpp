#pragma once
// Helpers for the io/geometry tests: the coarse grids (generated once into a cache shared by
// the test processes), surface sums and a few plane-geometry routines.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/mesh/mesh.hpp"
#include "io/geometry/grids.hpp"

namespace mtsflow::geometry::test {

/// A fresh, empty folder under MTSFLOW_TEST_TMP.
std::filesystem::path scratch(const std::string& name);

/// The coarse grid of that kind for the default geometry, boundary prepared (outward faces).
const mesh::Mesh& coarse_grid(GridKind kind);

/// The triangles of `marker` as vertex triples.
std::vector<std::array<Vec3, 3>> triangles(const mesh::Mesh& m, std::string_view marker);

/// Area vector (outward for prepared boundaries) of a triangle.
Vec3 area_vector(const std::array<Vec3, 3>& t);

/// Sum over the triangles of (centroid . area vector) / 3: the volume enclosed when the
/// triangles form a closed surface oriented outward.
double enclosed_volume(const std::vector<std::array<Vec3, 3>>& tris);

/// Sum of all cell volumes (the quality report's total).
double meshed_volume(const mesh::Mesh& m);

/// Distance in the x-y plane from (x, y) to the triangle's projection (0 inside).
double planar_distance(double x, double y, const std::array<Vec3, 3>& t);

/// (x, y) of the 121 modal nodes of data/agard445/modes_121node_dz.csv.
std::vector<std::pair<double, double>> modal_nodes();

}  // namespace mtsflow::geometry::test
