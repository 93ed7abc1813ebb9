#include "engine/mesh/mesh.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/core/error.hpp"

namespace mtsflow::mesh {

Index Mesh::add_point(const Vec3& p) {
  points_.push_back(p);
  return point_count() - 1;
}

Index Mesh::add_cell(CellType type, std::span<const Index> vertices) {
  if (static_cast<int>(vertices.size()) != topology(type).vertex_count) {
    throw InputError("cell of type " + std::string(topology(type).name) + " given " +
                     std::to_string(vertices.size()) + " vertices, expected " +
                     std::to_string(topology(type).vertex_count));
  }
  cell_types_.push_back(type);
  cell_nodes_.insert(cell_nodes_.end(), vertices.begin(), vertices.end());
  cell_offsets_.push_back(static_cast<std::int64_t>(cell_nodes_.size()));
  return cell_count() - 1;
}

Index Mesh::add_marker(std::string_view name) {
  if (Index m = find_marker(name); m >= 0) return m;
  marker_names_.emplace_back(name);
  return marker_count() - 1;
}

Index Mesh::add_boundary_face(std::string_view marker, std::span<const Index> vertices) {
  if (vertices.size() != 3 && vertices.size() != 4) {
    throw InputError("boundary face on marker '" + std::string(marker) + "' has " +
                     std::to_string(vertices.size()) + " vertices, expected 3 or 4");
  }
  const Index m = add_marker(marker);
  face_nodes_.insert(face_nodes_.end(), vertices.begin(), vertices.end());
  face_offsets_.push_back(static_cast<std::int64_t>(face_nodes_.size()));
  face_marker_.push_back(m);
  return boundary_face_count() - 1;
}

std::array<Index, cell_type_count> Mesh::cell_type_counts() const {
  std::array<Index, cell_type_count> counts{};
  for (CellType t : cell_types_) ++counts[static_cast<int>(t)];
  return counts;
}

Index Mesh::find_marker(std::string_view name) const {
  for (Index m = 0; m < marker_count(); ++m)
    if (marker_names_[m] == name) return m;
  return -1;
}

void Mesh::permute_points(std::span<const Index> new_of_old) {
  if (new_of_old.size() != points_.size()) throw std::invalid_argument("permute_points: size");
  std::vector<Vec3> moved(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) moved[new_of_old[i]] = points_[i];
  points_ = std::move(moved);
  for (Index& v : cell_nodes_) v = new_of_old[v];
  for (Index& v : face_nodes_) v = new_of_old[v];
}

void Mesh::reorder_cells(std::span<const Index> order) {
  if (order.size() != cell_types_.size()) throw std::invalid_argument("reorder_cells: size");
  std::vector<CellType> types;
  std::vector<std::int64_t> offsets{0};
  std::vector<Index> nodes;
  types.reserve(order.size());
  offsets.reserve(order.size() + 1);
  nodes.reserve(cell_nodes_.size());
  for (Index old : order) {
    types.push_back(cell_types_[old]);
    auto c = cell(old);
    nodes.insert(nodes.end(), c.begin(), c.end());
    offsets.push_back(static_cast<std::int64_t>(nodes.size()));
  }
  cell_types_ = std::move(types);
  cell_offsets_ = std::move(offsets);
  cell_nodes_ = std::move(nodes);
}

void Mesh::set_boundary_face(Index f, std::span<const Index> vertices) {
  const auto begin = face_offsets_[f];
  if (static_cast<std::int64_t>(vertices.size()) != face_offsets_[f + 1] - begin)
    throw std::invalid_argument("set_boundary_face: vertex count changed");
  std::copy(vertices.begin(), vertices.end(), face_nodes_.begin() + begin);
}

void Mesh::reserve(Index points, Index cells, Index cell_nodes) {
  points_.reserve(points);
  cell_types_.reserve(cells);
  cell_offsets_.reserve(static_cast<std::size_t>(cells) + 1);
  cell_nodes_.reserve(cell_nodes);
}

Vec3 centroid(const Mesh& mesh, std::span<const Index> vertices) {
  Vec3 c;
  for (Index v : vertices) c += mesh.point(v);
  return (1.0 / static_cast<double>(vertices.size())) * c;
}

}  // namespace mtsflow::mesh
