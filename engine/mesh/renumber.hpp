#pragma once
// Reverse Cuthill-McKee renumbering of the vertices, for a small matrix bandwidth and good cache
// locality in edge loops; cells are then sorted by their smallest new vertex id.
#include <vector>

#include "engine/mesh/edges.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

/// new_of_old permutation by reverse Cuthill-McKee on the vertex graph. Each connected component
/// starts from a pseudo-peripheral vertex (George-Liu); neighbours are visited by ascending
/// (degree, id), so the result is deterministic.
std::vector<Index> rcm_permutation(const EdgeList& edges, Index vertex_count);

struct RenumberReport {
  Index bandwidth_before = 0;
  Index bandwidth_after = 0;
};

/// Renumbers the mesh's vertices by RCM and reorders its cells by their smallest vertex id.
RenumberReport renumber_rcm(Mesh& mesh);

}  // namespace mtsflow::mesh
