#pragma once
// Tetrahedral grids of the reference case, generated with Gmsh's OpenCASCADE kernel (one
// thread, fixed options: the same inputs give the same mesh bit for bit), and a cache of them
// keyed by a hash of every input.
//
// With ReferenceGeometry::boundary_layer set, the walls carry prism layers (the symmetry marker
// then also holds the prisms' side quads at the wing root); see docs/geometry.md.
// Markers: background and wing_alone: "wing", "symmetry", "farfield"; store: "store", "overset";
// store_alone: "store", "farfield". All grids are in the CFD frame (the store grids at the
// store's initial placement). Errors: InputError naming the parameter (validate() runs first);
// a Gmsh failure becomes InputError naming the grid, level and the parameters to change.
#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"
#include "io/geometry/geometry_spec.hpp"

namespace mtsflow::geometry {

/// Bump when a generator changes what it produces (part of every cache key).
inline constexpr int grid_generator_version = 4;

/// Multiplier of every target edge length: coarse 0.88, medium 0.40, fine 0.21.
double level_size_factor(MeshLevel level);

/// Generates the grid; writes its Gmsh model to `msh_out` as binary .msh 4.1 unless empty.
mesh::Mesh generate_grid(GridKind kind, const ReferenceGeometry& geometry, MeshLevel level,
                         const std::filesystem::path& msh_out = {});

/// Hash of every input of a grid: parameters, level, kind, the section file's bytes,
/// grid_generator_version and the Gmsh version.
std::uint64_t grid_input_hash(GridKind kind, const ReferenceGeometry& geometry, MeshLevel level);

/// "<grid>_<level>_<16 hex digits of the hash>.msh" inside cache_dir.
std::filesystem::path cached_grid_file(GridKind kind, const ReferenceGeometry& geometry,
                                       MeshLevel level, const std::filesystem::path& cache_dir);

struct CachedGrid {
  mesh::Mesh mesh;
  std::filesystem::path msh_file;
  std::uint64_t input_hash = 0;
  bool from_cache = false;
  double time_s = 0.0;  ///< meshing time, or reading time on a cache hit
};

/// Reads the cached .msh when present (read_msh), else generates the grid and stores it there
/// (written to a temporary name, then renamed). The folder is created if needed.
CachedGrid cached_grid(GridKind kind, const ReferenceGeometry& geometry, MeshLevel level,
                       const std::filesystem::path& cache_dir);

/// The attachment point: geometry.attachment_point_m, or the wing mid-surface point above the
/// store's centre of mass.
Vec3 attachment_point(const ReferenceGeometry& geometry);

/// Writes "name,x_m,y_m,z_m" rows: attachment_point, store_centre_of_mass, store_nose and
/// store_axis (unit vector). RunError naming the file if it cannot be written.
void write_attachment_csv(const std::filesystem::path& file, const ReferenceGeometry& geometry);

/// The boundary faces of `marker` as a surface mesh (no cells; its points renumbered in order
/// of first use; one marker of that name). InputError if the mesh has no such marker.
mesh::Mesh extract_surface(const mesh::Mesh& mesh, std::string_view marker);

}  // namespace mtsflow::geometry
