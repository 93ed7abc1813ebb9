#pragma once
// Surface output for ParaView: the boundary faces of one marker as VTK XML poly data (.vtp).
#include <filesystem>
#include <span>
#include <vector>

#include "engine/mesh/mesh.hpp"
#include "io/vtk/field.hpp"

namespace mtsflow::io {

/// The mesh vertices used by the boundary faces of `marker`, sorted ascending, each once. This is
/// the order of the per-vertex fields that write_vtp takes. Throws std::invalid_argument for a
/// marker id out of range.
std::vector<mesh::Index> marker_vertices(const mesh::Mesh& mesh, mesh::Index marker);

/// Writes the boundary faces of `marker` to `path` (.vtp) as triangles and quads, with the face
/// vertices in the mesh's order. Only the marker's vertices are written, renumbered compactly:
/// written point i is mesh vertex marker_vertices(mesh, marker)[i], stored in the Int32 point
/// array "mesh_vertex"; written polygon j carries its boundary face id in the Int32 cell array
/// "mesh_face".
///
/// Each field holds one tuple per marker vertex: the i-th tuple belongs to the i-th smallest mesh
/// vertex id of the marker (the order of marker_vertices). Same encoding, atomic write and errors
/// as write_vtu; the names "mesh_vertex" and "mesh_face" are reserved.
void write_vtp(const std::filesystem::path& path, const mesh::Mesh& mesh, mesh::Index marker,
               std::span<const Field> point_fields_on_marker);

}  // namespace mtsflow::io
