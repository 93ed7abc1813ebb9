#include "engine/rom/lag_model.hpp"

#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

RomStateSpace lag_model_state_space(const LagModel& model, double dynamic_pressure_pa) {
  const Eigen::Index n = model.lag_rates_per_s.size();
  const auto sized = [n](const Eigen::MatrixXd& m) { return m.rows() == n && m.cols() == n; };
  if (n == 0 || !sized(model.steady_gain) || !sized(model.lag_gain)) {
    throw InputError("lag model: expected " + std::to_string(n) +
                     " x n steady and lag gains for n = " + std::to_string(n) +
                     " lag rates, found " + std::to_string(model.steady_gain.rows()) + " x " +
                     std::to_string(model.steady_gain.cols()) + " and " +
                     std::to_string(model.lag_gain.rows()) + " x " +
                     std::to_string(model.lag_gain.cols()));
  }
  if (model.static_force.size() != 0 && model.static_force.size() != n) {
    throw InputError("lag model: expected " + std::to_string(n) + " static forces, found " +
                     std::to_string(model.static_force.size()));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(model.lag_rates_per_s(i) > 0.0)) {
      throw InputError("lag model: lag rate " + std::to_string(i + 1) +
                       " must be positive, found " + std::to_string(model.lag_rates_per_s(i)));
    }
  }
  RomStateSpace c;
  c.continuous = true;
  c.a = -Eigen::MatrixXd(model.lag_rates_per_s.asDiagonal());
  c.b = Eigen::MatrixXd::Identity(n, n);
  c.c = dynamic_pressure_pa * model.lag_gain;
  c.d = dynamic_pressure_pa * model.steady_gain;
  c.f_a0 = model.static_force.size() ? model.static_force : Eigen::VectorXd::Zero(n);
  return c;
}

Eigen::MatrixXd lag_model_response(const LagModel& model, double dynamic_pressure_pa,
                                   const Eigen::MatrixXd& xi, double time_step_s) {
  const RomStateSpace c = lag_model_state_space(model, dynamic_pressure_pa);
  return simulate_state_space(discrete_from_continuous(c, time_step_s), xi);
}

}  // namespace mtsflow::rom
