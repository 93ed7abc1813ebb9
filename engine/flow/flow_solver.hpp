#pragma once
// The flow solver of one component grid: its state and work arrays, and the stages of one
// pseudo-time iteration (docs/theory/flow-solver.md), each a method so that a flow
// graph (graph/pseudo_time_graph.hpp) or a plain loop can run them in order:
//   gradients -> limiters -> edge fluxes -> boundary fluxes -> time step ->
//   LU-SGS forward -> LU-SGS backward -> update -> primitives (with the residual norm taken
//   after the boundary fluxes).
// Steady mode: local time step dt_i = CFL V_i / sum_j lambda_ij, so the LU-SGS diagonal is
// D_i = (1 / CFL + omega / 2) sum_j lambda_ij.
#include <span>
#include <vector>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/limiter_field.hpp"
#include "engine/flow/residual.hpp"

#include <optional>

namespace mtsflow::flow {

struct SolverOptions {
  ResidualOptions residual;
  bool second_order = false;  ///< MUSCL reconstruction with gradients and limiters
  GradientKind gradient = GradientKind::least_squares;
  LimiterParameters limiter;
  double cfl = 10.0;
  double omega = 1.5;  ///< LU-SGS spectral-radius factor (>= 1)
};

class FlowSolver {
 public:
  FlowSolver(const Gas& gas, const FlowGeometry& geometry, const Prim& freestream,
             const SolverOptions& options);

  /// Sets every vertex to the state w.
  void initialise(const Prim& w);
  /// Sets the conservative state from a primitive one per vertex.
  void set_primitive(std::span<const State5> w);

  // --- the stages of one pseudo-time iteration -----------------------------------------------
  /// W from U; RunError naming the vertex (lowest id), its position and values for a NaN or a
  /// non-positive density or pressure.
  void primitives();
  /// Second order only (no-ops otherwise): gradients of W, then the limiter factors.
  void gradients();
  void limiters();
  void edge_fluxes();
  void boundary_fluxes();
  void time_step();
  void sweep_forward();
  void sweep_backward();
  void update();
  /// RMS over vertices of the density residual per unit volume, R_rho,i / V_i.
  double residual_norm() const;

  /// All stages in order; returns residual_norm() of the residual evaluated in this iteration.
  double iterate();

  void set_cfl(double cfl) { options_.cfl = cfl; }
  const SolverOptions& options() const { return options_; }
  std::span<const State5> primitive() const { return w_; }
  std::span<const State5> conservative() const { return u_; }
  std::span<const State5> residual() const { return r_; }
  const FlowGeometry& geometry() const { return *geometry_; }
  const Gas& gas() const { return gas_; }
  const Prim& freestream() const { return freestream_; }

 private:
  ResidualInput residual_input() const;
  ResidualOutput residual_output();

  Gas gas_;
  const FlowGeometry* geometry_;
  Prim freestream_;
  SolverOptions options_;
  std::vector<State5> u_, w_, r_, du_, dstar_;
  std::vector<double> spectral_sum_, edge_spectral_, diagonal_;
  std::optional<GradientOperator> gradient_;
  std::optional<LimiterField> limiter_;
  std::vector<Gradient5> grad_;
  std::vector<State5> phi_;
};

}  // namespace mtsflow::flow
