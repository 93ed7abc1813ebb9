#pragma once
// Second-order time integration of the 6-DOF system: the implicit midpoint rule on the full
// nonlinear equations, with the external loads extrapolated to the midpoint from the two latest
// load evaluations (second order; the first step holds them constant). Formula, start-up and
// properties in docs/theory/rigid-body.md.
#include <functional>
#include <numbers>

#include "engine/rigid/dynamics.hpp"

namespace mtsflow::rigid {

struct IntegratorOptions {
  /// The Newton iteration stops when every update |dz_i| <= tolerance * (1 + |z_i|).
  double tolerance = 1e-14;
  int max_iterations = 50;
  /// An Euler-angle attitude is refused (RunError) once |theta| would exceed this limit: the
  /// Euler kinematics divide by cos theta. Use AttitudeKind::quaternion for such motions.
  double euler_pitch_limit_rad = 89.0 * std::numbers::pi / 180.0;
};

/// The loads of the previous coupled step, the only state of the integrator beyond the
/// RigidState and the time: a checkpoint saves it so that a restart reproduces the run exactly.
struct LoadHistory {
  Loads loads;               ///< loads passed to the previous step (at its start time)
  double time_step_s = 0.0;  ///< that step's size
  bool valid = false;        ///< false: the next step holds its loads constant (start-up)
};

class RigidIntegrator {
 public:
  /// Loads at a time for a state (the callback form used by tests and exact forcing).
  using LoadFunction = std::function<Loads(double time_s, const RigidState& state)>;

  /// Throws InputError when an Euler attitude starts beyond the pitch limit or the options
  /// are not usable.
  RigidIntegrator(RigidBody body, const RigidState& initial, double start_time_s = 0.0,
                  IntegratorOptions options = {});

  /// Coupled form: loads_now are the loads at the current time for the current state (from
  /// CFD, say). They are extrapolated to the step's midpoint with the previous call's loads;
  /// the first step (or the first after reset_load_history) holds them constant.
  void step(const Loads& loads_now, double time_step_s);
  /// The same for one force and moment given in body or earth axes.
  void step(const Eigen::Vector3d& force_N, const Eigen::Vector3d& moment_N_m, double time_step_s,
            Axes axes = Axes::body);
  /// Callback form: loads evaluated at the midpoint time and state inside the implicit solve
  /// (the plain implicit midpoint rule). Restarts the load history of the coupled form.
  void step_with(const LoadFunction& loads, double time_step_s);

  /// Forgets the previous loads, e.g. when they jump at store release.
  void reset_load_history() { history_.valid = false; }
  const LoadHistory& load_history() const { return history_; }
  void set_load_history(const LoadHistory& h) { history_ = h; }

  const RigidState& state() const { return state_; }
  double time_s() const { return time_s_; }
  const RigidBody& body() const { return body_; }
  /// Newton iterations of the last step.
  int last_iterations() const { return last_iterations_; }

 private:
  using MidpointLoads = std::function<Loads(const RigidState& midpoint)>;
  void advance(const MidpointLoads& loads, double time_step_s);

  RigidBody body_;
  RigidState state_;
  double time_s_ = 0.0;
  IntegratorOptions options_;
  LoadHistory history_;
  int last_iterations_ = 0;
};

}  // namespace mtsflow::rigid
