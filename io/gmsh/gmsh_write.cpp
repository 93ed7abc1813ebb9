#include "io/gmsh/gmsh_write.hpp"

#include <gmsh.h>

#include <array>
#include <numeric>
#include <vector>

#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io {
namespace {

constexpr std::array<int, mesh::cell_type_count> gmsh_cell_type = {4, 7, 6, 5};  // tet pyr pri hex

void add_cells(int volume, const mesh::Mesh& m) {
  std::array<std::vector<std::size_t>, mesh::cell_type_count> nodes;
  for (mesh::Index c = 0; c < m.cell_count(); ++c)
    for (mesh::Index v : m.cell(c))
      nodes[static_cast<int>(m.cell_type(c))].push_back(static_cast<std::size_t>(v) + 1);
  // Gmsh numbers elements by type; keep our order within each type with explicit tags.
  std::size_t next_tag = 1;
  std::array<std::vector<std::size_t>, mesh::cell_type_count> tags;
  for (mesh::Index c = 0; c < m.cell_count(); ++c)
    tags[static_cast<int>(m.cell_type(c))].push_back(next_tag++);
  for (int t = 0; t < mesh::cell_type_count; ++t)
    if (!tags[t].empty())
      gmsh::model::mesh::addElementsByType(volume, gmsh_cell_type[t], tags[t], nodes[t]);
}

void add_marker(int marker, const mesh::Mesh& m, std::size_t& next_tag) {
  const int surface = gmsh::model::addDiscreteEntity(2);
  std::array<std::vector<std::size_t>, 2> nodes, tags;  // triangles, quadrangles
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != marker) continue;
    const auto v = m.boundary_face(f);
    const int k = v.size() == 3 ? 0 : 1;
    for (mesh::Index p : v) nodes[k].push_back(static_cast<std::size_t>(p) + 1);
    tags[k].push_back(next_tag++);
  }
  if (!tags[0].empty()) gmsh::model::mesh::addElementsByType(surface, 2, tags[0], nodes[0]);
  if (!tags[1].empty()) gmsh::model::mesh::addElementsByType(surface, 3, tags[1], nodes[1]);
  const int group = gmsh::model::addPhysicalGroup(2, {surface}, marker + 1);
  gmsh::model::setPhysicalName(2, group, m.marker_name(marker));
}

}  // namespace

void write_mesh_msh(const std::filesystem::path& file, const mesh::Mesh& m, MshEncoding encoding) {
  GmshSession session;
  gmsh_guard("writing " + file.string(), [&] {
    gmsh::model::add("mtsflow");
    const int volume = gmsh::model::addDiscreteEntity(3);
    std::vector<std::size_t> node_tags(m.point_count());
    std::iota(node_tags.begin(), node_tags.end(), std::size_t{1});
    std::vector<double> coords;
    coords.reserve(3 * node_tags.size());
    for (const Vec3& p : m.points()) coords.insert(coords.end(), {p.x, p.y, p.z});
    gmsh::model::mesh::addNodes(3, volume, node_tags, coords);
    add_cells(volume, m);
    std::size_t next_tag = static_cast<std::size_t>(m.cell_count()) + 1;
    for (mesh::Index k = 0; k < m.marker_count(); ++k) add_marker(k, m, next_tag);
    const int fluid = gmsh::model::addPhysicalGroup(3, {volume}, 1);
    gmsh::model::setPhysicalName(3, fluid, "fluid");
  });
  write_msh(session, file, encoding);
}

}  // namespace mtsflow::io
