#include "engine/mesh/cell_pieces.hpp"

#include <tbb/parallel_for.h>

#include <array>
#include <cstddef>

#include "engine/mesh/element.hpp"

namespace mtsflow::mesh {
namespace {

// Green-Gauss weights of one cell: w_k = (1 / V) sum_{faces f holding k} S_f / n_f.
void gradient_weights(CellType type, std::span<const Vec3> x, std::span<Vec3> w) {
  const CellTopology& t = topology(type);
  for (Vec3& v : w) v = Vec3{};
  double volume3 = 0.0;  // 3 V
  for (const LocalFace& f : t.faces) {
    Vec3 s, centre;
    if (f.size == 3) {
      s = 0.5 * cross(x[f.v[1]] - x[f.v[0]], x[f.v[2]] - x[f.v[0]]);
    } else {
      s = 0.5 * cross(x[f.v[2]] - x[f.v[0]], x[f.v[3]] - x[f.v[1]]);
    }
    for (int k = 0; k < f.size; ++k) centre += x[f.v[static_cast<std::size_t>(k)]];
    centre = (1.0 / f.size) * centre;
    volume3 += dot(centre, s);
    for (int k = 0; k < f.size; ++k) w[f.v[static_cast<std::size_t>(k)]] += (1.0 / f.size) * s;
  }
  const double scale = 3.0 / volume3;
  for (Vec3& v : w) v = scale * v;
}

}  // namespace

EdgeCellPieces build_edge_cell_pieces(const Mesh& mesh, const EdgeList& edges,
                                      std::span<const std::int64_t> slot_first,
                                      std::span<const Vec3> slot_area) {
  EdgeCellPieces p;
  const Index ncell = mesh.cell_count();
  const auto offsets = mesh.cell_offsets();
  p.cell_first.assign(offsets.begin(), offsets.end());
  p.cell_vertex.assign(mesh.cell_nodes().begin(), mesh.cell_nodes().end());
  p.weight.resize(p.cell_vertex.size());

  // Per (cell, local edge): the global edge and the piece oriented along it; per cell, the
  // gradient weights.
  std::vector<Index> slot_edge(slot_area.size());
  std::vector<Vec3> oriented(slot_area.size());
  tbb::parallel_for(tbb::blocked_range<Index>(0, ncell, 1024), [&](const auto& r) {
    std::array<Vec3, max_cell_vertices> x;
    for (Index c = r.begin(); c != r.end(); ++c) {
      const auto nodes = mesh.cell(c);
      const CellType type = mesh.cell_type(c);
      const auto& local = topology(type).edges;
      const auto s0 = static_cast<std::size_t>(slot_first[static_cast<std::size_t>(c)]);
      for (std::size_t e = 0; e < local.size(); ++e) {
        const Index a = nodes[local[e].a], b = nodes[local[e].b];
        slot_edge[s0 + e] = edges.find(a < b ? a : b, a < b ? b : a);
        oriented[s0 + e] = a < b ? slot_area[s0 + e] : -slot_area[s0 + e];
      }
      for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = mesh.point(nodes[k]);
      const auto w0 = static_cast<std::size_t>(offsets[static_cast<std::size_t>(c)]);
      gradient_weights(type, std::span<const Vec3>(x.data(), nodes.size()),
                       std::span<Vec3>(p.weight.data() + w0, nodes.size()));
    }
  });

  // Edge-major order: counted, then filled in ascending slot (cell) order.
  p.edge_first.assign(static_cast<std::size_t>(edges.size()) + 1, 0);
  for (const Index e : slot_edge) ++p.edge_first[static_cast<std::size_t>(e) + 1];
  for (std::size_t e = 0; e + 1 < p.edge_first.size(); ++e) p.edge_first[e + 1] += p.edge_first[e];
  p.cell.resize(slot_edge.size());
  p.area.resize(slot_edge.size());
  std::vector<std::int64_t> next(p.edge_first.begin(), p.edge_first.end() - 1);
  for (Index c = 0; c < ncell; ++c) {
    for (auto s = slot_first[static_cast<std::size_t>(c)];
         s < slot_first[static_cast<std::size_t>(c) + 1]; ++s) {
      const auto at = static_cast<std::size_t>(
          next[static_cast<std::size_t>(slot_edge[static_cast<std::size_t>(s)])]++);
      p.cell[at] = c;
      p.area[at] = oriented[static_cast<std::size_t>(s)];
    }
  }
  return p;
}

void cell_gradients(const EdgeCellPieces& pieces, std::span<const double> phi,
                    std::span<Vec3> grad) {
  tbb::parallel_for(tbb::blocked_range<Index>(0, pieces.cell_count(), 4096), [&](const auto& r) {
    for (Index c = r.begin(); c != r.end(); ++c) {
      Vec3 g;
      for (auto k = pieces.cell_first[static_cast<std::size_t>(c)];
           k < pieces.cell_first[static_cast<std::size_t>(c) + 1]; ++k) {
        const auto at = static_cast<std::size_t>(k);
        g += phi[static_cast<std::size_t>(pieces.cell_vertex[at])] * pieces.weight[at];
      }
      grad[static_cast<std::size_t>(c)] = g;
    }
  });
}

}  // namespace mtsflow::mesh
