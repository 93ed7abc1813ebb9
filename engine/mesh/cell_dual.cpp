#include "engine/mesh/cell_dual.hpp"

namespace mtsflow::mesh {
namespace {

using EdgeTable = std::array<std::array<std::int8_t, max_cell_vertices>, max_cell_vertices>;

constexpr EdgeTable make_edge_table(CellType type) {
  EdgeTable t{};
  const auto& edges = topology(type).edges;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    t[edges[e].a][edges[e].b] = static_cast<std::int8_t>(e + 1);
    t[edges[e].b][edges[e].a] = static_cast<std::int8_t>(-static_cast<int>(e + 1));
  }
  return t;
}

constexpr std::array<EdgeTable, cell_type_count> edge_tables = {
    make_edge_table(CellType::tet), make_edge_table(CellType::pyramid),
    make_edge_table(CellType::prism), make_edge_table(CellType::hex)};

}  // namespace

int local_edge(CellType type, int a, int b) {
  return edge_tables[static_cast<int>(type)][a][b];
}

CellDual compute_cell_dual(CellType type, std::span<const Vec3> x) {
  const CellTopology& topo = topology(type);
  const EdgeTable& table = edge_tables[static_cast<int>(type)];
  CellDual d;  // edge areas start at zero (Vec3); sub_tet_volume is filled up to sub_tet_count
  d.volume.fill(0.0);
  Vec3 centre;
  for (int i = 0; i < topo.vertex_count; ++i) centre += x[i];
  centre *= 1.0 / topo.vertex_count;

  for (const LocalFace& f : topo.faces) {
    Vec3 cf;
    for (int k = 0; k < f.size; ++k) cf += x[f.v[k]];
    cf *= 1.0 / f.size;
    for (int k = 0; k < f.size; ++k) {
      const int p = f.v[k], q = f.v[(k + 1) % f.size];
      const Vec3 m = 0.5 * (x[p] + x[q]);
      // Triangle (m, cf, centre): on an outward face traversed p -> q its area vector
      // 0.5 (centre - m) x (cf - m) points from p towards q.
      const Vec3 s = 0.5 * cross(centre - m, cf - m);
      const Vec3 moment = cross((1.0 / 3.0) * (m + cf + centre), s);
      const int e = table[p][q];
      if (e > 0) {
        d.edge_area[e - 1] += s;
        d.edge_moment[e - 1] += moment;
      } else {
        d.edge_area[-e - 1] -= s;
        d.edge_moment[-e - 1] -= moment;
      }
      const double vp = tet_volume(x[p], cf, m, centre);
      const double vq = tet_volume(x[q], m, cf, centre);
      d.volume[p] += vp;
      d.volume[q] += vq;
      d.sub_tet_volume[d.sub_tet_count++] = vp;
      d.sub_tet_volume[d.sub_tet_count++] = vq;
    }
  }
  return d;
}

double cell_volume(CellType type, std::span<const Vec3> x) {
  const CellDual d = compute_cell_dual(type, x);
  double v = 0.0;
  for (int i = 0; i < topology(type).vertex_count; ++i) v += d.volume[i];
  return v;
}

}  // namespace mtsflow::mesh
