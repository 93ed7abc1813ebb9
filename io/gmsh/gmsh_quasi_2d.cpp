#include "io/gmsh/gmsh_quasi_2d.hpp"

#include <gmsh.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "engine/core/error.hpp"
#include "io/gmsh/gmsh_model.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io::detail {
namespace {

using Tag = std::size_t;

// Planar vertex of each grid point (the cut merges some), numbered in (j, i) order.
struct PlanarVertices {
  std::vector<int> of_point;
  int count = 0;
};

PlanarVertices number_vertices(const PlanarGrid& g) {
  PlanarVertices v;
  v.of_point.assign(static_cast<std::size_t>(g.ni) * static_cast<std::size_t>(g.nj), -1);
  for (int j = 0; j < g.nj; ++j) {
    for (int i = 0; i < g.ni; ++i) {
      const bool merged = j == 0 && g.ni - 1 - i < g.cut_points && i >= g.cut_points;
      v.of_point[static_cast<std::size_t>(j * g.ni + i)] =
          merged ? v.of_point[static_cast<std::size_t>(g.ni - 1 - i)] : v.count++;
    }
  }
  return v;
}

struct Builder {
  const PlanarGrid& g;
  PlanarVertices v;
  std::string generator;

  int vertex(int i, int j) const { return v.of_point[static_cast<std::size_t>(j * g.ni + i)]; }
  Tag bottom(int i, int j) const { return static_cast<Tag>(vertex(i, j)) + 1; }
  Tag top(int i, int j) const { return bottom(i, j) + static_cast<Tag>(v.count); }
  std::array<double, 2> xy(int i, int j) const {
    const auto k = static_cast<std::size_t>(j * g.ni + i);
    return {g.x[k], g.y[k]};
  }

  // The two triangles of quadrilateral (i, j), as (i, j) index pairs, counter-clockwise.
  std::array<std::array<std::array<int, 2>, 3>, 2> triangles(int i, int j) const {
    const std::array<int, 2> a{i, j}, b{i + 1, j}, c{i + 1, j + 1}, d{i, j + 1};
    if (i < g.mirror_from_i) return {{{a, b, c}, {a, c, d}}};
    return {{{a, b, d}, {b, c, d}}};
  }

  // Also a quadrilateral's corner t[0] between its neighbours t[1] (next) and t[2] (previous).
  void require_counter_clockwise(const std::array<std::array<int, 2>, 3>& t) const {
    const auto p = xy(t[0][0], t[0][1]), q = xy(t[1][0], t[1][1]), r = xy(t[2][0], t[2][1]);
    const double area2 = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    if (!(area2 > 0.0)) {
      throw RunError(generator + ": triangle or corner at grid point (" + std::to_string(t[0][0]) +
                     ", " + std::to_string(t[0][1]) +
                     ") is not counter-clockwise (twice its area " + std::to_string(area2) + ")");
    }
  }

  void add_nodes(int volume, double span_m) const {
    std::vector<Tag> tags(2 * static_cast<std::size_t>(v.count));
    std::vector<double> coords(3 * tags.size());
    for (int j = 0; j < g.nj; ++j) {
      for (int i = 0; i < g.ni; ++i) {
        const auto [x, y] = xy(i, j);
        for (const Tag tag : {bottom(i, j), top(i, j)}) {
          tags[tag - 1] = tag;
          coords[3 * (tag - 1)] = x;
          coords[3 * (tag - 1) + 1] = y;
          coords[3 * (tag - 1) + 2] = tag > static_cast<Tag>(v.count) ? span_m : 0.0;
        }
      }
    }
    gmsh::model::mesh::addNodes(3, volume, tags, coords);
  }

  // Hexahedra (Gmsh type 5: the bottom quadrilateral counter-clockwise seen from +z, then the top
  // one), and the side quadrilaterals of marker `sides` (outward: reversed at z = 0).
  void add_hexahedra(int volume, std::vector<Tag>& side_nodes, Tag& next_tag) const {
    std::vector<Tag> tags, nodes;
    for (int j = 0; j + 1 < g.nj; ++j) {
      for (int i = 0; i + 1 < g.ni; ++i) {
        const std::array<std::array<int, 2>, 4> q{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
        for (int k = 0; k < 4; ++k)
          require_counter_clockwise({q[k], q[(k + 1) % 4], q[(k + 3) % 4]});
        for (const auto& [qi, qj] : q) nodes.push_back(bottom(qi, qj));
        for (const auto& [qi, qj] : q) nodes.push_back(top(qi, qj));
        tags.push_back(next_tag++);
        side_nodes.insert(side_nodes.end(),
                          {bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1), bottom(i + 1, j),
                           top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1)});
      }
    }
    gmsh::model::mesh::addElementsByType(volume, 5, tags, nodes);
  }

  // Prisms (Gmsh type 6: the bottom triangle counter-clockwise seen from +z, then the top one),
  // and the side triangles of marker `sides` (outward: reversed at z = 0).
  void add_prisms(int volume, std::vector<Tag>& side_nodes, Tag& next_tag) const {
    std::vector<Tag> tags, nodes;
    for (int j = 0; j + 1 < g.nj; ++j) {
      for (int i = 0; i + 1 < g.ni; ++i) {
        for (const auto& t : triangles(i, j)) {
          require_counter_clockwise(t);
          for (const auto& [ti, tj] : t) nodes.push_back(bottom(ti, tj));
          for (const auto& [ti, tj] : t) nodes.push_back(top(ti, tj));
          tags.push_back(next_tag++);
          side_nodes.insert(side_nodes.end(), {bottom(t[0][0], t[0][1]), bottom(t[2][0], t[2][1]),
                                               bottom(t[1][0], t[1][1]), top(t[0][0], t[0][1]),
                                               top(t[1][0], t[1][1]), top(t[2][0], t[2][1])});
        }
      }
    }
    gmsh::model::mesh::addElementsByType(volume, 6, tags, nodes);
  }

  // Quadrilateral (p, q, q', p') on the boundary edge p -> q (the grid on its left): outward.
  void add_edge(std::vector<std::vector<Tag>>& quads, int marker, std::array<int, 2> p,
                std::array<int, 2> q) const {
    if (marker < 0) return;
    quads[static_cast<std::size_t>(marker)].insert(
        quads[static_cast<std::size_t>(marker)].end(),
        {bottom(p[0], p[1]), bottom(q[0], q[1]), top(q[0], q[1]), top(p[0], p[1])});
  }

  std::vector<std::vector<Tag>> boundary_quads() const {
    std::vector<std::vector<Tag>> quads(g.markers.size());
    const int I = g.ni - 1, J = g.nj - 1;
    for (int i = 0; i < I; ++i) {
      add_edge(quads, g.south[static_cast<std::size_t>(i)], {i, 0}, {i + 1, 0});
      add_edge(quads, g.north[static_cast<std::size_t>(i)], {i + 1, J}, {i, J});
    }
    for (int j = 0; j < J; ++j) {
      add_edge(quads, g.west[static_cast<std::size_t>(j)], {0, j + 1}, {0, j});
      add_edge(quads, g.east[static_cast<std::size_t>(j)], {I, j}, {I, j + 1});
    }
    return quads;
  }
};

void add_surface(const std::string& name, int type, const std::vector<Tag>& nodes,
                 std::size_t per_element, Tag& next_tag) {
  const int surface = gmsh::model::addDiscreteEntity(2);
  std::vector<Tag> tags(nodes.size() / per_element);
  for (Tag& t : tags) t = next_tag++;
  gmsh::model::mesh::addElementsByType(surface, type, tags, nodes);
  const int group = gmsh::model::addPhysicalGroup(2, {surface});
  gmsh::model::setPhysicalName(2, group, name);
}

void require_shape(const PlanarGrid& g, std::string_view generator) {
  const auto points = static_cast<std::size_t>(g.ni) * static_cast<std::size_t>(g.nj);
  const auto cells_i = static_cast<std::size_t>(g.ni - 1);
  const auto cells_j = static_cast<std::size_t>(g.nj - 1);
  if (g.ni < 2 || g.nj < 2 || g.x.size() != points || g.y.size() != points ||
      g.south.size() != cells_i || g.north.size() != cells_i || g.west.size() != cells_j ||
      g.east.size() != cells_j || 2 * g.cut_points > g.ni) {
    throw std::logic_error(std::string(generator) + ": inconsistent planar grid");
  }
}

}  // namespace

mesh::Mesh extrude_planar_grid(const PlanarGrid& grid, double span_m, std::string_view generator,
                               const std::filesystem::path& msh_out) {
  require_shape(grid, generator);
  const Builder b{grid, number_vertices(grid), std::string(generator)};
  GmshSession session;
  gmsh_guard(std::string(generator) + ": Gmsh could not build the model", [&] {
    gmsh::model::add(std::string(generator));
    const int volume = gmsh::model::addDiscreteEntity(3);
    b.add_nodes(volume, span_m);
    Tag next_tag = 1;
    std::vector<Tag> side_nodes;
    if (grid.hexahedra) {
      b.add_hexahedra(volume, side_nodes, next_tag);
    } else {
      b.add_prisms(volume, side_nodes, next_tag);
    }
    const auto quads = b.boundary_quads();
    for (std::size_t k = 0; k < grid.markers.size(); ++k) {
      if (quads[k].empty()) {
        throw RunError(std::string(generator) + ": marker " + grid.markers[k] + " has no face");
      }
      add_surface(grid.markers[k], 3, quads[k], 4, next_tag);
    }
    if (grid.hexahedra) {
      add_surface("sides", 3, side_nodes, 4, next_tag);
    } else {
      add_surface("sides", 2, side_nodes, 3, next_tag);
    }
    const int fluid = gmsh::model::addPhysicalGroup(3, {volume});
    gmsh::model::setPhysicalName(3, fluid, "fluid");
  });
  if (!msh_out.empty()) write_msh(session, msh_out);
  return mesh_from_gmsh_model(session, generator);
}

}  // namespace mtsflow::io::detail
