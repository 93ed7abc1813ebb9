#pragma once
// The flow solver of one component grid: its state and work arrays, and the stages of one
// pseudo-time iteration (docs/theory/flow-solver.md), each a method so that a flow
// graph (graph/pseudo_time_graph.hpp) or a plain loop can run them in order:
//   gradients -> limiters -> edge fluxes -> boundary fluxes -> time step ->
//   sweep forward -> sweep backward -> update -> primitives (with the residual norm taken
//   after the boundary fluxes) -> turbulence residual -> turbulence update.
// The turbulence model (Spalart-Allmaras, SA-neg, SST-2003) is loosely coupled: its equations
// (rho nu~, or rho k and rho omega) are marched in the same pseudo time after the mean flow's
// update, with the updated mean flow (docs/theory/turbulence.md sections 5 and 6); each model's
// state and stages live in its own class (turbulence_sa_equations.hpp,
// turbulence_sst_equations.hpp), called with the mean flow's view (TurbulenceContext).
// The implicit scheme of the sweeps is chosen once at set-up: matrix-free LU-SGS (lusgs.hpp),
// symmetric Gauss-Seidel with flux Jacobians (sgs.hpp), or its line-implicit form along the
// lines of strong coupling from the no-slip walls (line_sgs.hpp).
// Steady mode: local time step dt_i = CFL V_i / sum_j lambda_ij, so V_i / dt_i =
// sum_j lambda_ij / CFL; the LU-SGS diagonal is D_i = (1 / CFL + omega / 2) sum_j lambda_ij, the
// SGS blocks are D_i = (sum_j lambda_ij / CFL) I + sum_j A+_i(S_ij) + (1/2) sum_b rho_b,i I.
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/flow/limiter_field.hpp"
#include "engine/flow/line_sgs.hpp"
#include "engine/flow/residual.hpp"
#include "engine/flow/sgs.hpp"
#include "engine/flow/transport.hpp"
#include "engine/flow/turbulence_sa.hpp"
#include "engine/flow/turbulence_sa_equations.hpp"
#include "engine/flow/turbulence_sst_equations.hpp"
#include "engine/flow/vertex_loops.hpp"
#include "engine/flow/viscous_residual.hpp"

#include <optional>

namespace mtsflow::flow {

/// The implicit pseudo-time solver: matrix-free LU-SGS, SGS with flux Jacobians, or line SGS.
enum class ImplicitScheme { lusgs, sgs, line_sgs };

inline constexpr std::array<ImplicitScheme, 3> all_implicit_schemes = {
    ImplicitScheme::lusgs, ImplicitScheme::sgs, ImplicitScheme::line_sgs};

/// The case-file name: "lusgs", "sgs", "line_sgs".
std::string_view implicit_scheme_name(ImplicitScheme scheme);
/// The scheme of a case-file name; InputError naming `key`, the value and the accepted names.
ImplicitScheme parse_implicit_scheme(std::string_view name, std::string_view key = "flow.implicit");

/// The equations: Euler, the laminar Navier-Stokes equations, or the Reynolds-averaged ones with
/// the Spalart-Allmaras model (standard "SA" with nu~ >= 0 clipped, or SA-neg) or Menter's
/// SST-2003 model.
enum class FlowModel { euler, laminar, sa, sa_neg, sst };

inline constexpr std::array<FlowModel, 5> all_flow_models = {
    FlowModel::euler, FlowModel::laminar, FlowModel::sa, FlowModel::sa_neg, FlowModel::sst};

/// True for the Spalart-Allmaras models (sa, sa_neg).
constexpr bool is_spalart_allmaras(FlowModel model) {
  return model == FlowModel::sa || model == FlowModel::sa_neg;
}
/// True for the turbulence models (sa, sa_neg, sst).
constexpr bool is_turbulent(FlowModel model) {
  return is_spalart_allmaras(model) || model == FlowModel::sst;
}

/// The case-file name: "euler", "laminar", "sa", "sa_neg", "sst".
std::string_view flow_model_name(FlowModel model);
/// The model of a case-file name; InputError naming `key`, the value and the accepted names.
FlowModel parse_flow_model(std::string_view name, std::string_view key = "flow.model");

/// Physical time: steady (local pseudo-time steps only), or dual time stepping with BDF1 / BDF2.
enum class TimeScheme { steady, bdf1, bdf2 };

struct SolverOptions {
  FlowModel model = FlowModel::euler;
  Transport transport;  ///< viscous models: viscosity law and Prandtl numbers
  ResidualOptions residual;
  TimeScheme time = TimeScheme::steady;
  double physical_step_s = 0.0;  ///< dt of the physical time (dual time stepping)
  bool second_order = false;     ///< MUSCL reconstruction with gradients and limiters
  GradientKind gradient = GradientKind::least_squares;
  /// Least squares: inverse-distance-squared weights or none (GradientOperator).
  LsqWeighting gradient_weighting = LsqWeighting::inverse_distance_squared;
  LimiterParameters limiter;
  double cfl = 10.0;
  double omega = 1.5;  ///< spectral-radius factor of LU-SGS and of the SGS split Jacobians (>= 1)
  ImplicitScheme implicit = ImplicitScheme::lusgs;
  int sgs_sweeps = 1;  ///< symmetric Gauss-Seidel sweeps per pseudo-time step (SGS, >= 1)
  /// Line SGS: the anisotropy w_cn / (mean of the other weights) a line needs to grow (> 1).
  double line_ratio = 4.0;
  /// Line SGS: lines also from the anisotropic vertices away from the walls (wakes;
  /// mesh::build_implicit_lines' `interior`).
  bool line_interior = false;
  /// Turbulence models: scalar symmetric Gauss-Seidel sweeps of rho nu~ per step (>= 1).
  int turbulence_sweeps = 1;
  SaConstants sa;  ///< Spalart-Allmaras constants (sa, sa_neg)
  /// Symmetry planes also imposed strongly: at every symmetry vertex (not on a no-slip wall) the
  /// momentum residual and, after each update, the momentum lose their components along the
  /// vertex's symmetry normals (internal energy kept). Off: the weak (flux) condition only.
  bool strong_symmetry = false;
  /// Slip walls also imposed strongly, as strong_symmetry does for symmetry planes: the normal
  /// momentum relative to the wall's grid velocity is removed at every slip-wall vertex.
  bool strong_slip_wall = false;
  /// Quasi-2-D grids (one layer of cells between two symmetry planes, strong_symmetry on): each
  /// vertex is paired with its partner across the span (the edge along the plane normal), and
  /// both carry the mean of their residuals and states, so the planes cannot drift apart.
  bool quasi_2d = false;
  SstConstants sst;  ///< SST-2003 constants
  /// SST: the free stream's turbulence intensity I (a fraction) and eddy-viscosity ratio
  /// mu_t / mu, which set k_inf = 1.5 (I U)^2 and omega_inf = rho k_inf / (mu ratio).
  double turbulence_intensity = 0.001;
  double eddy_viscosity_ratio = 0.01;
};

class FlowSolver {
 public:
  /// InputError for sgs_sweeps < 1 (key "flow.sgs_sweeps"), turbulence_sweeps < 1 (key
  /// "flow.turbulence_sweeps"), for a no-slip wall marker with the Euler model, and (SST) for a
  /// turbulence intensity or eddy-viscosity ratio that is not positive (keys
  /// "flow.turbulence_intensity", "flow.eddy_viscosity_ratio") or a free stream at rest.
  FlowSolver(const Gas& gas, const FlowGeometry& geometry, const Prim& freestream,
             const SolverOptions& options);

  /// Sets every vertex to the state w (then the strong conditions: no-slip walls take their
  /// velocity, fixed vertices their state); turbulence models: nu~ = nu~_inf (0 at no-slip
  /// walls), or k = k_inf, omega = omega_inf (k = 0 and omega = omega_wall at no-slip walls).
  void initialise(const Prim& w);
  /// Sets the conservative state from a primitive one per vertex (then the strong conditions);
  /// nu~ (or k and omega) per vertex is kept (rho nu~ follows the new density).
  void set_primitive(std::span<const State5> w);
  /// Turbulence models: nu~ per vertex (m^2/s; then 0 at no-slip walls, and mu_t).
  void set_turbulence(std::span<const double> nu_tilde);
  /// Turbulence models: the wall distance per vertex (m; 0 on the walls). Required: a turbulent
  /// iteration without it throws std::logic_error (in its first stage). std::invalid_argument
  /// unless one value per vertex.
  void set_wall_distance(std::vector<double> distance_m);

  /// A prescribed source Q_i integrated over each dual cell (kg/s, N, W: V_i times the source
  /// density), so that d(V_i U_i)/dt = -R_i + Q_i; for manufactured solutions. Empty: none.
  void set_source(std::vector<State5> volume_source);
  /// Dirichlet vertices: each keeps the primitive state w[k] (its residual rows are zeroed and
  /// the update restores it), for manufactured solutions.
  void fix_states(std::vector<mesh::Index> vertices, std::span<const State5> w);

  // --- the stages of one pseudo-time iteration -----------------------------------------------
  /// W from U; RunError naming the vertex (lowest id), its position and values for a NaN or a
  /// non-positive density or pressure.
  void primitives();
  /// Second order only (no-ops otherwise): gradients of W, then the limiter factors.
  void gradients();
  void limiters();
  void edge_fluxes();
  void boundary_fluxes();
  /// Viscous models only (a no-op for Euler): mu per vertex, then the viscous edge and boundary
  /// fluxes with their spectral radii (viscous_residual.hpp).
  void viscous_fluxes();
  /// Dual time stepping only (a no-op when steady): adds the BDF term of the physical time to
  /// the residual, R*_i = R_i + (c0 V_i U_i + c1 V^n_i U^n_i + c2 V^(n-1)_i U^(n-1)_i) / dt.
  void unsteady_source();
  /// The prescribed source (set_source), R_i -= Q_i; a no-op without one.
  void volume_sources();
  /// The residual rows of strongly imposed values are zeroed: the momentum rows of no-slip wall
  /// vertices, every row of fixed vertices, and (strong_symmetry, strong_slip_wall) the normal
  /// momentum of symmetry and slip-wall vertices.
  void strong_conditions();
  /// The local time step and the implicit diagonal: LU-SGS's scalar D_i, or SGS's LU-factorised
  /// blocks D_i.
  void time_step();
  /// LU-SGS: the forward sweep (dU*). SGS: the forward half of the first symmetric sweep.
  void sweep_forward();
  /// LU-SGS: the backward sweep (dU). SGS: the backward half of the first symmetric sweep, then
  /// the remaining sgs_sweeps - 1 symmetric sweeps.
  void sweep_backward();
  /// U += dU, then the strong conditions: a no-slip wall vertex keeps its density and internal
  /// energy and takes the wall's velocity (the grid's vertex velocity; adiabatic wall); a fixed
  /// vertex takes its state.
  void update();
  /// Turbulence models only (no-ops otherwise): mu at the updated mean flow's temperatures, then
  /// nu~ = (rho nu~) / rho, the gradient of nu~, the residual of rho nu~ (convection, diffusion,
  /// sources, far field; the BDF term in dual time), its rows of no-slip vertices zeroed, and its
  /// norm (SaEquations::residual). SST: the same for rho k and rho omega (SstEquations::residual).
  void turbulence_residual();
  /// Turbulence models only: the mean flow's local time step V_i / dt_i, then the scalar implicit
  /// diagonal, the symmetric Gauss-Seidel sweeps, rho nu~ += delta (standard SA: clipped at 0;
  /// no-slip vertices 0), nu~ and mu_t (SaEquations::update). SST: SstEquations::update.
  void turbulence_update();
  /// RMS over vertices of the density residual per unit volume, R_rho,i / V_i.
  double residual_norm() const;
  /// RMS over vertices of the rho nu~ residual per unit volume of the last turbulence_residual()
  /// (kg/(m s^2); SST: of rho k, kg/(m s^3)); 0 for non-turbulent models.
  double turbulence_residual_norm() const {
    return sa_ ? sa_->residual_norm() : sst_ ? sst_->residual_norm_k() : 0.0;
  }

  /// All stages in order; returns residual_norm() of the residual evaluated in this iteration.
  double iterate();

  /// Dual time stepping: starts physical step n -> n+1, keeping U and the dual volumes as level
  /// n (and the previous ones as n-1; rho nu~ too). Call before the grid moves to t^(n+1). BDF2
  /// starts with one BDF1 step.
  void begin_physical_step();
  /// After the grid's metrics changed (it moved): refreshes the cached geometry of the gradient
  /// and limiter operators and the symmetry normals.
  void geometry_changed();
  long physical_steps() const { return physical_steps_; }

  void set_cfl(double cfl) { options_.cfl = cfl; }
  /// Frozen: limiters() keeps the current limiter factors instead of recomputing them (SU2's
  /// frozen limiter), so that the limiter's switching cannot stall the residual's convergence
  /// once the solution is close to steady. Thawing recomputes them at the next iteration.
  void freeze_limiter(bool frozen) { limiter_frozen_ = frozen; }
  /// On: the convective fluxes are first order (no reconstruction, the limiter not computed)
  /// although the solver was set up for second order, for a robust start (FUN3D's
  /// first_order_iterations); the viscous terms keep their gradients.
  void set_first_order(bool on) { first_order_ = on; }
  bool first_order() const { return first_order_ || !limiter_; }
  bool limiter_frozen() const { return limiter_frozen_; }
  const SolverOptions& options() const { return options_; }
  std::span<const State5> primitive() const { return w_; }
  std::span<const State5> conservative() const { return u_; }
  std::span<const State5> residual() const { return r_; }
  /// The limiter factors phi per vertex and variable (second order; empty otherwise).
  std::span<const State5> limiter_factors() const { return phi_; }
  /// Line SGS: the implicit lines (empty otherwise).
  const mesh::ImplicitLines& implicit_lines() const { return lines_; }
  const FlowGeometry& geometry() const { return *geometry_; }
  const Gas& gas() const { return gas_; }
  const Prim& freestream() const { return freestream_; }
  bool viscous() const { return options_.model != FlowModel::euler; }
  bool turbulent() const { return is_turbulent(options_.model); }
  /// nu~ per vertex (m^2/s; Spalart-Allmaras models, empty otherwise).
  std::span<const double> turbulence() const {
    return sa_ ? sa_->nu_tilde() : std::span<const double>{};
  }
  /// SST's equations (k, omega, F1 per vertex), or nullptr for the other models.
  const SstEquations* sst() const { return sst_ ? &*sst_ : nullptr; }
  /// mu_t per vertex (Pa s; turbulence models, empty otherwise).
  std::span<const double> eddy_viscosity() const { return eddy_; }
  /// The implicit diagonal D_i of rho nu~ of the last turbulence_update() (empty otherwise).
  std::span<const double> turbulence_diagonal() const {
    return sa_ ? sa_->diagonal() : std::span<const double>{};
  }
  /// nu~ of the free stream, 3 nu_inf (Spalart-Allmaras models; 0 otherwise).
  double turbulence_farfield() const { return sa_ ? sa_->farfield() : 0.0; }
  std::span<const double> wall_distance() const { return wall_distance_; }
  /// The inputs of the viscous terms at the current state (viscous models; after an iteration's
  /// gradients and viscous_fluxes stages, or after refresh_viscous()).
  ViscousInput viscous_input() const;
  /// Recomputes the gradients and viscosities of the current state (for loads and output).
  void refresh_viscous();
  /// Ascending vertex ids on no-slip wall markers.
  std::span<const mesh::Index> no_slip_vertices() const { return no_slip_; }

 private:
  ResidualInput residual_input() const;
  ResidualOutput residual_output();
  /// The strong conditions on U (no-slip walls, fixed vertices).
  void impose_strong_values();
  /// Turbulence models: rho nu~ = rho nu~ per vertex (after U or nu~ changed), 0 at no-slip
  /// vertices (SST: rho k, rho omega and their wall values), then mu_t.
  void turbulence_from_primitive();
  /// mu(T_i), then mu_t per vertex from nu~ (SST: from k, omega).
  void refresh_eddy_viscosity();
  void require_wall_distance() const;
  /// strong_symmetry, strong_slip_wall: the vertices of the strongly imposed planes and walls
  /// and their orthonormal normals.
  void find_symmetry_vertices();
  /// quasi_2d: the vertex pairs across the span, from the symmetry vertices (InputError for a
  /// vertex without exactly one partner).
  void find_span_pairs();
  /// Turbulence models: the mean flow's view for their stages (time_term_ filled by
  /// turbulence_update()).
  TurbulenceContext turbulence_context() const;

  Gas gas_;
  const FlowGeometry* geometry_;
  Prim freestream_;
  SolverOptions options_;
  const ImplicitScheme implicit_;  ///< fixed at set-up: the stages dispatch on it, once per call
  std::vector<State5> u_, w_, r_, du_, dstar_;  ///< dstar_: LU-SGS only
  /// diagonal_: LU-SGS's D_i, or SGS's V_i / dt_i
  std::vector<double> spectral_sum_, edge_spectral_, diagonal_;
  std::vector<LuFactors5> sgs_factors_;    ///< SGS only: LU factors of D_i (200 B per vertex)
  std::vector<SgsVertexTerms> sgs_terms_;  ///< SGS only: c and H per vertex (16 B per vertex)
  mesh::ImplicitLines lines_;              ///< line SGS only: the lines and their colouring
  LineSgsFactors line_factors_;            ///< line SGS only
  std::optional<GradientOperator> gradient_;
  std::optional<LimiterField> limiter_;
  std::vector<Gradient5> grad_;
  std::vector<State5> phi_;
  std::vector<double> viscosity_, viscous_sum_, edge_viscous_;  ///< viscous models only
  std::vector<mesh::Index> no_slip_;                            ///< no-slip wall vertices
  /// strong_symmetry, strong_slip_wall: a symmetry or slip-wall vertex with one or two
  /// orthonormal normals.
  struct SymmetryVertex {
    mesh::Index vertex = 0;
    int normals = 0;
    std::array<Vec3, 2> normal{};
  };
  std::vector<SymmetryVertex> symmetry_;
  std::vector<SpanPair> span_pairs_;     ///< quasi_2d: (lower, higher) vertex
  std::vector<mesh::Index> fixed_;       ///< Dirichlet vertices
  std::vector<State5> fixed_u_;          ///< their conservative states
  std::vector<State5> source_;           ///< Q_i per vertex, or empty
  std::vector<State5> u_n_, u_nm1_;      ///< dual time: U at levels n and n-1
  std::vector<double> vol_n_, vol_nm1_;  ///< dual time: dual volumes at levels n and n-1
  long physical_steps_ = 0;
  bool limiter_frozen_ = false;
  bool first_order_ = false;     ///< set_first_order
  std::array<double, 3> bdf_{};  ///< c0, c1, c2 of the current physical step (over dt)
  // Turbulence models only (all empty otherwise).
  std::vector<double> eddy_, wall_distance_;
  std::vector<double> time_term_;    ///< V_i / dt_i (+ c0 V_i) of the turbulence update
  std::optional<SaEquations> sa_;    ///< Spalart-Allmaras models only
  std::optional<SstEquations> sst_;  ///< SST only
};

}  // namespace mtsflow::flow
