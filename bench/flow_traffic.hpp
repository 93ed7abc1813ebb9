#pragma once
// The memory traffic that one pseudo-time iteration of FlowSolver must move (second order, least
// squares gradients weighted by 1/|d|^2, Venkatakrishnan, Roe, LU-SGS, fixed grid), counted from
// the arrays as engine/flow and engine/mesh store them. Each stage streams every array it
// touches once: a gathered neighbour value (w_k, x_k, dU*_k) is assumed to be still in cache
// (the best case of an RCM-ordered grid), a read-modify-write counts twice, a plain write once
// (no read-for-ownership, like the non-temporal copy the bandwidth is measured with). The floor
// is this count over the measured copy bandwidth (read + write bytes per second).
//
// N vertices, E edges, G = 2E vertex-graph entries, B boundary entries (a vertex once per
// marker it lies on). Element sizes: State5 40 B, Gradient5 120 B, Vec3 24 B, Index 4 B, row
// offset (int64) 8 B, colour (uint16) 2 B, edge sign (int8) 1 B, R^-1 (6 doubles) 48 B.
//
// stage            per vertex                                              per edge / entry
// gradients        w 40, row offset 8, x 24, R^-1 48, grad (write) 120      neighbour 4 G
// limiters         w 40 (global range) + w 40, row offset 8, x 24,         neighbour 4 G
//                  grad 120, (K h)^3 8, phi (write) 40
// edge_fluxes      clear R 40 + sum lambda 8; w 40, grad 120, phi 40,      colour order 4, i 4,
//                  x 24; R 2 x 40, sum lambda 2 x 8 (read-modify-write)    j 4, area 24,
//                                                                          lambda_ij (write) 8
// boundary_fluxes  per boundary entry: vertex id 4, area 24, w 40, R 2 x 40, sum lambda 2 x 8
// unsteady_source  none (steady: returns at once)
// residual_norm    R 40, V 8
// time_step        sum lambda 8, V 8 (times the dual-time c0 = 0), D (write) 8
// sweep_forward    colour order 4, colour 2, row offset 8, w 40, dU* 40,   neighbour 4 G, edge
//                  R 40, D 8, dU* (write) 40                               4 G, sign 1 G; area
//                                                                          24 E, lambda_ij 8 E
// sweep_backward   as forward with dU 40 (gathered), dU* 40, dU (write) 40 in place of dU*, R
// update           U 2 x 40 (read-modify-write), dU 40
// primitives       U 40, W (write) 40
#include <array>
#include <cstdint>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"

namespace mtsflow::bench {

/// The stages in iterate()'s order (the residual norm after the unsteady source).
struct Stage {
  enum : std::size_t {
    gradients,
    limiters,
    edge_fluxes,
    boundary_fluxes,
    unsteady_source,
    residual_norm,
    time_step,
    sweep_forward,
    sweep_backward,
    update,
    primitives,
    count
  };
};

inline constexpr std::array<const char*, Stage::count> stage_names = {
    "gradients", "limiters",  "edge_fluxes", "boundary_fluxes", "unsteady_source", "residual_norm",
    "time_step", "sweep_fwd", "sweep_bwd",   "update",          "primitives"};
static_assert(stage_names.back() != nullptr, "a name for every stage");

/// Bytes per stage of one iteration on `g` (the table above).
inline std::array<double, Stage::count> iteration_traffic(const flow::FlowGeometry& g) {
  using flow::Gradient5;
  using flow::State5;
  constexpr double s = sizeof(State5), gr = sizeof(Gradient5), x = sizeof(Vec3);
  constexpr double id = sizeof(mesh::Index), off = sizeof(std::int64_t), d = sizeof(double);
  constexpr double colour = sizeof(std::uint16_t), sign = sizeof(std::int8_t);
  constexpr double rinv = sizeof(std::array<double, 6>);
  const double n = static_cast<double>(g.vertex_count());
  const double e = static_cast<double>(g.dual->edges.size());
  const double entries = static_cast<double>(g.graph.neighbour.size());
  double b = 0.0;
  for (std::size_t m = 0; m < g.dual->boundary.size(); ++m)
    if (g.marker_kind[m] != flow::BoundaryKind::interface)
      b += static_cast<double>(g.dual->boundary[m].vertices.size());

  std::array<double, Stage::count> t{};
  t[Stage::gradients] = n * (s + off + x + rinv + gr) + entries * id;
  t[Stage::limiters] = n * (s + s + off + x + gr + d + s) + entries * id;
  t[Stage::edge_fluxes] = n * (s + d + s + gr + s + x + 2 * s + 2 * d) + e * (id + 2 * id + x + d);
  t[Stage::boundary_fluxes] = b * (id + x + s + 2 * s + 2 * d);
  t[Stage::residual_norm] = n * (s + d);
  t[Stage::time_step] = n * (3 * d);
  const double sweep =
      n * (id + colour + off + s + s + s + d + s) + entries * (2 * id + sign) + e * (x + d);
  t[Stage::sweep_forward] = sweep;
  t[Stage::sweep_backward] = sweep;
  t[Stage::update] = n * (3 * s);
  t[Stage::primitives] = n * (2 * s);
  return t;
}

}  // namespace mtsflow::bench
