#pragma once
// Vertex-centred median-dual metrics of a hybrid mesh: the edge list with dual-face area vectors,
// dual control volumes, and per-marker boundary area vectors of the boundary vertices.
// Built deterministically: every sum is taken in a fixed order, so the bits do not depend on the
// number of threads.
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/cell_pieces.hpp"
#include "engine/mesh/edges.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct BoundaryMetrics {
  std::string marker;
  std::vector<Index> vertices;  ///< ascending mesh vertex ids on this marker
  std::vector<Vec3> area;       ///< outward area vector of each vertex's share of the marker
  std::vector<Vec3> moment;     ///< its area moment sum_tri c_tri x S_tri (rigid-motion fluxes)
};

struct MedianDual {
  EdgeList edges;
  std::vector<Vec3> edge_area;  ///< dual-face area vector of each edge, oriented from i to j
  /// Area moment sum_tri c_tri x S_tri of each dual face (c the sub-triangle's centroid), so that
  /// the flux of a rigid velocity field v(x) = v0 + w x (x - x0) through the face is exactly
  /// v0 . S + w . (M - x0 x S) (engine/motion/ale_face_speed.hpp).
  std::vector<Vec3> edge_moment;
  std::vector<double> volume;             ///< dual control volume of each vertex
  std::vector<BoundaryMetrics> boundary;  ///< one per mesh marker, in marker order
  /// The edge faces' cell pieces and the cells' gradients (cell_pieces.hpp), for element-based
  /// diffusion (the SST equations); empty unless asked for.
  EdgeCellPieces cell_pieces;
};

/// Requires outward-oriented boundary faces (prepare_boundary) for the boundary area vectors.
/// with_cell_pieces: also the edge faces' cell pieces (build_edge_cell_pieces, from the same
/// per-cell duals).
MedianDual build_median_dual(const Mesh& mesh, bool with_cell_pieces = false);

/// Sum over vertices of |closure residual| / (sum of |area| at the vertex), maximum over
/// vertices: the residual is sum of outward edge area vectors plus boundary area vectors.
double max_closure_error(const Mesh& mesh, const MedianDual& dual);

}  // namespace mtsflow::mesh
