#include "geometry_test_support.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/mesh/quality.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::geometry::test {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(MTSFLOW_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

const mesh::Mesh& coarse_grid(GridKind kind) {
  static std::map<GridKind, mesh::Mesh> grids;
  auto it = grids.find(kind);
  if (it == grids.end()) {
    const auto cache = std::filesystem::path(MTSFLOW_TEST_TMP) / "cache";
    CachedGrid g = cached_grid(kind, ReferenceGeometry{}, MeshLevel::coarse, cache);
    mesh::prepare_boundary(g.mesh, std::string(grid_name(kind)));
    it = grids.emplace(kind, std::move(g.mesh)).first;
  }
  return it->second;
}

std::vector<std::array<Vec3, 3>> triangles(const mesh::Mesh& m, std::string_view marker) {
  std::vector<std::array<Vec3, 3>> out;
  const mesh::Index id = m.find_marker(marker);
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != id) continue;
    const auto v = m.boundary_face(f);
    out.push_back({m.point(v[0]), m.point(v[1]), m.point(v[2])});
  }
  return out;
}

Vec3 area_vector(const std::array<Vec3, 3>& t) {
  return 0.5 * cross(t[1] - t[0], t[2] - t[0]);
}

double enclosed_volume(const std::vector<std::array<Vec3, 3>>& tris) {
  double v = 0.0;
  for (const auto& t : tris) v += dot((1.0 / 3.0) * (t[0] + t[1] + t[2]), area_vector(t)) / 3.0;
  return v;
}

double meshed_volume(const mesh::Mesh& m) {
  return mesh::summarize_quality(m, mesh::compute_cell_quality(m)).total_volume;
}

double planar_distance(double x, double y, const std::array<Vec3, 3>& t) {
  double orient = 0.0;
  bool inside = true;
  double d = 1e300;
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = t[k];
    const Vec3& b = t[(k + 1) % 3];
    orient += (b.x - a.x) * (b.y + a.y);
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = t[k];
    const Vec3& b = t[(k + 1) % 3];
    const double c = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
    if ((orient < 0.0 ? c : -c) < 0.0) inside = false;
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double s = std::clamp(((x - a.x) * ex + (y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    d = std::min(d, std::hypot(x - a.x - s * ex, y - a.y - s * ey));
  }
  return inside ? 0.0 : d;
}

std::vector<std::pair<double, double>> modal_nodes() {
  std::ifstream in(std::string(MTSFLOW_SOURCE_DIR) + "/data/agard445/modes_121node_dz.csv");
  std::vector<std::pair<double, double>> nodes;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("node", 0) == 0) continue;
    std::istringstream s(line);
    std::string node, x, y;
    std::getline(s, node, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    nodes.emplace_back(std::stod(x), std::stod(y));
  }
  return nodes;
}

}  // namespace mtsflow::geometry::test
