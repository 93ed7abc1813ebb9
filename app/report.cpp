#include "app/report.hpp"

#include <fmt/core.h>

#include <cmath>

namespace mtsflow::app {

std::string grid_table(const std::vector<PreparedGrid>& grids) {
  std::string out = fmt::format(
      "{:<14} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>7} {:>10} {:>6} "
      "{:>6} {:>8} {:>8}\n",
      "grid", "vertices", "cells", "tets", "pyramids", "prisms", "hexes", "markers", "min vol",
      "skew", "AR", "mesh s", "prep s");
  for (const PreparedGrid& g : grids) {
    const auto& q = g.quality;
    out += fmt::format(
        "{:<14} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>7} {:>10.3e} {:>6.3f} "
        "{:>6.2f} {:>8.2f} {:>8.2f}\n",
        g.grid.name, q.point_count, g.grid.mesh.cell_count(), q.cell_counts[0], q.cell_counts[1],
        q.cell_counts[2], q.cell_counts[3], g.grid.mesh.marker_count(), q.min_volume,
        q.max_skewness, q.max_aspect_ratio, g.make_seconds, g.prepare_seconds);
  }
  return out;
}

std::string volume_check(const PreparedGrid& g) {
  double dual = 0.0;
  for (double v : g.dual.volume) dual += v;  // serial: same bits on any thread count
  const double cells = g.quality.total_volume;
  return fmt::format(
      "  volume: cells {:.12e} m^3, dual {:.12e} m^3, relative difference {:.1e}; "
      "closure error {:.1e}\n",
      cells, dual, std::abs(dual - cells) / cells, mesh::max_closure_error(g.grid.mesh, g.dual));
}

std::string marker_table(const PreparedGrid& g) {
  const mesh::Mesh& m = g.grid.mesh;
  std::vector<int> faces(m.marker_count(), 0);
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) ++faces[m.boundary_face_marker(f)];
  std::string out = fmt::format("  {:<16} {:>8} {:>9} {:>30}\n", "marker", "faces", "vertices",
                                "area vector sum [m^2]");
  for (mesh::Index k = 0; k < m.marker_count(); ++k) {
    Vec3 sum;
    for (const Vec3& a : g.dual.boundary[k].area) sum += a;
    out += fmt::format("  {:<16} {:>8} {:>9} {:>9.4f} {:>9.4f} {:>9.4f}\n", m.marker_name(k),
                       faces[k], g.dual.boundary[k].vertices.size(), sum.x, sum.y, sum.z);
  }
  return out;
}

}  // namespace mtsflow::app
