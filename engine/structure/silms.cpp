#include "engine/structure/silms.hpp"

#include <cmath>
#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::structure {

SilmsIntegrator::SilmsIntegrator(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                 const Eigen::MatrixXd& stiffness, double time_step_s)
    : time_step_s_(time_step_s), stiffness_(stiffness) {
  const Eigen::Index n = mass.rows();
  if (n < 1 || mass.cols() != n || damping.rows() != n || damping.cols() != n ||
      stiffness.rows() != n || stiffness.cols() != n) {
    throw RunError("SilmsIntegrator: M, G and K must all be N x N with N >= 1");
  }
  if (!(time_step_s > 0.0) || !std::isfinite(time_step_s)) {
    throw RunError("SilmsIntegrator: time step " + std::to_string(time_step_s) +
                   " s; expected a finite value > 0");
  }
  const double dt = time_step_s;
  velocity_operator_ = damping + 0.5 * dt * stiffness;
  const Eigen::MatrixXd s = mass + 0.5 * dt * damping + 0.25 * dt * dt * stiffness;
  system_.compute(s);
  const double pivot = system_.matrixLU().diagonal().cwiseAbs().minCoeff();
  if (!(pivot > 1e-14 * s.cwiseAbs().maxCoeff())) {
    throw RunError("SilmsIntegrator: M + dt/2 G + dt^2/4 K is singular");
  }
  rhs_.resize(n);
  dv_.resize(n);
  reset(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), 0.0);
}

void SilmsIntegrator::reset(const Eigen::VectorXd& xi, const Eigen::VectorXd& xi_dot,
                            double time_s) {
  SilmsState s;
  s.start_time_s = time_s;
  s.xi = xi;
  s.xi_dot = xi_dot;
  set_state(s);
}

void SilmsIntegrator::set_state(const SilmsState& state) {
  const Eigen::Index n = stiffness_.rows();
  if (state.xi.size() != n || state.xi_dot.size() != n ||
      (state.previous_force.size() != 0 && state.previous_force.size() != n) || state.step < 0) {
    throw RunError("SilmsIntegrator: the state does not fit a model of " + std::to_string(n) +
                   " modes");
  }
  state_ = state;
}

void SilmsIntegrator::step(const Eigen::VectorXd& force_now) {
  if (force_now.size() != stiffness_.rows()) {
    throw RunError("SilmsIntegrator: " + std::to_string(force_now.size()) +
                   " generalized forces for " + std::to_string(stiffness_.rows()) + " modes");
  }
  const double dt = time_step_s_;
  Eigen::VectorXd& xi = state_.xi;
  Eigen::VectorXd& v = state_.xi_dot;
  // Q*: second-order extrapolation to t^(n+1/2); first-order (Q^0) at start-up.
  if (state_.previous_force.size() == 0) {
    rhs_ = force_now;
  } else {
    rhs_ = 1.5 * force_now - 0.5 * state_.previous_force;
  }
  rhs_.noalias() -= stiffness_ * xi;
  rhs_.noalias() -= velocity_operator_ * v;
  rhs_ *= dt;
  dv_ = system_.solve(rhs_);
  xi += dt * v + (0.5 * dt) * dv_;
  v += dv_;
  state_.previous_force = force_now;
  ++state_.step;
}

void SilmsIntegrator::advance(const ForceFunction& force, long steps) {
  for (long k = 0; k < steps; ++k) step(force);
}

}  // namespace mtsflow::structure
