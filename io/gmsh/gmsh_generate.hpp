#pragma once
// Tetrahedral meshes generated with Gmsh's OpenCASCADE kernel. Generation is deterministic: one
// thread, fixed seed and algorithms, so the same spec gives the same mesh bit for bit. Each
// generator returns the Mesh and, when `msh_out` is not empty, also writes the Gmsh model as a 4.1
// ASCII .msh file there (read_msh reads it back to the same Mesh up to an ulp in the coordinates,
// see MshEncoding).
//
// InputError names the parameter at fault: non-positive or non-finite sizes, an empty box, radii
// out of order, or a size so small that the estimated cell count exceeds gmsh_max_cells.
#include <filesystem>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::io {

/// Upper limit on the estimated number of tetrahedra a generator accepts.
inline constexpr double gmsh_max_cells = 2e7;

/// Axis-aligned box [min_m, max_m]. Markers: xmin, xmax, ymin, ymax, zmin, zmax; volume "fluid".
struct GmshBoxSpec {
  Vec3 min_m{0.0, 0.0, 0.0};
  Vec3 max_m{1.0, 1.0, 1.0};
  double size_m = 0.1;  ///< target edge length of the tetrahedra
};

/// The region between two concentric spheres. Markers: "wall" (inner sphere), "overset" (outer
/// sphere); volume "fluid".
struct GmshSphereShellSpec {
  Vec3 centre_m{0.0, 0.0, 0.0};
  double radius_inner_m = 0.5;
  double radius_outer_m = 2.0;
  double size_m = 0.2;  ///< target edge length away from the wall
  /// Target edge length on the wall, growing linearly to size_m at half the gap; 0 (or anything
  /// above size_m) means size_m everywhere.
  double size_wall_m = 0.0;
};

/// Estimated number of tetrahedra (volume over that of a regular tetrahedron of the target size).
double estimated_cell_count(const GmshBoxSpec& spec);
double estimated_cell_count(const GmshSphereShellSpec& spec);

mesh::Mesh generate_gmsh_box(const GmshBoxSpec& spec, const std::filesystem::path& msh_out = {});
mesh::Mesh generate_gmsh_sphere_shell(const GmshSphereShellSpec& spec,
                                      const std::filesystem::path& msh_out = {});

}  // namespace mtsflow::io
