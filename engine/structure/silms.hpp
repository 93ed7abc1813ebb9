#pragma once
// Second-order semi-implicit linear multistep scheme ("SILMS", paper section 2.3, ref. 28) for
//   M xi'' + G xi' + K xi = Q(t, xi, xi_dot):
// the linear structural part by the trapezoidal rule (implicit, A-stable), the generalized force
// extrapolated to the mid-step with second-order Adams-Bashforth weights,
//   Q* = (3 Q^n - Q^(n-1)) / 2         (= average of Q^n and the extrapolated 2 Q^n - Q^(n-1)),
//   xi^(n+1) = xi^n + dt/2 (v^n + v^(n+1)),
//   M (v^(n+1) - v^n) = dt [Q* - K (xi^n + xi^(n+1))/2 - G (v^n + v^(n+1))/2].
// Eliminating xi^(n+1), the velocity increment solves one fixed linear system per step,
//   S dv = dt [Q* - K xi^n - (G + dt/2 K) v^n],   S = M + dt/2 G + dt^2/4 K,
// factorised once for the step size. Start-up (no Q^(n-1) yet): Q* = Q^0, a single step with a
// local error O(dt^2), so the global error stays O(dt^2). See docs/theory/structure.md.
#include <Eigen/Dense>
#include <functional>

#include "engine/structure/modal_model.hpp"

namespace mtsflow::structure {

/// Everything the integrator needs to continue a run bit for bit (for checkpoints).
struct SilmsState {
  long step = 0;                   ///< steps taken since the start time
  double start_time_s = 0.0;       ///< t at step 0; t^n = start_time_s + n dt
  Eigen::VectorXd xi;              ///< generalized coordinates xi^n
  Eigen::VectorXd xi_dot;          ///< their rates v^n
  Eigen::VectorXd previous_force;  ///< Q^(n-1); empty until the first step (start-up)
};

class SilmsIntegrator {
 public:
  /// Q^n from the time t^n and the state (xi^n, v^n) at that time.
  using ForceFunction = std::function<Eigen::VectorXd(double time_s, const Eigen::VectorXd& xi,
                                                      const Eigen::VectorXd& xi_dot)>;

  /// Factorises S for the step; any N >= 1 and any M, G, K with S invertible (else RunError).
  /// The state starts at rest at t = 0.
  SilmsIntegrator(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                  const Eigen::MatrixXd& stiffness, double time_step_s);
  SilmsIntegrator(const ModalModel& model, double time_step_s)
      : SilmsIntegrator(model.mass, model.damping, model.stiffness, time_step_s) {}

  /// Restarts from (xi, xi_dot) at time t; the next step is a start-up step.
  void reset(const Eigen::VectorXd& xi, const Eigen::VectorXd& xi_dot, double time_s = 0.0);

  /// Advances one step from t^n to t^(n+1) with the generalized force Q^n at t^n.
  void step(const Eigen::VectorXd& force_now);
  /// Advances one step, evaluating Q^n = force(t^n, xi^n, v^n).
  void step(const ForceFunction& force) { step(force(time_s(), state_.xi, state_.xi_dot)); }
  /// Advances the given number of steps with a force callback.
  void advance(const ForceFunction& force, long steps);

  int mode_count() const { return static_cast<int>(stiffness_.rows()); }
  double time_step_s() const { return time_step_s_; }
  double time_s() const {
    return state_.start_time_s + static_cast<double>(state_.step) * time_step_s_;
  }
  long step_count() const { return state_.step; }
  const Eigen::VectorXd& xi() const { return state_.xi; }
  const Eigen::VectorXd& xi_dot() const { return state_.xi_dot; }

  const SilmsState& state() const { return state_; }
  /// Continues from a saved state (sizes checked, RunError on mismatch).
  void set_state(const SilmsState& state);

 private:
  double time_step_s_;
  Eigen::MatrixXd stiffness_;                    // K
  Eigen::MatrixXd velocity_operator_;            // G + dt/2 K
  Eigen::PartialPivLU<Eigen::MatrixXd> system_;  // S = M + dt/2 G + dt^2/4 K
  SilmsState state_;
  Eigen::VectorXd rhs_, dv_;  // scratch, sized once
};

}  // namespace mtsflow::structure
