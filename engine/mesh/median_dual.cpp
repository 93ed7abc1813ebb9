#include "engine/mesh/median_dual.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/cell_dual.hpp"

namespace mtsflow::mesh {
namespace {

BoundaryMetrics marker_metrics(const Mesh& mesh, Index marker) {
  BoundaryMetrics b;
  b.marker = mesh.marker_name(marker);
  for (Index f = 0; f < mesh.boundary_face_count(); ++f)
    if (mesh.boundary_face_marker(f) == marker)
      for (Index v : mesh.boundary_face(f)) b.vertices.push_back(v);
  std::sort(b.vertices.begin(), b.vertices.end());
  b.vertices.erase(std::unique(b.vertices.begin(), b.vertices.end()), b.vertices.end());
  b.area.assign(b.vertices.size(), Vec3{});
  b.moment.assign(b.vertices.size(), Vec3{});
  auto slot = [&](Index v) {
    return std::lower_bound(b.vertices.begin(), b.vertices.end(), v) - b.vertices.begin();
  };
  for (Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != marker) continue;
    const auto v = mesh.boundary_face(f);
    const Vec3 cf = centroid(mesh, v);
    const auto n = v.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& p = mesh.point(v[k]);
      const Vec3& q = mesh.point(v[(k + 1) % n]);
      const Vec3 m = 0.5 * (p + q);
      const Vec3 sp = 0.5 * cross(m - p, cf - p), sq = 0.5 * cross(q - m, cf - m);
      b.area[slot(v[k])] += sp;
      b.area[slot(v[(k + 1) % n])] += sq;
      b.moment[slot(v[k])] += cross((1.0 / 3.0) * (p + m + cf), sp);
      b.moment[slot(v[(k + 1) % n])] += cross((1.0 / 3.0) * (m + q + cf), sq);
    }
  }
  return b;
}

}  // namespace

MedianDual build_median_dual(const Mesh& mesh, bool with_cell_pieces) {
  MedianDual dual;
  const VertexCells around = vertex_cells(mesh);
  dual.edges = extract_edges(mesh, around);
  const Index ncell = mesh.cell_count();
  const Index npoint = mesh.point_count();

  // Pass 1, over cells: each cell's dual pieces, one slot per (cell, local edge) and per
  // (cell, local vertex).
  std::vector<std::int64_t> edge_slot_first(static_cast<std::size_t>(ncell) + 1, 0);
  for (Index c = 0; c < ncell; ++c)
    edge_slot_first[c + 1] =
        edge_slot_first[c] + static_cast<std::int64_t>(topology(mesh.cell_type(c)).edges.size());
  std::vector<Vec3> slot_area(static_cast<std::size_t>(edge_slot_first[ncell]));
  std::vector<Vec3> slot_moment(slot_area.size());
  std::vector<double> slot_volume(mesh.cell_nodes().size());
  tbb::parallel_for(tbb::blocked_range<Index>(0, ncell, 1024), [&](const auto& r) {
    std::array<Vec3, max_cell_vertices> x;
    for (Index c = r.begin(); c != r.end(); ++c) {
      const auto nodes = mesh.cell(c);
      const CellType type = mesh.cell_type(c);
      for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = mesh.point(nodes[k]);
      const CellDual d = compute_cell_dual(type, std::span<const Vec3>(x.data(), nodes.size()));
      const auto e0 = static_cast<std::size_t>(edge_slot_first[c]);
      for (std::size_t e = 0; e < topology(type).edges.size(); ++e) {
        slot_area[e0 + e] = d.edge_area[e];
        slot_moment[e0 + e] = d.edge_moment[e];
      }
      const auto v0 = static_cast<std::size_t>(mesh.cell_offsets()[c]);
      for (std::size_t k = 0; k < nodes.size(); ++k) slot_volume[v0 + k] = d.volume[k];
    }
  });

  // Pass 2, over vertices: vertex v sums its cells' pieces in ascending cell order into its
  // volume and into the edges whose lower end it is. No two tasks write the same value, and the
  // order of every sum is fixed by the mesh alone.
  dual.edge_area.assign(dual.edges.size(), Vec3{});
  dual.edge_moment.assign(dual.edges.size(), Vec3{});
  dual.volume.assign(npoint, 0.0);
  tbb::parallel_for(tbb::blocked_range<Index>(0, npoint, 2048), [&](const auto& r) {
    for (Index v = r.begin(); v != r.end(); ++v) {
      double volume = 0.0;
      for (auto k = around.first[v]; k < around.first[v + 1]; ++k) {
        const Index c = around.cell[k];
        const int local = around.local[k];
        const auto nodes = mesh.cell(c);
        volume += slot_volume[static_cast<std::size_t>(mesh.cell_offsets()[c]) + local];
        const auto& edges = topology(mesh.cell_type(c)).edges;
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const int other =
              edges[e].a == local ? edges[e].b : (edges[e].b == local ? edges[e].a : -1);
          if (other < 0 || nodes[other] < v) continue;
          const auto slot = static_cast<std::size_t>(edge_slot_first[c]) + e;
          const Vec3& s = slot_area[slot];
          const Vec3& mo = slot_moment[slot];
          // The slot is oriented local a -> b; the edge runs from v (lower) to the other end.
          const Index edge = dual.edges.find(v, nodes[other]);
          const bool forward = edges[e].a == local;
          dual.edge_area[edge] += forward ? s : -s;
          dual.edge_moment[edge] += forward ? mo : -mo;
        }
      }
      dual.volume[v] = volume;
    }
  });

  dual.boundary.resize(mesh.marker_count());
  tbb::parallel_for(Index{0}, mesh.marker_count(),
                    [&](Index m) { dual.boundary[m] = marker_metrics(mesh, m); });
  if (with_cell_pieces)
    dual.cell_pieces = build_edge_cell_pieces(mesh, dual.edges, edge_slot_first, slot_area);
  return dual;
}

double max_closure_error(const Mesh& mesh, const MedianDual& dual) {
  const auto n = static_cast<std::size_t>(mesh.point_count());
  std::vector<Vec3> residual(n);
  std::vector<double> scale(n, 0.0);
  for (Index e = 0; e < dual.edges.size(); ++e) {
    const Vec3& s = dual.edge_area[e];
    residual[dual.edges.i[e]] += s;
    residual[dual.edges.j[e]] -= s;
    scale[dual.edges.i[e]] += norm(s);
    scale[dual.edges.j[e]] += norm(s);
  }
  for (const BoundaryMetrics& b : dual.boundary)
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      residual[b.vertices[k]] += b.area[k];
      scale[b.vertices[k]] += norm(b.area[k]);
    }
  double worst = 0.0;
  for (std::size_t v = 0; v < n; ++v)
    if (scale[v] > 0) worst = std::max(worst, norm(residual[v]) / scale[v]);
  return worst;
}

}  // namespace mtsflow::mesh
