#pragma once
// The median-dual pieces of one cell, a pure geometric kernel: for each cell edge the area vector
// of the dual face that crosses it, and for each cell vertex the part of the cell volume in its
// control volume. Median dual: the dual face of edge (p, q) inside a cell is made of the triangles
// (edge midpoint, face centroid, cell centroid) of the two cell faces that share the edge
// (docs/theory/median-dual.md).
#include <array>
#include <span>

#include "engine/core/vec3.hpp"
#include "engine/mesh/element.hpp"

namespace mtsflow::mesh {

struct CellDual {
  std::array<Vec3, max_cell_edges> edge_area;  ///< oriented from local edge vertex a to b
  /// Area moment sum_tri c_tri x S_tri of each edge's dual face (c the triangle centroid), with
  /// the orientation of edge_area: the rigid-motion face speed is v.S + w.(M - x_0 x S).
  std::array<Vec3, max_cell_edges> edge_moment;
  std::array<double, max_cell_vertices> volume;  ///< dual volume part of each local vertex
  std::array<double, 2 * 4 * max_cell_faces> sub_tet_volume;  ///< every decomposition tetrahedron
  int sub_tet_count = 0;
};

/// x holds the cell's vertex coordinates in the element's local order.
CellDual compute_cell_dual(CellType type, std::span<const Vec3> x);

/// Cell volume from the same decomposition (sum of CellDual::volume).
double cell_volume(CellType type, std::span<const Vec3> x);

/// Local edge index and orientation of the local vertex pair (a, b): +(e+1) when edge e runs
/// a -> b, -(e+1) when it runs b -> a, 0 when (a, b) is not an edge.
int local_edge(CellType type, int a, int b);

}  // namespace mtsflow::mesh
