#pragma once
// Linear element topology in Gmsh's node ordering: edges and outward-oriented faces.
// Faces list their vertices counter-clockwise seen from outside the element (right-hand rule gives
// the outward normal); the median-dual construction relies on this orientation.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace mtsflow::mesh {

enum class CellType : std::uint8_t { tet = 0, pyramid = 1, prism = 2, hex = 3 };
inline constexpr int cell_type_count = 4;

struct LocalEdge {
  std::uint8_t a, b;
};

/// A face of an element: 3 or 4 local vertex ids, outward oriented.
struct LocalFace {
  std::uint8_t size;
  std::array<std::uint8_t, 4> v;
};

struct CellTopology {
  std::string_view name;
  int vertex_count;
  std::span<const LocalEdge> edges;
  std::span<const LocalFace> faces;
};

namespace detail {
inline constexpr LocalEdge tet_edges[] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
inline constexpr LocalFace tet_faces[] = {
    {3, {0, 2, 1, 0}}, {3, {0, 1, 3, 0}}, {3, {0, 3, 2, 0}}, {3, {1, 2, 3, 0}}};
inline constexpr LocalEdge pyramid_edges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                              {0, 4}, {1, 4}, {2, 4}, {3, 4}};
inline constexpr LocalFace pyramid_faces[] = {
    {4, {0, 3, 2, 1}}, {3, {0, 1, 4, 0}}, {3, {1, 2, 4, 0}}, {3, {2, 3, 4, 0}}, {3, {3, 0, 4, 0}}};
inline constexpr LocalEdge prism_edges[] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                            {5, 3}, {0, 3}, {1, 4}, {2, 5}};
inline constexpr LocalFace prism_faces[] = {
    {3, {0, 2, 1, 0}}, {3, {3, 4, 5, 0}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {0, 3, 5, 2}}};
inline constexpr LocalEdge hex_edges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                          {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
inline constexpr LocalFace hex_faces[] = {{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}},
                                          {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}}, {4, {3, 0, 4, 7}}};
inline constexpr CellTopology topologies[cell_type_count] = {
    {"tetrahedron", 4, tet_edges, tet_faces},
    {"pyramid", 5, pyramid_edges, pyramid_faces},
    {"prism", 6, prism_edges, prism_faces},
    {"hexahedron", 8, hex_edges, hex_faces},
};
}  // namespace detail

constexpr const CellTopology& topology(CellType t) {
  return detail::topologies[static_cast<int>(t)];
}
inline constexpr int max_cell_vertices = 8;
inline constexpr int max_cell_edges = 12;
inline constexpr int max_cell_faces = 6;

}  // namespace mtsflow::mesh
