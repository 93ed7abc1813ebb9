#include "engine/structure/silms_stability.hpp"

#include <algorithm>

namespace mtsflow::structure {

Eigen::MatrixXd silms_step_matrix(const SilmsLinearProblem& p, double time_step_s) {
  const double dt = time_step_s;
  const Eigen::Index n = p.mass.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> s(p.mass + 0.5 * dt * p.damping +
                                               0.25 * dt * dt * p.stiffness);
  // dv = S^-1 dt [-(K + 3/2 Ke) xi^n - (G + dt/2 K + 3/2 Ge) v^n + 1/2 Ke xi^(n-1)
  //               + 1/2 Ge v^(n-1)]
  const Eigen::MatrixXd dv_xi = s.solve(-dt * (p.stiffness + 1.5 * p.explicit_stiffness));
  const Eigen::MatrixXd dv_v =
      s.solve(-dt * (p.damping + 0.5 * dt * p.stiffness + 1.5 * p.explicit_damping));
  const Eigen::MatrixXd dv_xi_old = s.solve(0.5 * dt * p.explicit_stiffness);
  const Eigen::MatrixXd dv_v_old = s.solve(0.5 * dt * p.explicit_damping);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(4 * n, 4 * n);
  // xi^(n+1) = xi^n + dt v^n + dt/2 dv
  t.block(0, 0, n, n) = identity + 0.5 * dt * dv_xi;
  t.block(0, n, n, n) = dt * identity + 0.5 * dt * dv_v;
  t.block(0, 2 * n, n, n) = 0.5 * dt * dv_xi_old;
  t.block(0, 3 * n, n, n) = 0.5 * dt * dv_v_old;
  // v^(n+1) = v^n + dv
  t.block(n, 0, n, n) = dv_xi;
  t.block(n, n, n, n) = identity + dv_v;
  t.block(n, 2 * n, n, n) = dv_xi_old;
  t.block(n, 3 * n, n, n) = dv_v_old;
  // the history shifts
  t.block(2 * n, 0, n, n) = identity;
  t.block(3 * n, n, n, n) = identity;
  return t;
}

double silms_spectral_radius(const SilmsLinearProblem& problem, double time_step_s) {
  // Similar matrix in the variables (xi, dt v): the same eigenvalues, but entries of comparable
  // size, so that roots on the unit circle come out on it to round-off.
  const Eigen::Index n = problem.mass.rows();
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(4 * n);
  scale.segment(n, n).setConstant(time_step_s);
  scale.segment(3 * n, n).setConstant(time_step_s);
  const Eigen::MatrixXd t = scale.asDiagonal() * silms_step_matrix(problem, time_step_s) *
                            scale.cwiseInverse().asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(t, false);
  return eig.eigenvalues().cwiseAbs().maxCoeff();
}

double silms_stability_limit_s(const SilmsLinearProblem& problem, double max_step_s,
                               double tolerance) {
  const auto unstable = [&](double dt) {
    return silms_spectral_radius(problem, dt) > 1.0 + tolerance;
  };
  double stable_dt = 1e-6 * max_step_s;
  if (unstable(stable_dt)) return 0.0;
  double unstable_dt = stable_dt;
  while (true) {
    unstable_dt = std::min(1.02 * stable_dt, max_step_s);
    if (unstable(unstable_dt)) break;
    if (unstable_dt >= max_step_s) return max_step_s;
    stable_dt = unstable_dt;
  }
  while (unstable_dt - stable_dt > 1e-10 * unstable_dt) {
    const double mid = 0.5 * (stable_dt + unstable_dt);
    (unstable(mid) ? unstable_dt : stable_dt) = mid;
  }
  return stable_dt;
}

}  // namespace mtsflow::structure
