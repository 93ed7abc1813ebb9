#pragma once
// A linear aerodynamic model in rational-function form with one lag state per mode (Roger's
// approximation with a single lag term), the stand-in for CFD samples until the flow solver
// provides them, and the known system the ROM is verified against:
//   x_l' = -diag(beta) x_l + xi,   f_a = q (A_0 xi + A_1 x_l) + f_a0,
// beta = lag rates [1/s], A_0 = steady gain and A_1 = lag gain per unit dynamic pressure.
// Sampled at ts under zero-order hold of xi it is exactly an ARX model of orders na = 1, nb = 2.
#include <Eigen/Dense>

#include "engine/rom/arx_state_space.hpp"

namespace mtsflow::rom {

struct LagModel {
  Eigen::VectorXd lag_rates_per_s;  ///< beta, > 0, one per mode
  Eigen::MatrixXd steady_gain;      ///< A_0, modes x modes, per Pa
  Eigen::MatrixXd lag_gain;         ///< A_1, modes x modes, per Pa
  Eigen::VectorXd static_force;     ///< f_a0 (zero when empty)
};

/// The continuous state space of the model at dynamic pressure q. InputError for mismatched
/// sizes or non-positive lag rates.
RomStateSpace lag_model_state_space(const LagModel& model, double dynamic_pressure_pa);

/// Forces f_a(k) of the model at q for inputs xi(k) (zero-order hold, from rest).
Eigen::MatrixXd lag_model_response(const LagModel& model, double dynamic_pressure_pa,
                                   const Eigen::MatrixXd& xi, double time_step_s);

}  // namespace mtsflow::rom
