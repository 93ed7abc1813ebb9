#pragma once
// Face topology of a mesh: which cell faces lie on the boundary, and the check that the tagged
// boundary faces cover exactly those faces, oriented outward.
#include <array>
#include <string>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

/// A cell face that belongs to one cell only, with its vertices in the cell's outward order.
struct ExteriorFace {
  Index cell;
  std::uint8_t size;
  std::array<Index, 4> vertices;
};

/// Every exterior face of the mesh, in a deterministic order (by sorted vertex ids).
/// Throws InputError when a face is shared by more than two cells (non-manifold mesh).
std::vector<ExteriorFace> find_exterior_faces(const Mesh& mesh);

struct BoundaryReport {
  Index reoriented_faces = 0;  ///< tagged faces whose vertex order was reversed to point outward
  Index untagged_faces = 0;    ///< exterior faces without a marker, put on marker "untagged"
};

/// Makes the boundary faces consistent with the cells: every tagged face must be an exterior face
/// (else InputError naming the face and marker), is reordered to the outward orientation of its
/// cell, and exterior faces that no marker covers are added to a marker named "untagged" (as
/// OpenFOAM's defaultFaces). `source` names the mesh in messages.
BoundaryReport prepare_boundary(Mesh& mesh, const std::string& source);

}  // namespace mtsflow::mesh
