#pragma once
// The state and the two pseudo-time stages of Menter's SST-2003 equations on one component grid
// (docs/theory/turbulence.md section 6), loosely coupled to the mean flow like the
// Spalart-Allmaras equation: after the mean flow's update, the residuals of rho k and rho omega
// at the updated mean flow (turbulence_sst_residual.hpp), then one implicit solve per equation
// (k, then omega, each with the scalar sweeps of turbulence_sa_residual.hpp) and the update.
//
// Boundary values (Menter 1994; NASA TMR): at no-slip wall vertices k = 0 and
// omega = 60 nu_w / (beta1 d1^2), d1 the wall distance of the vertex's nearest neighbour off the
// wall; the far field brings k_inf and omega_inf in (sst_freestream). Positivity: an update never
// takes k or omega below a tenth of its previous value (a local under-relaxation that leaves
// the steady state alone).
#include <span>
#include <vector>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/turbulence_context.hpp"
#include "engine/flow/turbulence_sst.hpp"

namespace mtsflow::flow {

class SstEquations {
 public:
  SstEquations(const SstConstants& constants, const FlowGeometry& geometry,
               const SstFreestream& farfield, int sweeps);

  /// The wall distance per vertex (m); sets d1 of every no-slip vertex (the shortest of its
  /// edges where every neighbour is on a wall too). std::invalid_argument unless one value per
  /// vertex.
  void set_wall_distance(std::span<const double> distance_m);
  bool has_wall_distance() const { return !distance_.empty(); }

  /// k = k_inf, omega = omega_inf everywhere, then the wall values; rho k and rho omega at w.
  void initialise(std::span<const State5> w, std::span<const double> viscosity);
  /// rho k, rho omega from k, omega at the density of w (after the mean flow was reset).
  void follow_density(std::span<const State5> w, std::span<const double> viscosity);
  /// mu_t per vertex at the current k, omega and the velocity gradient of `ctx`.
  void eddy_viscosity(const TurbulenceContext& ctx, std::span<double> eddy);

  /// k, omega at the updated density, the wall values, their gradients, F1 and mu_t, the two
  /// residuals (the BDF term in dual time), their no-slip rows zeroed, and the norm of k's.
  void residual(const TurbulenceContext& ctx, std::span<double> eddy);
  /// The implicit solves and the update (positivity kept), the wall values, then mu_t.
  void update(const TurbulenceContext& ctx, std::span<double> eddy);
  /// Dual time: keeps rho k, rho omega as level n (and the previous level as n-1).
  void begin_physical_step();

  std::span<const double> k() const { return k_; }
  std::span<const double> omega() const { return omega_; }
  std::span<const double> f1() const { return f1_; }
  const SstFreestream& farfield() const { return farfield_; }
  /// RMS over vertices of the rho k residual per unit volume of the last residual(), and of
  /// rho omega's.
  double residual_norm_k() const { return norm_k_; }
  double residual_norm_omega() const { return norm_omega_; }
  /// omega at the wall (1/s) of the n-th no-slip vertex (ascending ids) for the wall viscosity
  /// mu_w and density rho_w; needs the wall distance.
  double wall_omega(std::size_t n, double mu_w, double rho_w) const;

 private:
  /// RunError naming vertex v, whose increment delta_ is not finite, with its terms.
  [[noreturn]] void throw_not_finite(const char* name, std::size_t v,
                                     std::span<const double> residual,
                                     std::span<const double> rho_phi) const;

  void impose_wall_values(std::span<const State5> w, std::span<const double> viscosity);

  SstConstants c_;
  const FlowGeometry* geometry_;
  SstFreestream farfield_;
  int sweeps_;
  std::vector<mesh::Index> no_slip_;    ///< ascending
  std::vector<double> first_distance_;  ///< d1 per no-slip vertex (same order)
  std::vector<double> distance_;
  std::vector<double> k_, omega_, rho_k_, rho_omega_, f1_;
  std::vector<Vec3> grad_k_, grad_omega_;
  std::vector<Vec3> cell_grad_k_, cell_grad_omega_;  ///< per cell, with the dual's cell pieces
  std::vector<double> edge_mass_, edge_diffusion_k_, edge_diffusion_omega_;
  std::vector<double> residual_k_, residual_omega_, outflow_k_, outflow_omega_;
  std::vector<double> jacobian_k_, jacobian_omega_, diagonal_, delta_;
  std::vector<double> rho_k_n_, rho_k_nm1_, rho_omega_n_, rho_omega_nm1_;
  double norm_k_ = 0.0, norm_omega_ = 0.0;
};

}  // namespace mtsflow::flow
