#pragma once
// Hybrid unstructured mesh: points, cells (tet, pyramid, prism, hex) and boundary faces (tri, quad)
// with named markers, stored as structures of arrays in compressed-row form behind small accessors.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/element.hpp"

namespace mtsflow::mesh {

using Index = std::int32_t;

class Mesh {
 public:
  // --- building -------------------------------------------------------------------------------
  Index add_point(const Vec3& p);
  Index add_cell(CellType type, std::span<const Index> vertices);
  /// Adds a boundary face (3 or 4 vertices) on the marker of that name, creating the marker.
  Index add_boundary_face(std::string_view marker, std::span<const Index> vertices);
  Index add_marker(std::string_view name);

  // --- points ---------------------------------------------------------------------------------
  Index point_count() const { return static_cast<Index>(points_.size()); }
  const Vec3& point(Index i) const { return points_[i]; }
  Vec3& point(Index i) { return points_[i]; }
  std::span<const Vec3> points() const { return points_; }
  std::span<Vec3> points() { return points_; }

  // --- cells ----------------------------------------------------------------------------------
  Index cell_count() const { return static_cast<Index>(cell_types_.size()); }
  CellType cell_type(Index c) const { return cell_types_[c]; }
  std::span<const Index> cell(Index c) const {
    return {cell_nodes_.data() + cell_offsets_[c], cell_nodes_.data() + cell_offsets_[c + 1]};
  }
  std::span<const CellType> cell_types() const { return cell_types_; }
  std::span<const std::int64_t> cell_offsets() const { return cell_offsets_; }
  std::span<const Index> cell_nodes() const { return cell_nodes_; }
  /// Number of cells of each type, indexed by CellType.
  std::array<Index, cell_type_count> cell_type_counts() const;

  // --- boundary -------------------------------------------------------------------------------
  Index boundary_face_count() const { return static_cast<Index>(face_marker_.size()); }
  std::span<const Index> boundary_face(Index f) const {
    return {face_nodes_.data() + face_offsets_[f], face_nodes_.data() + face_offsets_[f + 1]};
  }
  Index boundary_face_marker(Index f) const { return face_marker_[f]; }
  Index marker_count() const { return static_cast<Index>(marker_names_.size()); }
  const std::string& marker_name(Index m) const { return marker_names_[m]; }
  /// Marker id of that name, or -1.
  Index find_marker(std::string_view name) const;

  // --- wholesale edits used by renumbering and orientation
  // ----------------------------------------
  /// Renumbers points: new_of_old[i] is the new index of old point i.
  void permute_points(std::span<const Index> new_of_old);
  /// Reorders cells: order[k] is the old index of the cell placed at position k.
  void reorder_cells(std::span<const Index> order);
  /// Replaces the vertices of boundary face f by the same number of vertices.
  void set_boundary_face(Index f, std::span<const Index> vertices);
  void reserve(Index points, Index cells, Index cell_nodes);

 private:
  std::vector<Vec3> points_;
  std::vector<CellType> cell_types_;
  std::vector<std::int64_t> cell_offsets_{0};
  std::vector<Index> cell_nodes_;
  std::vector<std::int64_t> face_offsets_{0};
  std::vector<Index> face_nodes_;
  std::vector<Index> face_marker_;
  std::vector<std::string> marker_names_;
};

/// Centroid of a list of mesh points (vertex average).
Vec3 centroid(const Mesh& mesh, std::span<const Index> vertices);

}  // namespace mtsflow::mesh
