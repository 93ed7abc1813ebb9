#pragma once
// Quasi-2-D grids (internal to io/gmsh): a structured grid of quadrilaterals in the x-y plane,
// each split into two triangles and extruded by one layer in z into prisms, or extruded whole into
// hexahedra. The generators compute the points; this builds the Gmsh model (one discrete volume
// "fluid", one discrete surface and physical surface per marker), writes it when asked and
// extracts the Mesh from it, like every other generator.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::io::detail {

/// Points (i, j), i < ni, j < nj, at index j * ni + i; quadrilateral (i, j) has the corners (i, j),
/// (i + 1, j), (i + 1, j + 1), (i, j + 1), counter-clockwise seen from +z.
struct PlanarGrid {
  int ni = 0, nj = 0;
  std::vector<double> x, y;
  /// C-grid cut: point (ni - 1 - i, 0) is point (i, 0) for i < cut_points, and the j = 0 edges
  /// between merged points are interior.
  int cut_points = 0;
  /// Quadrilaterals with i < mirror_from_i are split along (i, j)-(i + 1, j + 1), the others along
  /// (i + 1, j)-(i, j + 1): a grid symmetric under i -> ni - 1 - i stays symmetric.
  int mirror_from_i = 0;
  /// True: each quadrilateral is extruded whole into a hexahedron (mirror_from_i is unused).
  bool hexahedra = false;
  /// Marker names, in the order of their physical groups; "sides" (both z planes) comes last.
  std::vector<std::string> markers;
  /// Marker (index into markers, -1: interior) of each boundary edge: `south` the j = 0 edges by
  /// i, `north` the j = nj - 1 edges by i, `west` the i = 0 edges by j, `east` the i = ni - 1 edges
  /// by j.
  std::vector<int> south, north, west, east;

  double& px(int i, int j) { return x[static_cast<std::size_t>(j * ni + i)]; }
  double& py(int i, int j) { return y[static_cast<std::size_t>(j * ni + i)]; }
};

/// Extrudes `grid` by `span_m` in z (one layer of prisms, or of hexahedra when grid.hexahedra;
/// points at z = 0 first, then z = span_m, each layer in (j, i) order) and returns the Mesh.
/// RunError when a triangle or a quadrilateral corner is not counter-clockwise (a generator bug).
mesh::Mesh extrude_planar_grid(const PlanarGrid& grid, double span_m, std::string_view generator,
                               const std::filesystem::path& msh_out);

}  // namespace mtsflow::io::detail
