#pragma once
// The cell-by-cell pieces of the median dual's edge faces and each cell's Green-Gauss gradient,
// for element-based diffusion fluxes (docs/theory/median-dual.md, "Cell pieces"): the dual face
// of edge ij is the sum of its pieces S_ij,c over the cells c that hold the edge, and the
// diffusion flux through it is sum_c mu_f (grad_c phi) . S_ij,c with the cell's own gradient
//   grad_c phi = (1 / V_c) sum_faces phi_f S_f,  phi_f the mean of the face's vertex values,
// S_f its outward area vector (a quadrilateral's: half the cross product of its diagonals) and
// V_c = (1/3) sum_faces x_f . S_f (x_f the mean of its vertices), exact for linear phi on cells
// with planar faces. On triangulated (prism) or tetrahedral grids this is the linear finite
// element's stiffness: on a quadrilateral split along its diagonal, a 5-point stencil, where an
// edge-based flux with averaged vertex gradients has to carry large tangential corrections of
// both signs through the diagonal and streamwise faces. Built once per geometry, deterministic.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/edges.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct EdgeCellPieces {
  /// Pieces of edge e: first[e] .. first[e + 1], in ascending cell order.
  std::vector<std::int64_t> edge_first;
  std::vector<Index> cell;  ///< the cell of each piece
  std::vector<Vec3> area;   ///< its part of the edge's dual face, oriented from i[e] to j[e]
  /// Gradient weights of cell c: cell_first[c] .. cell_first[c + 1], grad_c phi =
  /// sum_k weight[k] phi[cell_vertex[k]] (the mesh's cell vertices, in its order).
  std::vector<std::int64_t> cell_first;
  std::vector<Index> cell_vertex;
  std::vector<Vec3> weight;

  bool empty() const { return edge_first.empty(); }
  Index cell_count() const { return static_cast<Index>(cell_first.size()) - 1; }
};

/// From build_median_dual's per-cell pieces: slot_area[slot_first[c] + e] is the dual-face piece
/// of cell c's local edge e (topology order, oriented local a -> b), `edges` the dual's edge list.
/// Needs outward-oriented cells (every cell of a prepared mesh). Called by
/// build_median_dual(mesh, true), which computes each cell's dual once for both.
EdgeCellPieces build_edge_cell_pieces(const Mesh& mesh, const EdgeList& edges,
                                      std::span<const std::int64_t> slot_first,
                                      std::span<const Vec3> slot_area);

/// grad[c] = grad_c phi for every cell (parallel over cells; bitwise independent of the thread
/// count). grad.size() == pieces.cell_count().
void cell_gradients(const EdgeCellPieces& pieces, std::span<const double> phi,
                    std::span<Vec3> grad);

}  // namespace mtsflow::mesh
