#pragma once
// Tetrahedral meshes generated with Gmsh's OpenCASCADE kernel. Generation is deterministic: one
// thread, fixed seed and algorithms, so the same spec gives the same mesh bit for bit. Each
// generator returns the Mesh and, when `msh_out` is not empty, also writes the Gmsh model as a 4.1
// ASCII .msh file there (read_msh reads it back to the same Mesh up to an ulp in the coordinates,
// see MshEncoding).
//
// InputError names the parameter at fault: non-positive or non-finite sizes, an empty box, radii
// out of order, or a size so small that the estimated cell count exceeds gmsh_max_cells.
//
// The quasi-2-D grids (flat plate, airfoil; docs/grids-quasi-2d.md) are structured grids of
// quadrilaterals in the x-y plane, each split into two triangles and extruded by one layer in z:
// every cell is a prism, and both z planes are the marker "sides". Their points are computed here
// (so that the wall spacing and the airfoil ordinates are exact) and put into a discrete Gmsh
// model, which is written and extracted like the others.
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

/// The NASA Turbulence Modeling Resource's zero-pressure-gradient flat plate: the rectangle
/// -upstream_m <= x <= plate_length_m, 0 <= y <= height_m, extruded by span_m in z. Markers:
/// "plate" (y = 0, x >= 0: the no-slip wall), "plate_upstream" (y = 0, x < 0: a symmetry plane),
/// "inflow" (x min), "outflow" (x max), "top" (y max), "sides"; volume "fluid". Spacings follow
/// graded_positions (gmsh_grading.hpp): first_cell_height_m at y = 0 growing by growth_y, and
/// first_cell_length_m on both sides of the leading edge x = 0 growing by growth_x upstream and
/// downstream. The defaults (8450 vertices) resolve a laminar boundary layer at Re_L = 1e5 with
/// 23 to 29 cells across delta_99 over 0.5 <= x <= 1.5 m.
struct GmshFlatPlateSpec {
  double plate_length_m = 2.0;
  double upstream_m = 0.33;
  double height_m = 1.0;
  double span_m = 0.05;
  int cells_x_plate = 48;
  int cells_x_upstream = 16;
  int cells_y = 64;
  double first_cell_height_m = 2e-4;  ///< wall-normal spacing at y = 0
  double first_cell_length_m = 5e-3;  ///< streamwise spacing on both sides of x = 0
  double growth_x = 1.1;
  double growth_y = 1.1;
  bool hexahedra = false;  ///< each quadrilateral extruded whole (true) or split into two prisms
};

/// The NACA 0012 of the NASA Turbulence Modeling Resource (chord 1 m, leading edge at the origin,
/// closed sharp trailing edge at x = 1) in a C-grid, symmetric about y = 0: grid lines leave the
/// airfoil and the wake cut (y = 0, from the trailing edge to the outflow x = 1 +
/// farfield_chords) along the wall normal and bend towards the far field, the half circle of
/// radius farfield_chords about the trailing edge closed by the lines y = +-farfield_chords.
/// Markers: "airfoil", "farfield" (the C and the outflow plane), "sides"; volume "fluid". Spacing
/// across the grid lines: first_cell_height_m growing by `growth` (graded_positions); along the
/// surface: le_spacing_m at the leading edge, te_spacing_m at the trailing edge (Vinokur); along
/// the wake: te_spacing_m growing by `growth`. Defaults: 33776 vertices.
struct GmshAirfoilSpec {
  double farfield_chords = 100.0;  ///< distance to the far field (the TMR's grids: 500)
  double span_m = 0.05;
  int cells_airfoil = 128;  ///< around the airfoil, both surfaces (even)
  int cells_wake = 40;      ///< along the wake cut, each side
  int cells_normal = 80;
  double first_cell_height_m = 1e-5;
  double growth = 1.15;
  double le_spacing_m = 2e-3;  ///< surface spacing at the leading edge
  double te_spacing_m = 4e-3;  ///< surface spacing at the trailing edge, first wake spacing
  bool hexahedra = false;  ///< each quadrilateral extruded whole (true) or split into two prisms
};

/// Estimated number of tetrahedra (volume over that of a regular tetrahedron of the target size).
double estimated_cell_count(const GmshBoxSpec& spec);
double estimated_cell_count(const GmshSphereShellSpec& spec);

mesh::Mesh generate_gmsh_box(const GmshBoxSpec& spec, const std::filesystem::path& msh_out = {});
mesh::Mesh generate_gmsh_sphere_shell(const GmshSphereShellSpec& spec,
                                      const std::filesystem::path& msh_out = {});
mesh::Mesh generate_gmsh_flat_plate(const GmshFlatPlateSpec& spec,
                                    const std::filesystem::path& msh_out = {});
mesh::Mesh generate_gmsh_airfoil(const GmshAirfoilSpec& spec,
                                 const std::filesystem::path& msh_out = {});

}  // namespace mtsflow::io
