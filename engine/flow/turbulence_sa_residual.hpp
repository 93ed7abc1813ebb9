#pragma once
// The Spalart-Allmaras equation (standard SA and SA-neg, turbulence_sa.hpp) on the median dual,
// for the conservative variable rho nu~ per vertex (docs/theory/turbulence.md section 5):
//   d(V_i (rho nu~)_i)/dt = -R_i,
//   R_i = sum_{edges ij} (F_c,ij - F_d,ij) + sum_b F_b,i - V_i Q_i,
// with, on the dual face of edge ij (S_ij from i to j, d = x_j - x_i, s_ij the ALE face speed),
//   m_ij  = rho_f (u_f . S_ij - s_ij),  rho_f, u_f the averages of the two vertices,
//   F_c   = max(m_ij, 0) nu~_i + min(m_ij, 0) nu~_j                       (first-order upwind),
//   F_d   = c_f g_f . S_ij,  c_f = (mu_f + rho_f nu~_f fn(nu~_f)) / sigma  (face averages),
//   g_f   = the edge-corrected face gradient of nu~ (viscous_flux.hpp's corrected_gradient);
// on a far-field face (the vertex's share S_b,i), with m_b = rho_i (u_i . S_b,i - s_b,i),
//   F_b   = max(m_b, 0) nu~_i + min(m_b, 0) nu~_inf                       (no diffusion),
// no flux through symmetry, slip and no-slip walls, nothing on interfaces; and the point source
// Q_i = sa_source(...).net() of the vertex (velocity gradient of the mean flow, wall distance
// d_i). No-slip wall vertices carry nu~ = 0 strongly: the caller zeroes their rows.
//
// The same loops store the implicit coefficients: per edge m_ij and a_ij = c_f |S_ij| / |d|,
// per vertex the outflow sum sum_faces max(m, 0) + sum_edges a_ij (kg/s) and the source's
// non-positive jacobian (1/s). The edge loop runs colour by colour in a fixed order, the
// vertex loops are per vertex: bitwise independent of the thread count.
//
// The implicit operator for x = delta(rho nu~) (nu~ = (rho nu~) / rho with rho frozen):
//   D_i x_i + sum_j O_ij x_j = -R_i,
//   D_i  = T_i + outflow_i / rho_i - V_i jacobian_i,   T_i = V_i / dt_i (+ c0 V_i, dual time),
//   O_ij = (min(m_ij, 0) - a_ij) / rho_j,
// relaxed by symmetric Gauss-Seidel sweeps in the vertex colouring (colours ascending, then
// descending, each vertex with its neighbours' latest values, x = 0 at the start and at no-slip
// vertices), or, given implicit lines (line SGS, mesh/implicit_lines.hpp), in the lines'
// colouring, each line solved exactly for its couplings along itself (scalar Thomas algorithm:
// c'_k = O_k,k+1 / p_k, x'_k = (b_k - O_k,k-1 x'_k-1) / p_k, p_k = D_k - O_k,k-1 c'_k-1, then
// x_k = x'_k - c'_k x_k+1), the other neighbours at their latest values.
#include <span>

#include "engine/core/vec3.hpp"
#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"
#include "engine/flow/turbulence_sa.hpp"
#include "engine/mesh/implicit_lines.hpp"

namespace mtsflow::flow {

struct SaResidualInput {
  std::span<const State5> w;              ///< primitive mean-flow state per vertex
  std::span<const Gradient5> grad;        ///< gradients of w per vertex (rows 1-3: velocity)
  std::span<const double> viscosity;      ///< mu per vertex, Pa s
  std::span<const double> nu_tilde;       ///< nu~ per vertex, m^2/s
  std::span<const Vec3> grad_nu_tilde;    ///< grad nu~ per vertex, m/s
  std::span<const double> wall_distance;  ///< d per vertex, m
  double nu_tilde_farfield = 0.0;         ///< nu~ of the free stream, m^2/s
};

struct SaResidualOutput {
  std::span<double> residual;         ///< R_i per vertex (kg m^2 / s^2)
  std::span<double> edge_mass_flux;   ///< m_ij per edge (kg/s, from i to j)
  std::span<double> edge_diffusion;   ///< a_ij = c_f |S_ij| / |d| per edge (kg/s)
  std::span<double> outflow_sum;      ///< sum max(m, 0) + sum a_ij per vertex (kg/s)
  std::span<double> source_jacobian;  ///< jacobian per vertex (1/s, <= 0)
};

/// The stages of one evaluation, in this order: the edge fluxes (which clear every output first),
/// the far-field fluxes, the point sources.
void add_sa_edge_fluxes(const SaConstants& c, const FlowGeometry& geometry,
                        const SaResidualInput& in, const SaResidualOutput& out);
void add_sa_boundary_fluxes(const FlowGeometry& geometry, const SaResidualInput& in,
                            const SaResidualOutput& out);
void add_sa_sources(const SaConstants& c, const FlowGeometry& geometry, const SaResidualInput& in,
                    const SaResidualOutput& out);

/// D_i = time_term_i + outflow_i / rho_i - V_i jacobian_i per vertex (1 at no-slip vertices,
/// whose increment is zero).
void sa_implicit_diagonal(const FlowGeometry& geometry, std::span<const State5> w,
                          std::span<const double> time_term, const SaResidualOutput& coefficients,
                          std::span<double> diagonal);

struct SaSweepInput {
  std::span<const State5> w;               ///< rho_j of the off-diagonal terms
  std::span<const double> residual;        ///< R_i
  std::span<const double> diagonal;        ///< D_i
  std::span<const double> edge_mass_flux;  ///< m_ij
  std::span<const double> edge_diffusion;  ///< a_ij
  /// Line SGS's lines, or null (or with no entities) for the point sweeps.
  const mesh::ImplicitLines* lines = nullptr;
};

/// `sweeps` (>= 1) symmetric Gauss-Seidel sweeps from x = 0; writes x = delta(rho nu~).
void sa_implicit_solve(const FlowGeometry& geometry, const SaSweepInput& in, std::span<double> x,
                       int sweeps);

}  // namespace mtsflow::flow
