#pragma once
// Box meshes with their median dual and vertex graph for the gradient and limiter-field tests,
// boundary and all-tetrahedron vertex flags, and fields sampled at the vertices.
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/mesh/vertex_graph.hpp"

namespace mtsflow::flow::test {

struct MeshCase {
  mesh::BoxPattern pattern;
  double perturbation;
  const char* name;
};
inline void PrintTo(const MeshCase& c, std::ostream* os) {
  *os << c.name;
}

inline const std::array<MeshCase, 10> mesh_cases = {{
    {mesh::BoxPattern::tet, 0.0, "tet"},
    {mesh::BoxPattern::pyramid, 0.0, "pyramid"},
    {mesh::BoxPattern::prism, 0.0, "prism"},
    {mesh::BoxPattern::hex, 0.0, "hex"},
    {mesh::BoxPattern::mixed, 0.0, "mixed"},
    {mesh::BoxPattern::tet, 0.25, "tet_perturbed"},
    {mesh::BoxPattern::pyramid, 0.2, "pyramid_perturbed"},
    {mesh::BoxPattern::prism, 0.25, "prism_perturbed"},
    {mesh::BoxPattern::hex, 0.25, "hex_perturbed"},
    {mesh::BoxPattern::mixed, 0.2, "mixed_perturbed"},
}};

/// A mesh, its dual and vertex graph. Operators keep views of these: do not move a Grid after
/// building one on it.
struct Grid {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  mesh::VertexGraph graph;
  std::vector<char> on_boundary;  ///< number of markers the vertex lies on
  std::vector<char> all_tets;     ///< every cell of the vertex is a tetrahedron

  mesh::Index size() const { return mesh.point_count(); }
  std::span<const Vec3> points() const { return mesh.points(); }
  bool interior_tet(mesh::Index i) const { return !on_boundary[i] && all_tets[i]; }
};

inline void build_grid(Grid& g, const mesh::BoxSpec& spec, const std::string& name) {
  g.mesh = mesh::make_box_mesh(spec);
  mesh::prepare_boundary(g.mesh, name);
  g.dual = mesh::build_median_dual(g.mesh);
  g.graph = mesh::vertex_graph(g.dual.edges, g.mesh.point_count());
  const auto n = static_cast<std::size_t>(g.mesh.point_count());
  g.on_boundary.assign(n, 0);
  for (const mesh::BoundaryMetrics& b : g.dual.boundary)
    for (mesh::Index v : b.vertices) ++g.on_boundary[static_cast<std::size_t>(v)];
  g.all_tets.assign(n, 1);
  for (mesh::Index c = 0; c < g.mesh.cell_count(); ++c)
    if (g.mesh.cell_type(c) != mesh::CellType::tet)
      for (mesh::Index v : g.mesh.cell(c)) g.all_tets[static_cast<std::size_t>(v)] = 0;
}

/// The 2 x 1.2 x 0.9 box of the mesh tests (blocks of unequal sides), `cells` blocks per direction.
inline mesh::BoxSpec box_spec(const MeshCase& c, std::array<int, 3> cells = {5, 4, 6}) {
  mesh::BoxSpec s;
  s.min_m = {-0.5, 0.0, 1.0};
  s.max_m = {1.5, 1.2, 1.9};
  s.cells = cells;
  s.pattern = c.pattern;
  s.perturbation = c.perturbation;
  return s;
}

/// w_v(x) = offset_v + slope_v . x, with offsets and slopes of the sizes of (rho, u, v, w, p).
struct LinearField {
  State5 offset{1.2, 30.0, -20.0, 5.0, 1.0e5};
  Gradient5 slope{{{0.3, -0.2, 0.5},
                   {40.0, 10.0, -25.0},
                   {-5.0, 60.0, 8.0},
                   {2.0, -3.0, 30.0},
                   {2.0e3, -1.5e3, 4.0e3}}};
  State5 operator()(const Vec3& x) const {
    State5 w{};
    for (std::size_t v = 0; v < 5; ++v) w[v] = offset[v] + dot(slope[v], x);
    return w;
  }
};

/// A smooth nonlinear field and its exact gradient, O(1) variation over the unit box.
struct SmoothField {
  State5 operator()(const Vec3& x) const {
    return {1.0 + 0.2 * std::sin(2.0 * x.x + x.y) * std::cos(1.5 * x.z),
            std::sin(3.0 * x.y + 0.5) + x.x * x.z, std::cos(2.0 * x.x - x.z),
            std::exp(0.5 * x.x) * std::sin(2.5 * x.z), 2.0 + std::sin(x.x + 2.0 * x.y + 3.0 * x.z)};
  }
  Gradient5 gradient(const Vec3& x) const {
    const double a = 2.0 * x.x + x.y, c = std::cos(1.5 * x.z);
    const double s5 = std::cos(x.x + 2.0 * x.y + 3.0 * x.z);
    return {
        {{0.4 * std::cos(a) * c, 0.2 * std::cos(a) * c, -0.3 * std::sin(a) * std::sin(1.5 * x.z)},
         {x.z, 3.0 * std::cos(3.0 * x.y + 0.5), x.x},
         {-2.0 * std::sin(2.0 * x.x - x.z), 0.0, std::sin(2.0 * x.x - x.z)},
         {0.5 * std::exp(0.5 * x.x) * std::sin(2.5 * x.z), 0.0,
          2.5 * std::exp(0.5 * x.x) * std::cos(2.5 * x.z)},
         {s5, 2.0 * s5, 3.0 * s5}}};
  }
};

template <class Field>
std::vector<State5> sample(const Grid& g, const Field& f) {
  std::vector<State5> w(static_cast<std::size_t>(g.size()));
  for (mesh::Index i = 0; i < g.size(); ++i) w[static_cast<std::size_t>(i)] = f(g.mesh.point(i));
  return w;
}

/// max_v |a_v - b_v| / |b_v| (|b_v| > 0).
inline double relative_error(const Gradient5& a, const Gradient5& b) {
  double e = 0.0;
  for (std::size_t v = 0; v < 5; ++v) e = std::max(e, norm(a[v] - b[v]) / norm(b[v]));
  return e;
}

}  // namespace mtsflow::flow::test
