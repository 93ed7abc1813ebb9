#pragma once
// Line-implicit symmetric Gauss-Seidel ("line SGS", docs/theory/flow-solver.md, "Line-implicit
// SGS"): the system of SGS (sgs.hpp),
//   D_i dU_i + sum_j C_ij dU_j = -R_i,   C_ij = A-_j(S_ij) - lambda_v,ij I,
// relaxed entity by entity over the lines of mesh/implicit_lines.hpp instead of vertex by vertex.
// For a line v_1 .. v_m the couplings to its own predecessor and successor are kept on the left,
//   L_k dU_k-1 + D_k dU_k + U_k dU_k+1 = b_k = -R_k - sum_{j not v_k-1, v_k+1} C_kj dU_j,
// (L_k = C_k,k-1, U_k = C_k,k+1) and solved exactly by block elimination (the Thomas algorithm):
//   D'_1 = D_1,  D'_k = D_k - L_k G_k-1,  G_k = D'_k^-1 U_k,
//   y_1 = D'_1^-1 b_1,  y_k = D'_k^-1 (b_k - L_k y_k-1),  dU_m = y_m,  dU_k = y_k - G_k dU_k+1.
// The factors (D'_k in LU form, L_k, G_k) are formed once per pseudo-time step; every right side
// b_k of a line is gathered before its elimination, from the latest values of the other entities
// (and of the line's own non-adjacent vertices). A single vertex is the line m = 1: plain SGS.
// No-slip vertices keep identity momentum rows: their rows of L_k and U_k are zero, like their
// momentum right side. Entities of one colour share no edge, so a colour relaxes in parallel,
// and the result does not depend on the thread count.
#include <span>
#include <vector>

#include "engine/flow/sgs.hpp"
#include "engine/mesh/implicit_lines.hpp"

namespace mtsflow::flow {

/// The elimination factors, indexed by position in lines.vertices: LU of D'_k for every vertex,
/// L_k and G_k for the line vertices only (600 B per line vertex, 200 B per other vertex).
struct LineSgsFactors {
  std::vector<LuFactors5> diagonal;
  std::vector<Matrix5> lower;
  std::vector<Matrix5> gain;
  std::vector<Matrix5> blocks;  ///< scratch: the D_i of the step, per vertex
  std::vector<State5> scratch;  ///< scratch: the right sides of the line vertices
};

/// C_ij of graph slot s of vertex i (j its neighbour there), with no-slip momentum rows zeroed.
Matrix5 sgs_coupling(const Gas& gas, const FlowGeometry& geometry, std::span<const State5> w,
                     double omega, std::span<const double> edge_viscous, mesh::Index i,
                     std::int64_t s);

/// Forms the factors for the step's state (once per pseudo-time step).
void line_sgs_factor(const Gas& gas, const FlowGeometry& geometry, const mesh::ImplicitLines& lines,
                     const SgsDiagonalInput& in, std::span<const double> edge_viscous,
                     LineSgsFactors& factors);

struct LineSgsInput {
  std::span<const State5> w;                  ///< primitive state per vertex
  std::span<const State5> residual;           ///< R per vertex
  std::span<const SgsVertexTerms> terms;      ///< per vertex (sgs_vertex_terms)
  double omega = 1.5;                         ///< as in SgsDiagonalInput
  std::span<const double> edge_viscous = {};  ///< lambda_v,ij per edge; empty: inviscid
};

/// `sweeps` (>= 1) symmetric sweeps (colours ascending, then descending) from dU = 0.
void line_sgs_solve(const Gas& gas, const FlowGeometry& geometry, const mesh::ImplicitLines& lines,
                    const LineSgsInput& in, LineSgsFactors& factors, std::span<State5> du,
                    int sweeps);

}  // namespace mtsflow::flow
