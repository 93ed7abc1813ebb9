#pragma once
// Import of Gmsh .msh files (format 4.1; 2.2 and the others Gmsh itself reads are accepted too).
#include <filesystem>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::io {

/// Reads a Gmsh mesh file through the Gmsh API (see gmsh_model.hpp for what is extracted).
/// InputError naming the file: missing or unreadable file, not a .msh file, a file Gmsh cannot
/// read (truncated, corrupt), and every extraction error of mesh_from_gmsh_model.
mesh::Mesh read_msh(const std::filesystem::path& file);

}  // namespace mtsflow::io
