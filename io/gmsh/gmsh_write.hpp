#pragma once
// An mtsflow Mesh written as a Gmsh 4.1 .msh file through the Gmsh API: one discrete volume
// (physical volume "fluid") holding every cell, one discrete surface per marker (physical surface
// of the marker's name). Node tag k + 1 is mesh vertex k and cells keep their order, so read_msh
// gives the same mesh back (bit for bit with the binary encoding).
#include <filesystem>

#include "engine/mesh/mesh.hpp"
#include "io/gmsh/gmsh_model.hpp"

namespace mtsflow::io {

/// RunError naming the file when it cannot be written.
void write_mesh_msh(const std::filesystem::path& file, const mesh::Mesh& mesh,
                    MshEncoding encoding = MshEncoding::ascii);

}  // namespace mtsflow::io
