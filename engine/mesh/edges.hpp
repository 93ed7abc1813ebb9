#pragma once
// The unique edges of a mesh, sorted by (i, j) with i < j, in compressed-row form by i.
#include <span>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct EdgeList {
  std::vector<Index> i, j;          ///< i[e] < j[e]; sorted by (i, j)
  std::vector<std::int64_t> first;  ///< edges of vertex v (as lower end) are first[v]..first[v+1]
  Index size() const { return static_cast<Index>(i.size()); }
  /// Edge id of (a, b) in either order, or -1.
  Index find(Index a, Index b) const;
};

/// The cells around each vertex, in ascending cell order, with the vertex's local index in each.
struct VertexCells {
  std::vector<std::int64_t> first;  ///< cells of vertex v are entries first[v]..first[v+1]
  std::vector<Index> cell;
  std::vector<std::uint8_t> local;
};

VertexCells vertex_cells(const Mesh& mesh);

EdgeList extract_edges(const Mesh& mesh);
EdgeList extract_edges(const Mesh& mesh, const VertexCells& around);

/// Largest |i - j| over the edges: the bandwidth of the vertex adjacency matrix.
Index bandwidth(const EdgeList& edges);

/// Number of edges at each vertex.
std::vector<Index> vertex_degrees(const EdgeList& edges, Index vertex_count);

}  // namespace mtsflow::mesh
