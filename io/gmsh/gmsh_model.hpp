#pragma once
// The current Gmsh model (read from a file or generated) as an mtsflow Mesh, and back to a file.
//
// Extraction rules:
//  - cells: every 3-D element of the model, linear tetrahedra, pyramids, prisms and hexahedra (Gmsh
//    types 4, 7, 6, 5; their node orderings are ours), in order of Gmsh element tag. 3-D physical
//    groups, if any, do not restrict the cells: all 3-D elements are used.
//  - points: the nodes used by those cells, in order of Gmsh node tag, numbered from 0.
//  - boundary faces: the triangles and quadrangles (Gmsh types 2, 3) of each 2-D physical group, in
//    order of group tag then element tag; the marker is the group's name, or "marker_<tag>" when it
//    has none. 0-D and 1-D elements are ignored.
// Errors are InputError naming `source`: no 3-D elements, no 2-D physical group, high-order or
// otherwise unsupported element types, a surface element in two physical groups, a boundary face
// on a node that no cell uses.
#include <filesystem>
#include <string_view>

#include "engine/mesh/mesh.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io {

/// Extracts the current model of `session`; `source` (a file name or generator name) names the
/// model in error messages.
mesh::Mesh mesh_from_gmsh_model(const GmshSession& session, std::string_view source);

/// ASCII .msh stores coordinates with 16 significant digits (Gmsh 4.8 has no precision option), so
/// a mesh read back may differ from the one in memory by an ulp; binary .msh round-trips exactly.
enum class MshEncoding { ascii, binary };

/// Writes the current model's mesh as a Gmsh 4.1 .msh file; RunError if it cannot be written.
void write_msh(const GmshSession& session, const std::filesystem::path& file,
               MshEncoding encoding = MshEncoding::ascii);

}  // namespace mtsflow::io
