#pragma once
// Volumes swept by the median-dual faces of a deforming mesh over one time step
// (docs/theory/flow-solver.md, "Moving grids"): the vertices move linearly in time from x^n to
// x^(n+1). Every dual face is a union of flat sub-triangles (edge midpoint, face centroid, cell
// centroid) whose corners are fixed averages of mesh vertices, so they move linearly too. For such
// a triangle the centroid moves at the constant velocity d_c / dt (d_c the mean of its corners'
// displacements, the velocity is linear over the triangle) and its area vector S(t) is quadratic
// in t, so the volume it sweeps, the integral over the step of v_c . S(t), is given exactly by
// Simpson's rule:
//   dV = d_c . (S(0) + 4 S(1/2) + S(1)) / 6,
// S(1/2) taken at the midpoint configuration (x^n + x^(n+1)) / 2. The dual cell of a vertex is the
// polyhedron bounded by its dual faces and its shares of the boundary faces (the shares of the
// interior cell faces are swept twice with opposite signs), and the volume of a polyhedron with
// flat triangular facets changes by the sum of the volumes its facets sweep, so for every vertex
//   sum over its edges of (+-dV_ij) + sum over markers of dV_b,i = V_i^(n+1) - V_i^n
// exactly in exact arithmetic (the volumes of build_median_dual at both configurations): the
// discrete geometric conservation law of a deforming grid.
// Summed like build_median_dual (per cell into slots owned by the cell, then per vertex in
// ascending cell order), so the bits do not depend on the number of threads.
#include <array>
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/element.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct SweptVolumes {
  /// Volume swept by each edge's dual face, oriented like MedianDual::edge_area (i -> j): positive
  /// when the face moves towards j.
  std::vector<double> edge;
  /// Per marker (the layout of MedianDual::boundary): the volume swept outward by each boundary
  /// vertex's share of the marker.
  std::vector<std::vector<double>> boundary;
};

/// Volume swept by the flat triangle (a, b, c), area vector (1/2) (b - a) x (c - a), whose
/// corners move linearly from `before` to `after`: positive when it moves along its area vector.
double triangle_swept_volume(const std::array<Vec3, 3>& before, const std::array<Vec3, 3>& after);

/// The swept volume of each local edge's dual face inside one cell (oriented like
/// CellDual::edge_area), the cell's vertices moving linearly from x_before to x_after (local
/// order).
std::array<double, max_cell_edges> cell_swept_volumes(CellType type, std::span<const Vec3> x_before,
                                                      std::span<const Vec3> x_after);

/// Swept volumes of every dual face and boundary share of `mesh` (its topology; its points are not
/// read) for the vertices moving linearly from points_before to points_after. `dual` gives the edge
/// list and the boundary layout (any configuration of the same mesh). Requires outward-oriented
/// boundary faces (prepare_boundary).
SweptVolumes compute_swept_volumes(const Mesh& mesh, const MedianDual& dual,
                                   std::span<const Vec3> points_before,
                                   std::span<const Vec3> points_after);

/// For each vertex, the outward sum of the swept volumes of its dual faces and boundary shares
/// (the change of its dual volume over the step).
std::vector<double> swept_volume_sum(const MedianDual& dual, const SweptVolumes& swept);

}  // namespace mtsflow::mesh
