#include "engine/flow/line_sgs.hpp"

#include "engine/flow/sgs_right_side.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace mtsflow::flow {
namespace {

using mesh::Index;

constexpr std::size_t entity_grain = 64;

std::size_t at(std::int64_t k) {
  return static_cast<std::size_t>(k);
}

/// The slot of neighbour j in vertex i's row (rows are ascending).
std::int64_t slot_of(const mesh::VertexGraph& graph, Index i, Index j) {
  const auto row = graph.neighbour.begin();
  const auto it = std::lower_bound(row + graph.begin(i), row + graph.end(i), j);
  return it - row;
}

Matrix5 times(const Matrix5& a, const Matrix5& b) {
  Matrix5 c{};
  for (std::size_t r = 0; r < 5; ++r)
    for (std::size_t k = 0; k < 5; ++k) {
      const double x = a[5 * r + k];
      for (std::size_t q = 0; q < 5; ++q) c[5 * r + q] += x * b[5 * k + q];
    }
  return c;
}

template <class Body>
void for_entities(std::span<const Index> entities, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, entities.size(), entity_grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) body(entities[k]);
                    });
}

/// b_v = -R_v - sum over v's neighbours j other than `before` and `after` of C_vj du_j.
template <bool Viscous>
State5 right_side(const Gas& gas, const FlowGeometry& g, const LineSgsInput& in,
                  std::span<const State5> du, Index v, Index before, Index after) {
  return detail::sgs_right_side<Viscous>(gas, g, in.w, in.terms, in.residual, in.omega,
                                         in.edge_viscous, du, at(v), [&](std::size_t j) {
                                           const auto ij = static_cast<Index>(j);
                                           return ij != before && ij != after;
                                         });
}

/// Solves entity e exactly with its neighbours' latest du.
template <bool Viscous>
void relax(const Gas& gas, const FlowGeometry& g, const mesh::ImplicitLines& lines,
           const LineSgsInput& in, LineSgsFactors& f, std::span<State5> du, Index e) {
  const std::span<const Index> vs = lines.entity(e);
  const auto p0 = at(lines.first[at(e)]);
  const std::size_t m = vs.size();
  if (m == 1) {
    du[at(vs[0])] = lu_solve(f.diagonal[p0], right_side<Viscous>(gas, g, in, du, vs[0], -1, -1));
    return;
  }
  for (std::size_t k = 0; k < m; ++k)
    f.scratch[p0 + k] = right_side<Viscous>(gas, g, in, du, vs[k], k > 0 ? vs[k - 1] : -1,
                                            k + 1 < m ? vs[k + 1] : -1);
  for (std::size_t k = 0; k < m; ++k) {
    State5 b = f.scratch[p0 + k];
    if (k > 0) {
      const State5 l = multiply(f.lower[p0 + k], f.scratch[p0 + k - 1]);
      for (std::size_t q = 0; q < 5; ++q) b[q] -= l[q];
    }
    f.scratch[p0 + k] = lu_solve(f.diagonal[p0 + k], b);
  }
  du[at(vs[m - 1])] = f.scratch[p0 + m - 1];
  for (std::size_t k = m - 1; k-- > 0;) {
    const State5 gx = multiply(f.gain[p0 + k], du[at(vs[k + 1])]);
    State5 x = f.scratch[p0 + k];
    for (std::size_t q = 0; q < 5; ++q) x[q] -= gx[q];
    du[at(vs[k])] = x;
  }
}

template <bool Viscous>
void solve(const Gas& gas, const FlowGeometry& g, const mesh::ImplicitLines& lines,
           const LineSgsInput& in, LineSgsFactors& f, std::span<State5> du, int sweeps) {
  std::fill(du.begin(), du.end(), State5{});
  const int colours = lines.colour_count();
  const auto colour = [&](int c) {
    for_entities(lines.entities_of(c),
                 [&](Index e) { relax<Viscous>(gas, g, lines, in, f, du, e); });
  };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    // After the first sweep, colour 0's inputs have not changed since the backward half ended
    // with it; the last colour's not since the forward half did.
    for (int c = sweep == 0 ? 0 : 1; c < colours; ++c) colour(c);
    for (int c = colours - 2; c >= 0; --c) colour(c);
  }
}

}  // namespace

Matrix5 sgs_coupling(const Gas& gas, const FlowGeometry& g, std::span<const State5> w, double omega,
                     std::span<const double> edge_viscous, Index i, std::int64_t s) {
  const mesh::VertexGraph& graph = g.graph;
  const auto j = at(graph.neighbour[at(s)]);
  const auto e = at(graph.edge[at(s)]);
  const Vec3 area = static_cast<double>(graph.sign[at(s)]) * g.dual->edge_area[e];
  const double speed = g.moving() ? graph.sign[at(s)] * g.edge_face_speed[e] : 0.0;
  Matrix5 c = flux_jacobian_split(gas, prim_from_array(w[j]), area, speed, -1.0, omega);
  if (!edge_viscous.empty())
    for (std::size_t q = 0; q < 5; ++q) c[6 * q] -= edge_viscous[e];
  if (g.no_slip[at(i)])
    for (std::size_t q = 5; q < 20; ++q) c[q] = 0.0;
  return c;
}

void line_sgs_factor(const Gas& gas, const FlowGeometry& g, const mesh::ImplicitLines& lines,
                     const SgsDiagonalInput& in, std::span<const double> edge_viscous,
                     LineSgsFactors& f) {
  const std::size_t n = in.w.size();
  const auto line_vertices = at(lines.line_vertex_count());
  f.blocks.resize(n);
  f.diagonal.resize(n);
  f.lower.resize(line_vertices);
  f.gain.resize(line_vertices);
  f.scratch.resize(line_vertices);
  sgs_diagonal_blocks(gas, g, in, f.blocks);
  const auto entities = static_cast<std::size_t>(lines.entity_count());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, entities, entity_grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t e = r.begin(); e != r.end(); ++e) {
                        const std::span<const Index> vs = lines.entity(static_cast<Index>(e));
                        const auto p0 = at(lines.first[e]);
                        for (std::size_t k = 0; k < vs.size(); ++k) {
                          const Index v = vs[k];
                          Matrix5 d = f.blocks[at(v)];
                          if (k > 0) {
                            const Matrix5 l = sgs_coupling(gas, g, in.w, in.omega, edge_viscous, v,
                                                           slot_of(g.graph, v, vs[k - 1]));
                            f.lower[p0 + k] = l;
                            const Matrix5 lg = times(l, f.gain[p0 + k - 1]);
                            for (std::size_t q = 0; q < 25; ++q) d[q] -= lg[q];
                          }
                          f.diagonal[p0 + k] = lu_factor(d);
                          if (k + 1 < vs.size()) {
                            const Matrix5 u = sgs_coupling(gas, g, in.w, in.omega, edge_viscous, v,
                                                           slot_of(g.graph, v, vs[k + 1]));
                            Matrix5& gain = f.gain[p0 + k];
                            for (std::size_t c = 0; c < 5; ++c) {
                              const State5 column =
                                  lu_solve(f.diagonal[p0 + k],
                                           {u[c], u[5 + c], u[10 + c], u[15 + c], u[20 + c]});
                              for (std::size_t q = 0; q < 5; ++q) gain[5 * q + c] = column[q];
                            }
                          }
                        }
                      }
                    });
}

void line_sgs_solve(const Gas& gas, const FlowGeometry& g, const mesh::ImplicitLines& lines,
                    const LineSgsInput& in, LineSgsFactors& f, std::span<State5> du, int sweeps) {
  if (in.edge_viscous.empty())
    solve<false>(gas, g, lines, in, f, du, sweeps);
  else
    solve<true>(gas, g, lines, in, f, du, sweeps);
}

}  // namespace mtsflow::flow
