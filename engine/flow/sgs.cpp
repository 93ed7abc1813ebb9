#include "engine/flow/sgs.hpp"

#include "engine/flow/sgs_right_side.hpp"

#include <tbb/parallel_for.h>

namespace mtsflow::flow {

namespace {

using mesh::Index;

constexpr std::size_t grain = 1024;

template <class Body>
void for_vertices(std::size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) body(v);
                    });
}

template <class Body>
void for_colour(const FlowGeometry& g, int c, const Body& body) {
  const std::span<const Index> vs = g.vertex_colours.vertices_of(c);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vs.size(), grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k)
                        body(static_cast<std::size_t>(vs[k]));
                    });
}

/// D_i without the boundary faces' term: since A is linear in (S, s),
///   sum_j A+_i(S_ij, s_ij) = A_i(sum_j S_ij, sum_j s_ij) / 2 + (omega / 2) sum_j rho_i(S_ij) I,
/// one Jacobian per vertex instead of one per edge (and the closure sum_j S_ij = -S_b,i cancels
/// before the Jacobian is formed: A_i(sum_j S_ij) vanishes at interior vertices).
Matrix5 edge_block(const Gas& gas, const FlowGeometry& g, const SgsDiagonalInput& in,
                   std::size_t v) {
  const mesh::VertexGraph& graph = g.graph;
  const Prim w = prim_from_array(in.w[v]);
  Vec3 area_sum{};
  double speed_sum = 0.0, spectral = 0.0;
  for (std::int64_t k = graph.begin(static_cast<Index>(v)); k < graph.end(static_cast<Index>(v));
       ++k) {
    const auto s = static_cast<std::size_t>(k);
    const auto e = static_cast<std::size_t>(graph.edge[s]);
    const Vec3 area = static_cast<double>(graph.sign[s]) * g.dual->edge_area[e];
    const double speed = g.moving() ? graph.sign[s] * g.edge_face_speed[e] : 0.0;
    area_sum = area_sum + area;
    speed_sum += speed;
    spectral += spectral_radius(gas, w, area, speed);
  }
  Matrix5 d = flux_jacobian(gas, w, area_sum, speed_sum);
  for (double& x : d) x *= 0.5;
  double scalar = in.time_term[v] + 0.5 * in.omega * spectral;
  if (!in.viscous_sum.empty()) scalar += in.viscous_sum[v];
  for (std::size_t q = 0; q < 5; ++q) d[6 * q] += scalar;
  return d;
}

/// The blocks through `block(v)` (a Matrix5&): edges per vertex, then the boundary faces marker
/// by marker (the vertices of one marker in parallel), so a vertex on several markers receives
/// them in marker order.
template <class Block>
void assemble(const Gas& gas, const FlowGeometry& g, const SgsDiagonalInput& in,
              const Block& block) {
  for_vertices(in.w.size(), [&](std::size_t v) { block(v) = edge_block(gas, g, in, v); });
  const mesh::MedianDual& d = *g.dual;
  for (std::size_t m = 0; m < d.boundary.size(); ++m) {
    // A no-slip wall's flux (0, p S, p (u_wall . S)) has no mass row, its momentum rows are
    // replaced below, and its energy row is p's derivative times the wall's normal speed: its
    // spectral radius, which would damp the wall vertices' mass and energy as if mass crossed
    // the wall, is left out (at rest exactly; moving, the energy row's p u_wall . S part is).
    if (g.marker_kind[m] == BoundaryKind::no_slip_wall) continue;
    const mesh::BoundaryMetrics& b = d.boundary[m];
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, b.vertices.size(), grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k) {
                          const auto v = static_cast<std::size_t>(b.vertices[k]);
                          const double speed = g.moving() ? g.boundary_face_speed[m][k] : 0.0;
                          const double rho =
                              spectral_radius(gas, prim_from_array(in.w[v]), b.area[k], speed);
                          Matrix5& a = block(v);
                          for (std::size_t q = 0; q < 5; ++q) a[6 * q] += 0.5 * rho;
                        }
                      });
  }
  // No-slip vertices: the momentum rows become (scaled) identity rows, so that with a zero
  // momentum right-hand side (right_side) their momentum increment is exactly zero and the mass
  // and energy increments are those of the fixed wall velocity.
  for_vertices(in.w.size(), [&](std::size_t v) {
    if (!g.no_slip[v]) return;
    Matrix5& a = block(v);
    for (std::size_t q = 1; q < 4; ++q)
      for (std::size_t c = 0; c < 5; ++c)
        if (c != q) a[5 * q + c] = 0.0;
  });
}

/// -R_v - sum over the neighbours j of v (LowerOnly: those of a lower colour) of A-_j(S_vj) du_j.
template <bool LowerOnly, bool Viscous>
State5 right_side(const Gas& gas, const FlowGeometry& g, const SgsInput& in,
                  std::span<const State5> du, std::size_t v) {
  const auto& colour = g.vertex_colours.colour;
  const std::uint16_t cv = colour[v];
  return detail::sgs_right_side<Viscous>(
      gas, g, in.w, in.terms, in.residual, in.omega, in.edge_viscous, du, v,
      [&](std::size_t j) { return !LowerOnly || colour[j] <= cv; });
}

}  // namespace

LuFactors5 lu_factor(const Matrix5& a) {
  LuFactors5 f{a};
  Matrix5& m = f.lu;
  for (std::size_t k = 0; k < 5; ++k) {
    const double inverse = 1.0 / m[6 * k];
    m[6 * k] = inverse;
    for (std::size_t r = k + 1; r < 5; ++r) {
      const double l = m[5 * r + k] * inverse;
      m[5 * r + k] = l;
      for (std::size_t c = k + 1; c < 5; ++c) m[5 * r + c] -= l * m[5 * k + c];
    }
  }
  return f;
}

State5 lu_solve(const LuFactors5& f, const State5& b) {
  const Matrix5& m = f.lu;
  State5 x;
  for (std::size_t r = 0; r < 5; ++r) {
    double y = b[r];
    for (std::size_t c = 0; c < r; ++c) y -= m[5 * r + c] * x[c];
    x[r] = y;
  }
  for (std::size_t r = 5; r-- > 0;) {
    double y = x[r];
    for (std::size_t c = r + 1; c < 5; ++c) y -= m[5 * r + c] * x[c];
    x[r] = y * m[6 * r];
  }
  return x;
}

void sgs_vertex_terms(const Gas& gas, std::span<const State5> w, std::span<SgsVertexTerms> terms) {
  for_vertices(w.size(), [&](std::size_t v) {
    const Prim p = prim_from_array(w[v]);
    terms[v] = {sound_speed(gas, p), total_enthalpy(gas, p)};
  });
}

void sgs_diagonal_blocks(const Gas& gas, const FlowGeometry& g, const SgsDiagonalInput& in,
                         std::span<Matrix5> blocks) {
  assemble(gas, g, in, [&](std::size_t v) -> Matrix5& { return blocks[v]; });
}

void sgs_factor_diagonal(const Gas& gas, const FlowGeometry& g, const SgsDiagonalInput& in,
                         std::span<LuFactors5> factors) {
  assemble(gas, g, in, [&](std::size_t v) -> Matrix5& { return factors[v].lu; });
  for_vertices(factors.size(), [&](std::size_t v) { factors[v] = lu_factor(factors[v].lu); });
}

namespace {

template <bool Viscous>
void forward(const Gas& gas, const FlowGeometry& g, const SgsInput& in, std::span<State5> du,
             bool first_sweep) {
  const int colours = g.vertex_colours.colour_count();
  if (first_sweep) {
    for (int c = 0; c < colours; ++c)
      for_colour(g, c, [&](std::size_t v) {
        du[v] = lu_solve(in.factors[v], right_side<true, Viscous>(gas, g, in, du, v));
      });
    return;
  }
  for (int c = 1; c < colours; ++c)
    for_colour(g, c, [&](std::size_t v) {
      du[v] = lu_solve(in.factors[v], right_side<false, Viscous>(gas, g, in, du, v));
    });
}

template <bool Viscous>
void backward(const Gas& gas, const FlowGeometry& g, const SgsInput& in, std::span<State5> du) {
  for (int c = g.vertex_colours.colour_count() - 2; c >= 0; --c)
    for_colour(g, c, [&](std::size_t v) {
      du[v] = lu_solve(in.factors[v], right_side<false, Viscous>(gas, g, in, du, v));
    });
}

}  // namespace

void sgs_forward(const Gas& gas, const FlowGeometry& g, const SgsInput& in, std::span<State5> du,
                 bool first_sweep) {
  if (in.edge_viscous.empty())
    forward<false>(gas, g, in, du, first_sweep);
  else
    forward<true>(gas, g, in, du, first_sweep);
}

void sgs_backward(const Gas& gas, const FlowGeometry& g, const SgsInput& in, std::span<State5> du) {
  if (in.edge_viscous.empty())
    backward<false>(gas, g, in, du);
  else
    backward<true>(gas, g, in, du);
}

void sgs_solve(const Gas& gas, const FlowGeometry& g, const SgsInput& in, std::span<State5> du,
               int sweeps) {
  for (int k = 0; k < sweeps; ++k) {
    sgs_forward(gas, g, in, du, k == 0);
    sgs_backward(gas, g, in, du);
  }
}

}  // namespace mtsflow::flow
