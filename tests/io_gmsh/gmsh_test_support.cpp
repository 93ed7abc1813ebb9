#include "gmsh_test_support.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io::test {
namespace occ = gmsh::model::occ;

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = MTSFLOW_TEST_TMP;
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::filesystem::remove(file);
  return file;
}

double cell_volume(const mesh::Mesh& m, mesh::Index c) {
  const auto nodes = m.cell(c);
  const Vec3 centre = mesh::centroid(m, nodes);
  double volume = 0.0;
  for (const auto& f : mesh::topology(m.cell_type(c)).faces) {
    const auto p = [&](int k) { return m.point(nodes[f.v[static_cast<std::size_t>(k)]]); };
    if (f.size == 3) {
      volume += tet_volume(centre, p(0), p(1), p(2));
      continue;
    }
    const Vec3 mid = 0.25 * (p(0) + p(1) + p(2) + p(3));
    for (int k = 0; k < 4; ++k) volume += tet_volume(centre, mid, p(k), p((k + 1) % 4));
  }
  return volume;
}

double total_volume(const mesh::Mesh& m) {
  double sum = 0.0;
  for (mesh::Index c = 0; c < m.cell_count(); ++c) sum += cell_volume(m, c);
  return sum;
}

double min_cell_volume(const mesh::Mesh& m) {
  double v = std::numeric_limits<double>::infinity();
  for (mesh::Index c = 0; c < m.cell_count(); ++c) v = std::min(v, cell_volume(m, c));
  return v;
}

namespace {

void name_group(int dim, const std::vector<int>& entities, const std::string& name, int tag = -1) {
  const int t = gmsh::model::addPhysicalGroup(dim, entities, tag);
  if (!name.empty()) gmsh::model::setPhysicalName(dim, t, name);
}

GmshCounts count_elements() {
  GmshCounts counts;
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, 3, -1);
  for (std::size_t i = 0; i < types.size(); ++i) {
    const int k = types[i] == 4   ? 0
                  : types[i] == 7 ? 1
                  : types[i] == 6 ? 2
                  : types[i] == 5 ? 3
                                  : -1;
    if (k >= 0)
      counts.cells[static_cast<std::size_t>(k)] += static_cast<mesh::Index>(tags[i].size());
  }
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = "marker_" + std::to_string(tag);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int e : entities) {
      gmsh::model::mesh::getElements(types, tags, nodes, 2, e);
      for (const auto& t : tags) counts.faces[name] += static_cast<mesh::Index>(t.size());
    }
  }
  return counts;
}

BuiltMesh finish(const std::string& name, int dim, int order, double version) {
  gmsh::model::mesh::generate(dim);
  if (order > 1) gmsh::model::mesh::setOrder(order);
  BuiltMesh built{scratch(name), count_elements()};
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::write(built.file.string());
  return built;
}

std::vector<int> surfaces_of(int volume) {
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{3, volume}}, boundary, false, false, false);
  std::vector<int> tags;
  for (const auto& b : boundary) tags.push_back(std::abs(b.second));
  std::sort(tags.begin(), tags.end());
  return tags;
}

void make_transfinite(int volume, int points_per_edge) {
  gmsh::vectorpair faces, curves;
  gmsh::model::getBoundary({{3, volume}}, faces, false, false, false);
  gmsh::model::getBoundary(faces, curves, false, false, false);
  for (const auto& c : curves)
    gmsh::model::mesh::setTransfiniteCurve(std::abs(c.second), points_per_edge);
  for (const auto& f : faces) {
    gmsh::model::mesh::setTransfiniteSurface(std::abs(f.second));
    gmsh::model::mesh::setRecombine(2, std::abs(f.second));
  }
  gmsh::model::mesh::setTransfiniteVolume(volume);
}

}  // namespace

BuiltMesh build_tet_box(const std::string& name, const BuildOptions& options) {
  GmshSession session;
  gmsh::model::add("tet_box");
  const int v = occ::addBox(0, 0, 0, 1, 1, 1);
  occ::synchronize();
  if (options.physical_surfaces) {
    name_group(2, {1, 2, 3, 4, 5}, "walls");
    name_group(2, {6}, "", 7);
  }
  name_group(3, {v}, "fluid");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.4);
  return finish(name, options.mesh_volume ? 3 : 2, options.element_order, options.msh_version);
}

BuiltMesh build_hex_box(const std::string& name) {
  GmshSession session;
  gmsh::model::add("hex_box");
  const int v = occ::addBox(0, 0, 0, 1, 1, 1);
  occ::synchronize();
  make_transfinite(v, 4);
  name_group(2, {1, 2, 3, 4, 5}, "sides");
  name_group(2, {6}, "top");
  name_group(3, {v}, "fluid");
  return finish(name, 3, 1, 4.1);
}

BuiltMesh build_prism_layer(const std::string& name) {
  GmshSession session;
  gmsh::model::add("prism_layer");
  const int square = occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::vectorpair out;
  occ::extrude({{2, square}}, 0, 0, 0.5, out, {2}, {}, true);
  occ::synchronize();
  // out: top surface, the volume, then the side surfaces.
  std::vector<int> sides;
  for (std::size_t i = 2; i < out.size(); ++i) sides.push_back(out[i].second);
  name_group(2, {square}, "bottom");
  name_group(2, {out[0].second}, "top");
  name_group(2, sides, "sides");
  name_group(3, {out[1].second}, "fluid");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.3);
  return finish(name, 3, 1, 4.1);
}

BuiltMesh build_mixed(const std::string& name) {
  GmshSession session;
  gmsh::model::add("mixed");
  const int a = occ::addBox(0, 0, 0, 1, 1, 1);
  const int b = occ::addBox(1, 0, 0, 1, 1, 1);
  gmsh::vectorpair fragments;
  std::vector<gmsh::vectorpair> map;
  occ::fragment({{3, a}}, {{3, b}}, fragments, map);
  occ::synchronize();
  // The top of the tetrahedral cube (z = 1, x in [1, 2]) is extruded into a prism layer.
  int top = -1;
  for (int s : surfaces_of(b)) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, s, x0, y0, z0, x1, y1, z1);
    if (z0 > 1.0 - 1e-6 && x0 > 1.0 - 1e-6) top = s;
  }
  gmsh::vectorpair out;
  occ::extrude({{2, top}}, 0, 0, 0.25, out, {1}, {}, true);
  occ::synchronize();
  make_transfinite(a, 3);
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary(volumes, boundary, true, false, false);
  std::vector<int> outer;
  for (const auto& s : boundary) outer.push_back(std::abs(s.second));
  std::sort(outer.begin(), outer.end());
  name_group(2, outer, "boundary");
  std::vector<int> all;
  for (const auto& vol : volumes) all.push_back(vol.second);
  name_group(3, all, "fluid");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.4);
  return finish(name, 3, 1, 4.1);
}

}  // namespace mtsflow::io::test
