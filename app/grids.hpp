#pragma once
// Component grids of a case: made (generated or read) from the case's mesh specs, then prepared
// for the solver: boundary faces oriented, vertices renumbered (RCM), quality checked, median dual
// and edge colouring built.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/mesh/colouring.hpp"
#include "engine/mesh/domain.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/renumber.hpp"
#include "engine/mesh/topology.hpp"
#include "io/case/case.hpp"
#include "io/geometry/geometry_spec.hpp"

namespace mtsflow::app {

struct PreparedGrid {
  mesh::ComponentGrid grid;
  mesh::MedianDual dual;
  mesh::EdgeColouring colouring;
  mesh::CellQuality cell_quality;
  mesh::QualityReport quality;
  mesh::RenumberReport renumber;
  mesh::BoundaryReport boundary;
  double make_seconds = 0.0;     ///< generating or reading the mesh
  double prepare_seconds = 0.0;  ///< renumbering, checks, dual and colouring
  std::filesystem::path msh_file;
};

/// How the grids of a case are made beyond the case file: the cache folder of the reference
/// grids and the command line's --level, which overrides every reference grid's level.
struct GridOptions {
  std::filesystem::path cache_folder;
  std::optional<std::string> level;
};

/// The reference case's geometry with the parameters of the case's [geometry] table.
geometry::ReferenceGeometry reference_geometry(const io::Case& c);

/// Makes the mesh of one grid spec of case c.
mesh::Mesh make_grid_mesh(const io::Case& c, const io::GridSpec& spec, const GridOptions& options);

/// Prepares a mesh; `source` names it in error messages (an inverted element is an InputError).
/// cell_pieces: the dual also carries its edge faces' cell pieces (the SST equations' diffusion).
PreparedGrid prepare_grid(mesh::Mesh mesh, const std::string& source, bool cell_pieces = false);

/// Makes and prepares every grid of the case and writes each, as prepared, to
/// mesh_folder/GRID.msh.
std::vector<PreparedGrid> build_grids(const io::Case& c, const std::filesystem::path& mesh_folder,
                                      const GridOptions& options);

/// Writes the grid for ParaView: `stem`.vtu with the dual volume (points) and cell quality
/// (cells), and `stem`_MARKER.vtp per marker with the boundary area vectors. Returns the files
/// written, the .vtu first.
std::vector<std::filesystem::path> write_grid_vtk(const PreparedGrid& g,
                                                  const std::filesystem::path& stem);

}  // namespace mtsflow::app
