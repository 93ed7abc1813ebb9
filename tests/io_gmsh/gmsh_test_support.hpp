#pragma once
// Helpers for the io/gmsh tests: scratch files, cell volumes, and small meshes built with the Gmsh
// API and written as .msh files, each with the counts Gmsh reports for it.
#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::io::test {

/// A fresh path under MTSFLOW_TEST_TMP (the folder is created).
std::filesystem::path scratch(const std::string& name);

/// Volume of cell c: tetrahedra from the cell centroid to each face, quads fanned from their
/// centroid, using the outward face tables of element.hpp (so it is negative if the node order is
/// wrong).
double cell_volume(const mesh::Mesh& m, mesh::Index c);
double total_volume(const mesh::Mesh& m);
double min_cell_volume(const mesh::Mesh& m);

/// What Gmsh itself says about a mesh it wrote: 3-D element counts per CellType, the number of
/// nodes on 3-D elements, and 2-D element counts per physical group name.
struct GmshCounts {
  std::array<mesh::Index, mesh::cell_type_count> cells{};
  std::map<std::string, mesh::Index> faces;
};

struct BuiltMesh {
  std::filesystem::path file;
  GmshCounts counts;
};

struct BuildOptions {
  int element_order = 1;
  bool physical_surfaces = true;
  bool mesh_volume = true;
  double msh_version = 4.1;
};

/// Unit cube of tetrahedra (size 0.4); surfaces 1-5 in group "walls", surface 6 in an unnamed group
/// of tag 7; physical volume "fluid".
BuiltMesh build_tet_box(const std::string& name, const BuildOptions& options = {});
/// Unit cube, transfinite and recombined: 3 x 3 x 3 hexahedra; markers "sides" and "top".
BuiltMesh build_hex_box(const std::string& name);
/// A triangulated unit square extruded by 0.5 in 2 recombined layers: prisms; markers "bottom",
/// "top", "sides".
BuiltMesh build_prism_layer(const std::string& name);
/// A hexahedral cube next to a tetrahedral cube (Gmsh adds pyramids on the shared quads) with a
/// prism layer extruded on the tetrahedral cube's top; marker "boundary".
BuiltMesh build_mixed(const std::string& name);

}  // namespace mtsflow::io::test
