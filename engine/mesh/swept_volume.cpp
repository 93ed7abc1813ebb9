#include "engine/mesh/swept_volume.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>

#include "engine/mesh/cell_dual.hpp"
#include "engine/mesh/edges.hpp"

namespace mtsflow::mesh {
namespace {

Vec3 triangle_area(const std::array<Vec3, 3>& t) {
  return 0.5 * cross(t[1] - t[0], t[2] - t[0]);
}

Vec3 average(std::span<const Vec3> x, std::span<const Index> ids) {
  Vec3 c;
  for (Index v : ids) c += x[static_cast<std::size_t>(v)];
  return (1.0 / static_cast<double>(ids.size())) * c;
}

/// The swept volumes of the boundary vertices' shares of one marker, in the order of the faces
/// and face edges of build_median_dual's boundary metrics.
std::vector<double> marker_swept(const Mesh& mesh, Index marker, const BoundaryMetrics& b,
                                 std::span<const Vec3> x0, std::span<const Vec3> x1) {
  std::vector<double> swept(b.vertices.size(), 0.0);
  auto slot = [&](Index v) {
    return static_cast<std::size_t>(std::lower_bound(b.vertices.begin(), b.vertices.end(), v) -
                                    b.vertices.begin());
  };
  for (Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != marker) continue;
    const auto v = mesh.boundary_face(f);
    const Vec3 cf0 = average(x0, v), cf1 = average(x1, v);
    const auto n = v.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto p = static_cast<std::size_t>(v[k]), q = static_cast<std::size_t>(v[(k + 1) % n]);
      const Vec3 m0 = 0.5 * (x0[p] + x0[q]), m1 = 0.5 * (x1[p] + x1[q]);
      // p's share is the triangle (x_p, m_pq, c_f), q's the triangle (m_pq, x_q, c_f).
      swept[slot(v[k])] += triangle_swept_volume({x0[p], m0, cf0}, {x1[p], m1, cf1});
      swept[slot(v[(k + 1) % n])] += triangle_swept_volume({m0, x0[q], cf0}, {m1, x1[q], cf1});
    }
  }
  return swept;
}

}  // namespace

double triangle_swept_volume(const std::array<Vec3, 3>& before, const std::array<Vec3, 3>& after) {
  const std::array<Vec3, 3> half = {0.5 * (before[0] + after[0]), 0.5 * (before[1] + after[1]),
                                    0.5 * (before[2] + after[2])};
  const Vec3 d =
      (1.0 / 3.0) * ((after[0] - before[0]) + (after[1] - before[1]) + (after[2] - before[2]));
  const Vec3 s = triangle_area(before) + 4.0 * triangle_area(half) + triangle_area(after);
  return dot(d, s) / 6.0;
}

std::array<double, max_cell_edges> cell_swept_volumes(CellType type, std::span<const Vec3> x0,
                                                      std::span<const Vec3> x1) {
  const CellTopology& topo = topology(type);
  std::array<double, max_cell_edges> swept{};
  Vec3 c0, c1;
  for (int i = 0; i < topo.vertex_count; ++i) {
    c0 += x0[i];
    c1 += x1[i];
  }
  c0 *= 1.0 / topo.vertex_count;
  c1 *= 1.0 / topo.vertex_count;
  // The faces and face edges in the order of compute_cell_dual.
  for (const LocalFace& f : topo.faces) {
    Vec3 cf0, cf1;
    for (int k = 0; k < f.size; ++k) {
      cf0 += x0[f.v[k]];
      cf1 += x1[f.v[k]];
    }
    cf0 *= 1.0 / f.size;
    cf1 *= 1.0 / f.size;
    for (int k = 0; k < f.size; ++k) {
      const int p = f.v[k], q = f.v[(k + 1) % f.size];
      const Vec3 m0 = 0.5 * (x0[p] + x0[q]), m1 = 0.5 * (x1[p] + x1[q]);
      // Triangle (m, centre, cf): area vector (1/2) (centre - m) x (cf - m), from p towards q.
      const double dv = triangle_swept_volume({m0, c0, cf0}, {m1, c1, cf1});
      const int e = local_edge(type, p, q);
      if (e > 0)
        swept[e - 1] += dv;
      else
        swept[-e - 1] -= dv;
    }
  }
  return swept;
}

SweptVolumes compute_swept_volumes(const Mesh& mesh, const MedianDual& dual,
                                   std::span<const Vec3> x0, std::span<const Vec3> x1) {
  const Index ncell = mesh.cell_count();
  const Index npoint = mesh.point_count();
  if (x0.size() != static_cast<std::size_t>(npoint) ||
      x1.size() != static_cast<std::size_t>(npoint) || dual.volume.size() != x0.size())
    throw std::invalid_argument("compute_swept_volumes: point counts differ from the mesh's");
  const VertexCells around = vertex_cells(mesh);

  // Pass 1, over cells: one slot per (cell, local edge).
  std::vector<std::int64_t> edge_slot_first(static_cast<std::size_t>(ncell) + 1, 0);
  for (Index c = 0; c < ncell; ++c)
    edge_slot_first[c + 1] =
        edge_slot_first[c] + static_cast<std::int64_t>(topology(mesh.cell_type(c)).edges.size());
  std::vector<double> slot(static_cast<std::size_t>(edge_slot_first[ncell]));
  tbb::parallel_for(tbb::blocked_range<Index>(0, ncell, 1024), [&](const auto& r) {
    std::array<Vec3, max_cell_vertices> a, b;
    for (Index c = r.begin(); c != r.end(); ++c) {
      const auto nodes = mesh.cell(c);
      const CellType type = mesh.cell_type(c);
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        a[k] = x0[static_cast<std::size_t>(nodes[k])];
        b[k] = x1[static_cast<std::size_t>(nodes[k])];
      }
      const auto d = cell_swept_volumes(type, std::span<const Vec3>(a.data(), nodes.size()),
                                        std::span<const Vec3>(b.data(), nodes.size()));
      const auto e0 = static_cast<std::size_t>(edge_slot_first[c]);
      for (std::size_t e = 0; e < topology(type).edges.size(); ++e) slot[e0 + e] = d[e];
    }
  });

  // Pass 2, over vertices: vertex v adds its cells' slots, in ascending cell order, into the
  // edges whose lower end it is (the order of build_median_dual).
  SweptVolumes out;
  out.edge.assign(static_cast<std::size_t>(dual.edges.size()), 0.0);
  tbb::parallel_for(tbb::blocked_range<Index>(0, npoint, 2048), [&](const auto& r) {
    for (Index v = r.begin(); v != r.end(); ++v)
      for (auto k = around.first[v]; k < around.first[v + 1]; ++k) {
        const Index c = around.cell[k];
        const int local = around.local[k];
        const auto nodes = mesh.cell(c);
        const auto& edges = topology(mesh.cell_type(c)).edges;
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const int other =
              edges[e].a == local ? edges[e].b : (edges[e].b == local ? edges[e].a : -1);
          if (other < 0 || nodes[other] < v) continue;
          const double s = slot[static_cast<std::size_t>(edge_slot_first[c]) + e];
          const Index edge = dual.edges.find(v, nodes[other]);
          out.edge[static_cast<std::size_t>(edge)] += edges[e].a == local ? s : -s;
        }
      }
  });

  out.boundary.resize(dual.boundary.size());
  tbb::parallel_for(std::size_t{0}, dual.boundary.size(), [&](std::size_t m) {
    out.boundary[m] = marker_swept(mesh, static_cast<Index>(m), dual.boundary[m], x0, x1);
  });
  return out;
}

std::vector<double> swept_volume_sum(const MedianDual& dual, const SweptVolumes& swept) {
  std::vector<double> sum(dual.volume.size(), 0.0);
  for (std::size_t e = 0; e < swept.edge.size(); ++e) {
    sum[static_cast<std::size_t>(dual.edges.i[e])] += swept.edge[e];
    sum[static_cast<std::size_t>(dual.edges.j[e])] -= swept.edge[e];
  }
  for (std::size_t m = 0; m < swept.boundary.size(); ++m)
    for (std::size_t k = 0; k < swept.boundary[m].size(); ++k)
      sum[static_cast<std::size_t>(dual.boundary[m].vertices[k])] += swept.boundary[m][k];
  return sum;
}

}  // namespace mtsflow::mesh
