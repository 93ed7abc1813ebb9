#pragma once
// Symmetric Gauss-Seidel with flux Jacobians ("SGS") on the median dual, swept in multicolour
// order (docs/theory/flow-solver.md, "SGS with flux Jacobians"). The implicit system of a
// pseudo-time step, with the first-order upwind linearisation of the edge flux
// F_ij ~ A+_i(S_ij) U_i + A-_j(S_ij) U_j (S_ij the dual-face area vector from i to j,
// A+- = (A +- omega rho_A I) / 2 of flux_jacobian.hpp at the vertex's own state),
//   D_i dU_i + sum_j (A-_j(S_ij) - lambda_v,ij I) dU_j = -R_i,
//   D_i = (V_i / dt_i) I + sum_j A+_i(S_ij) + (1/2) sum_b rho_b,i I + sum_j lambda_v,ij I,
// (rho_b,i = |V_r| + c |S_b,i| of the vertex's boundary faces at W_i: the far-field, slip-wall,
// symmetry and interface faces enter approximately, through their spectral radius only; no-slip
// wall faces, whose flux has no mass row and whose momentum rows are replaced, not at all;
// lambda_v,ij the viscous spectral radius of the edge, the Laplacian part of the viscous flux's
// Jacobian), is
// relaxed by symmetric Gauss-Seidel sweeps: colours ascending, then descending, each vertex
// solving
//   D_i dU_i = -R_i - sum_j A-_j(S_ij) dU_j
// with the neighbours' latest values. Vertices of one colour have no common edge, so a colour
// updates in parallel; every sum runs over the vertex's neighbours in their fixed order, so the
// result does not depend on the thread count. The 5x5 blocks D_i are LU-factorised once per
// pseudo-time step and stored, 25 doubles (200 B) per vertex; the off-diagonal products
// A-_j dU_j are matrix-free. The factorisation does not pivot: D_i is the identity times a
// scalar that dominates the eigenvalues of the rest (the docs give the bound), and elimination
// without pivoting is invariant under a change of the variables' units (D -> S D S^-1, S
// diagonal), where partial pivoting would pick pivots by the units of the conservative rows.
#include <span>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/flux_jacobian.hpp"
#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

/// LU factors of a 5x5 matrix without pivoting, A = L U: L unit lower (below the diagonal of
/// lu), U above it, and on the diagonal the reciprocals 1 / U_kk (the solve does not divide).
struct LuFactors5 {
  Matrix5 lu{};
};

/// Factorises a. Requires nonzero leading principal minors (tested for the worst SGS blocks).
LuFactors5 lu_factor(const Matrix5& a);
/// Solves A x = b with the factors of A.
State5 lu_solve(const LuFactors5& f, const State5& b);

struct SgsDiagonalInput {
  std::span<const State5> w;          ///< primitive state per vertex
  std::span<const double> time_term;  ///< V_i / dt_i per vertex
  double omega = 1.5;                 ///< spectral-radius factor of the split Jacobians, >= 1
  std::span<const double> viscous_sum = {};  ///< sum_j lambda_v,ij per vertex; empty: inviscid
};

/// The diagonal blocks D_i (not factorised), for tests and diagnostics.
void sgs_diagonal_blocks(const Gas& gas, const FlowGeometry& geometry, const SgsDiagonalInput& in,
                         std::span<Matrix5> blocks);
/// The LU factors of the diagonal blocks D_i, once per pseudo-time step.
void sgs_factor_diagonal(const Gas& gas, const FlowGeometry& geometry, const SgsDiagonalInput& in,
                         std::span<LuFactors5> factors);

/// Per vertex, what the off-diagonal products need of its state: computed once per pseudo-time
/// step (sgs_vertex_terms) instead of once per neighbour and sweep.
struct SgsVertexTerms {
  double sound_speed = 0.0;  ///< c(W_j)
  double enthalpy = 0.0;     ///< H(W_j)
};

/// c and H of every vertex's state.
void sgs_vertex_terms(const Gas& gas, std::span<const State5> w, std::span<SgsVertexTerms> terms);

struct SgsInput {
  std::span<const State5> w;                  ///< primitive state per vertex
  std::span<const State5> residual;           ///< R per vertex
  std::span<const LuFactors5> factors;        ///< of D_i per vertex (sgs_factor_diagonal)
  std::span<const SgsVertexTerms> terms;      ///< per vertex (sgs_vertex_terms)
  double omega = 1.5;                         ///< as in SgsDiagonalInput
  std::span<const double> edge_viscous = {};  ///< lambda_v,ij per edge; empty: inviscid
};

/// The forward half of a symmetric sweep (colours ascending), in place on du. The first sweep of
/// a step starts from dU = 0 and reads no value of du it has not written; a later one starts
/// from du and skips colour 0, whose inputs have not changed since the last backward half.
void sgs_forward(const Gas& gas, const FlowGeometry& geometry, const SgsInput& in,
                 std::span<State5> du, bool first_sweep);
/// The backward half (colours descending), in place on du; skips the last colour, whose inputs
/// have not changed since the forward half.
void sgs_backward(const Gas& gas, const FlowGeometry& geometry, const SgsInput& in,
                  std::span<State5> du);
/// `sweeps` (>= 1) symmetric sweeps from dU = 0.
void sgs_solve(const Gas& gas, const FlowGeometry& geometry, const SgsInput& in,
               std::span<State5> du, int sweeps);

}  // namespace mtsflow::flow
