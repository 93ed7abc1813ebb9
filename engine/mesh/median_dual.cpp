#include "engine/mesh/median_dual.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/cell_dual.hpp"

namespace mtsflow::mesh {
namespace {

/// Compressed rows grouping slot ids by target: rows[t] holds the slots s with target[s] == t in
/// ascending s (a counting sort), which fixes the order in which contributions are added.
struct SlotRows {
  std::vector<std::int64_t> first;
  std::vector<std::int64_t> slots;
};

SlotRows group_slots(std::span<const Index> target, Index target_count) {
  SlotRows rows;
  rows.first.assign(static_cast<std::size_t>(target_count) + 1, 0);
  for (Index t : target) ++rows.first[static_cast<std::size_t>(t) + 1];
  for (std::size_t t = 1; t < rows.first.size(); ++t) rows.first[t] += rows.first[t - 1];
  rows.slots.resize(target.size());
  std::vector<std::int64_t> next(rows.first.begin(), rows.first.end() - 1);
  for (std::size_t s = 0; s < target.size(); ++s)
    rows.slots[next[target[s]]++] = static_cast<std::int64_t>(s);
  return rows;
}

template <class T>
void gather(const SlotRows& rows, std::span<const T> values, std::span<T> out) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 4096), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      T sum{};
      for (auto k = rows.first[t]; k < rows.first[t + 1]; ++k) sum += values[rows.slots[k]];
      out[t] = sum;
    }
  });
}

BoundaryMetrics marker_metrics(const Mesh& mesh, Index marker) {
  BoundaryMetrics b;
  b.marker = mesh.marker_name(marker);
  for (Index f = 0; f < mesh.boundary_face_count(); ++f)
    if (mesh.boundary_face_marker(f) == marker)
      for (Index v : mesh.boundary_face(f)) b.vertices.push_back(v);
  std::sort(b.vertices.begin(), b.vertices.end());
  b.vertices.erase(std::unique(b.vertices.begin(), b.vertices.end()), b.vertices.end());
  b.area.assign(b.vertices.size(), Vec3{});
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
      b.area[slot(v[k])] += 0.5 * cross(m - p, cf - p);
      b.area[slot(v[(k + 1) % n])] += 0.5 * cross(q - m, cf - m);
    }
  }
  return b;
}

}  // namespace

MedianDual build_median_dual(const Mesh& mesh) {
  MedianDual dual;
  dual.edges = extract_edges(mesh);
  const Index ncell = mesh.cell_count();

  // One slot per (cell, local edge): offsets are a prefix sum of the edge counts.
  std::vector<std::int64_t> edge_slot_first(static_cast<std::size_t>(ncell) + 1, 0);
  for (Index c = 0; c < ncell; ++c)
    edge_slot_first[c + 1] =
        edge_slot_first[c] + static_cast<std::int64_t>(topology(mesh.cell_type(c)).edges.size());
  std::vector<Index> slot_edge(static_cast<std::size_t>(edge_slot_first[ncell]));
  std::vector<Vec3> slot_area(slot_edge.size());
  std::vector<double> slot_volume(mesh.cell_nodes().size());

  tbb::parallel_for(tbb::blocked_range<Index>(0, ncell, 1024), [&](const auto& r) {
    std::array<Vec3, max_cell_vertices> x;
    for (Index c = r.begin(); c != r.end(); ++c) {
      const auto nodes = mesh.cell(c);
      const CellType type = mesh.cell_type(c);
      for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = mesh.point(nodes[k]);
      const CellDual d = compute_cell_dual(type, std::span<const Vec3>(x.data(), nodes.size()));
      const auto& edges = topology(type).edges;
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const Index a = nodes[edges[e].a], b = nodes[edges[e].b];
        const auto s = static_cast<std::size_t>(edge_slot_first[c]) + e;
        slot_edge[s] = dual.edges.find(a, b);
        slot_area[s] = a < b ? d.edge_area[e] : -d.edge_area[e];
      }
      const auto v0 = static_cast<std::size_t>(mesh.cell_offsets()[c]);
      for (std::size_t k = 0; k < nodes.size(); ++k) slot_volume[v0 + k] = d.volume[k];
    }
  });

  dual.edge_area.resize(dual.edges.size());
  gather<Vec3>(group_slots(slot_edge, dual.edges.size()), slot_area, dual.edge_area);
  dual.volume.resize(mesh.point_count());
  gather<double>(group_slots(mesh.cell_nodes(), mesh.point_count()), slot_volume, dual.volume);

  dual.boundary.resize(mesh.marker_count());
  tbb::parallel_for(Index{0}, mesh.marker_count(),
                    [&](Index m) { dual.boundary[m] = marker_metrics(mesh, m); });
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
