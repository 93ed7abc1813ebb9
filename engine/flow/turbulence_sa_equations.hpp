#pragma once
// The state and the two pseudo-time stages of the Spalart-Allmaras equation (standard SA and
// SA-neg) on one component grid (docs/theory/turbulence.md section 5), loosely coupled to the
// mean flow: after the mean flow's update, the residual of rho nu~ at the updated mean flow
// (turbulence_sa_residual.hpp), then the scalar implicit solve and the update.
//
// Boundary values: nu~ = rho nu~ = 0 at no-slip wall vertices (their residual rows zeroed, their
// increments 0); the far field brings nu~_inf in. Standard SA clips rho nu~ at 0 after each
// update; SA-neg keeps negative values (its source and diffusion are designed for them).
#include <span>
#include <vector>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/turbulence_context.hpp"
#include "engine/flow/turbulence_sa.hpp"

namespace mtsflow::flow {

class SaEquations {
 public:
  /// `farfield`: nu~ of the free stream (m^2/s); `clip`: standard SA (true) or SA-neg (false);
  /// `sweeps` (>= 1): symmetric Gauss-Seidel sweeps per update.
  SaEquations(const SaConstants& constants, const FlowGeometry& geometry, double farfield,
              bool clip, int sweeps);

  /// The wall distance per vertex (m); std::invalid_argument unless one value per vertex.
  void set_wall_distance(std::span<const double> distance_m);
  bool has_wall_distance() const { return !distance_.empty(); }

  /// nu~ = nu~_inf everywhere, then as follow_density.
  void initialise(std::span<const State5> w);
  /// nu~ per vertex (m^2/s), then as follow_density; std::invalid_argument unless one value per
  /// vertex.
  void set_nu_tilde(std::span<const State5> w, std::span<const double> nu_tilde);
  /// nu~ = 0 at no-slip vertices, then rho nu~ from nu~ at the density of w (after the mean flow
  /// or nu~ was reset).
  void follow_density(std::span<const State5> w);
  /// mu_t,i = sa_eddy_viscosity(rho_i, mu_i, nu~_i) at the current nu~ and the mean flow of
  /// `ctx`.
  void eddy_viscosity(const TurbulenceContext& ctx, std::span<double> eddy) const;

  /// nu~ at the updated density, its gradient, the residual (convection, diffusion, sources, far
  /// field; the BDF term in dual time), its no-slip rows zeroed, and its norm.
  void residual(const TurbulenceContext& ctx);
  /// The implicit diagonal and sweeps, rho nu~ += delta (standard SA: clipped at 0; quasi-2-D
  /// pairs averaged; no-slip vertices 0), then nu~ and mu_t.
  void update(const TurbulenceContext& ctx, std::span<double> eddy);
  /// Dual time: keeps rho nu~ as level n (and the previous level as n-1).
  void begin_physical_step();

  std::span<const double> nu_tilde() const { return nu_tilde_; }
  /// nu~ of the free stream (m^2/s).
  double farfield() const { return farfield_; }
  /// The implicit diagonal D_i of rho nu~ of the last update().
  std::span<const double> diagonal() const { return diagonal_; }
  /// RMS over vertices of the rho nu~ residual per unit volume of the last residual()
  /// (kg/(m s^2)).
  double residual_norm() const { return norm_; }

 private:
  SaConstants c_;
  const FlowGeometry* geometry_;
  double farfield_;
  bool clip_;
  int sweeps_;
  std::vector<mesh::Index> no_slip_;  ///< ascending
  std::vector<double> distance_;
  std::vector<double> nu_tilde_, rho_nu_tilde_;
  std::vector<Vec3> grad_nu_tilde_;
  std::vector<double> residual_, delta_, diagonal_;
  std::vector<double> edge_mass_, edge_diffusion_, outflow_, jacobian_;
  std::vector<double> rho_nu_tilde_n_, rho_nu_tilde_nm1_;  ///< dual time: levels n, n-1
  double norm_ = 0.0;
};

}  // namespace mtsflow::flow
