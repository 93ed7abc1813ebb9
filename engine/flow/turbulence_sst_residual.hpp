#pragma once
// Menter's SST-2003 equations (turbulence_sst.hpp) on the median dual, for the conservative
// variables rho k and rho omega per vertex (docs/theory/turbulence.md section 6):
//   d(V_i (rho phi)_i)/dt = -R_i,  phi = k, omega,
//   R_i = sum_{edges ij} (F_c,ij - F_d,ij) + sum_b F_b,i - V_i Q_i,
// with, on the dual face of edge ij (S_ij from i to j, d = x_j - x_i, s_ij the ALE face speed),
//   m_ij = rho_f (u_f . S_ij - s_ij),  rho_f, u_f the averages of the two vertices,
//   F_c  = max(m_ij, 0) phi_i + min(m_ij, 0) phi_j                   (first-order upwind),
//   F_d  = c_f [(phi_j - phi_i) (e . S_ij) / |d| + sum_c g_c . (S_ij,c - (e . S_ij,c) e)],
//   c_f = mu_f + sigma_phi(F1_f) mu_t,f (averages), d = x_j - x_i, e = d / |d|,
// the element-based flux over the cell pieces S_ij,c of the dual face, each with its cell's
// Green-Gauss gradient g_c (mesh/cell_pieces.hpp) whose component along the edge is replaced by
// the two-point difference (exact for linear phi; it damps the hexahedra's hourglass modes, which
// the cells' averaged gradients do not see; on quadrilaterals split into right triangles it is
// the 5-point stencil), when the dual carries its cell pieces (the solver asks for them with
// SST); otherwise, the edge-based
//   F_d  = c_f (O + clamp(C, -L |O|, L |O|)),
//   O    = (phi_j - phi_i) (e . S_ij) / |d|,  e = d / |d|           (the edge-normal part),
//   C    = g . S_ij - (g . e)(e . S_ij),  g = (grad phi_i + grad phi_j) / 2  (its correction),
// the edge-corrected face gradient of SA with its non-orthogonal correction limited to
// L = diffusion_correction_limit (0.5) times the edge-normal part (OpenFOAM's "limited
// corrected 0.33"). Unlimited, the correction's averaged tangential gradient drove omega to zero
// next to the leading edge of the TMR plate, where omega's wall value is 5 orders above its
// neighbours'; limited, it loses the wall-normal diffusion that the diagonal and streamwise faces
// of split quadrilaterals carry (a third of it; turbulence.md section 6.1);
// on a far-field face, with m_b = rho_i (u_i . S_b,i - s_b,i),
//   F_b  = max(m_b, 0) phi_i + min(m_b, 0) phi_inf                   (no diffusion),
// no flux through symmetry, slip and no-slip walls, nothing on interfaces; and the point sources
// Q_i of sst_source (the blending F1 per vertex from sst_vertex_terms). No-slip wall vertices
// carry k = 0 and omega = omega_wall strongly: the caller zeroes their rows.
//
// The implicit coefficients are those of the Spalart-Allmaras equation (turbulence_sa_residual
// .hpp): per edge m_ij and a_ij = c_f |S_ij| / |d| (one per equation), per vertex the outflow
// sum and the source's non-positive jacobian; k and omega are relaxed one after the other with
// the scalar sweeps sa_implicit_diagonal / sa_implicit_solve. Every loop is per colour or per
// vertex: bitwise independent of the thread count.
#include <span>

#include "engine/core/vec3.hpp"
#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"
#include "engine/flow/turbulence_sst.hpp"

namespace mtsflow::flow {

struct SstResidualInput {
  std::span<const State5> w;              ///< primitive mean-flow state per vertex
  std::span<const Gradient5> grad;        ///< gradients of w per vertex (rows 1-3: velocity)
  std::span<const double> viscosity;      ///< mu per vertex, Pa s
  std::span<const double> k;              ///< m^2/s^2
  std::span<const double> omega;          ///< 1/s
  std::span<const Vec3> grad_k;           ///< m/s^2
  std::span<const Vec3> grad_omega;       ///< 1/(m s)
  std::span<const double> wall_distance;  ///< d per vertex, m
  std::span<const double> f1;             ///< F1 per vertex (sst_vertex_terms)
  std::span<const double> eddy;           ///< mu_t per vertex, Pa s (sst_vertex_terms)
  SstFreestream farfield;
  /// Element-based diffusion (the dual has cell pieces): grad_c k and grad_c omega per cell
  /// (mesh::cell_gradients); empty otherwise.
  std::span<const Vec3> cell_grad_k;
  std::span<const Vec3> cell_grad_omega;
};

/// The residual and implicit coefficients of one equation (k or omega).
struct SstEquationOutput {
  std::span<double> residual;         ///< R_i per vertex
  std::span<double> edge_diffusion;   ///< a_ij per edge (kg/s)
  std::span<double> outflow_sum;      ///< sum max(m, 0) + sum a_ij per vertex (kg/s)
  std::span<double> source_jacobian;  ///< per vertex (1/s, <= 0)
};

struct SstResidualOutput {
  std::span<double> edge_mass_flux;  ///< m_ij per edge (kg/s, from i to j)
  SstEquationOutput k, omega;
};

/// F1 per vertex and mu_t = rho a1 k / max(a1 omega, S F2) per vertex, from the mean flow's
/// velocity gradient, the wall distance and the gradients of k and omega.
void sst_vertex_terms(const SstConstants& c, const SstResidualInput& in, std::span<double> f1,
                      std::span<double> eddy);

/// The stages of one evaluation, in this order: the edge fluxes (which clear every output first),
/// the far-field fluxes, the point sources.
void add_sst_edge_fluxes(const SstConstants& c, const FlowGeometry& geometry,
                         const SstResidualInput& in, const SstResidualOutput& out);
void add_sst_boundary_fluxes(const FlowGeometry& geometry, const SstResidualInput& in,
                             const SstResidualOutput& out);
void add_sst_sources(const SstConstants& c, const FlowGeometry& geometry,
                     const SstResidualInput& in, const SstResidualOutput& out);

}  // namespace mtsflow::flow
