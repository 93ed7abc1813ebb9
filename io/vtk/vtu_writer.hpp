#pragma once
// Volume snapshots for ParaView: the whole mesh as a VTK XML unstructured grid (.vtu).
#include <filesystem>
#include <span>

#include "engine/mesh/mesh.hpp"
#include "io/vtk/field.hpp"

namespace mtsflow::io {

/// Writes the mesh and its fields to `path` (.vtu): coordinates and fields in double precision,
/// appended raw binary, zlib compressed; the file appears complete or not at all (written to
/// `path` + ".tmp", then renamed). Cells become VTK_TETRA, VTK_PYRAMID, VTK_WEDGE and
/// VTK_HEXAHEDRON; prisms are reordered from Gmsh's node order to VTK's, (0,2,1,3,5,4), so that
/// every valid cell has a positive VTK volume. Missing parent folders are created.
///
/// point_fields hold mesh.point_count() tuples each, cell_fields mesh.cell_count() tuples, in mesh
/// order. Throws std::invalid_argument naming the field for a wrong size, an empty or repeated
/// name; RunError naming the file when it cannot be written.
void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh,
               std::span<const Field> point_fields, std::span<const Field> cell_fields = {});

}  // namespace mtsflow::io
