#pragma once
// Linear stability of the SILMS scheme (silms.hpp) when the generalized force depends on the state
// and is therefore extrapolated explicitly:
//   Q = -Ke xi - Ge xi_dot   (an aerodynamic stiffness and damping, say).
// One step maps y^n = [xi^n, v^n, xi^(n-1), v^(n-1)] linearly to y^(n+1) = T y^n; the scheme is
// stable for a step when the spectral radius of T is <= 1. The structural part alone (Ke = Ge = 0)
// is A-stable: rho(T) <= 1 for every step. See docs/theory/structure.md for the limits.
#include <Eigen/Dense>

namespace mtsflow::structure {

/// Generalized matrices of the implicit part (M, G, K) and of the explicit force (Ke, Ge).
struct SilmsLinearProblem {
  Eigen::MatrixXd mass, damping, stiffness;
  Eigen::MatrixXd explicit_stiffness, explicit_damping;
};

/// The 4N x 4N one-step matrix T of the steady (post start-up) scheme.
Eigen::MatrixXd silms_step_matrix(const SilmsLinearProblem& problem, double time_step_s);

/// Spectral radius of silms_step_matrix.
double silms_spectral_radius(const SilmsLinearProblem& problem, double time_step_s);

/// The first step at which the scheme stops being stable, rho(T) > 1 + tolerance, searched from
/// max_step_s * 1e-6 upwards (geometric scan by 2 %, then bisection to 1e-10 relative). Returns
/// max_step_s when stable all the way, 0 when unstable already at the smallest step.
double silms_stability_limit_s(const SilmsLinearProblem& problem, double max_step_s,
                               double tolerance = 1e-12);

}  // namespace mtsflow::structure
