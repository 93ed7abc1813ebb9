#pragma once
// The right side of one vertex's block equation in the SGS sweeps (point and line-implicit):
// b_v = -R_v - sum over v's neighbours j that `keep` accepts of [A-_j(S_vj) du_j - lambda_v,vj
// du_j] (docs/theory/flow-solver.md, "SGS with flux Jacobians"), with zero momentum rows at
// no-slip vertices (their momentum increment stays exactly zero).
#include <cstddef>
#include <span>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/flux_jacobian.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/sgs.hpp"

namespace mtsflow::flow::detail {

/// keep(j): whether neighbour j's increment enters (point SGS: the lower colours in a forward
/// half; line SGS: every neighbour but the vertex's two on its line).
template <bool Viscous, class Keep>
State5 sgs_right_side(const Gas& gas, const FlowGeometry& g, std::span<const State5> w,
                      std::span<const SgsVertexTerms> terms, std::span<const State5> residual,
                      double omega, std::span<const double> edge_viscous,
                      std::span<const State5> du, std::size_t v, const Keep& keep) {
  const mesh::VertexGraph& graph = g.graph;
  const auto iv = static_cast<mesh::Index>(v);
  State5 b;
  for (std::size_t q = 0; q < 5; ++q) b[q] = -residual[v][q];
  for (std::int64_t k = graph.begin(iv); k < graph.end(iv); ++k) {
    const auto s = static_cast<std::size_t>(k);
    const auto j = static_cast<std::size_t>(graph.neighbour[s]);
    if (!keep(j)) continue;
    const auto e = static_cast<std::size_t>(graph.edge[s]);
    const Vec3 area = static_cast<double>(graph.sign[s]) * g.dual->edge_area[e];
    const double speed = g.moving() ? graph.sign[s] * g.edge_face_speed[e] : 0.0;
    const State5 a = split_flux_increment(gas, prim_from_array(w[j]), terms[j].sound_speed,
                                          terms[j].enthalpy, area, speed, du[j], -1.0, omega);
    for (std::size_t q = 0; q < 5; ++q) b[q] -= a[q];
    if constexpr (Viscous)
      for (std::size_t q = 0; q < 5; ++q) b[q] += edge_viscous[e] * du[j][q];
  }
  if (g.no_slip[v]) b[1] = b[2] = b[3] = 0.0;
  return b;
}

}  // namespace mtsflow::flow::detail
