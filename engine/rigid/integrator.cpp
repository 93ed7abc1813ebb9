#include "engine/rigid/integrator.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "engine/core/error.hpp"

namespace mtsflow::rigid {

namespace {

using Jacobian = Eigen::Matrix<double, 13, 13>;

constexpr double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

// max_i |d_i| / (1 + |z_i|)
double scaled_norm(const StateVector& d, const StateVector& z) {
  return (d.array().abs() / (1.0 + z.array().abs())).maxCoeff();
}

}  // namespace

RigidIntegrator::RigidIntegrator(RigidBody body, const RigidState& initial, double start_time_s,
                                 IntegratorOptions options)
    : body_(std::move(body)), state_(initial), time_s_(start_time_s), options_(options) {
  if (!(options_.tolerance > 0.0) || options_.max_iterations < 1) {
    throw InputError("rigid integrator: tolerance must be positive and max_iterations >= 1");
  }
  if (state_.attitude.kind == AttitudeKind::quaternion) {
    const double n = state_.attitude.value.norm();
    if (!(n > 0.0) || !std::isfinite(n)) {
      throw InputError("rigid.attitude: the attitude quaternion must be non-zero and finite");
    }
    state_.attitude.value /= n;
  } else if (!(std::abs(state_.attitude.value(1)) <= options_.euler_pitch_limit_rad)) {
    std::ostringstream s;
    s << "rigid.attitude: initial pitch " << degrees(state_.attitude.value(1))
      << " deg is beyond the Euler-angle limit of " << degrees(options_.euler_pitch_limit_rad)
      << " deg (the Euler kinematics are singular at +-90 deg); use the quaternion attitude";
    throw InputError(s.str());
  }
}

void RigidIntegrator::step(const Loads& loads_now, double time_step_s) {
  Loads midpoint = loads_now;
  if (history_.valid) {
    // Linear extrapolation through (t_{n-1}, L_{n-1}) and (t_n, L_n) to t_n + dt / 2.
    midpoint =
        blend_loads(history_.loads, loads_now, 1.0 + 0.5 * time_step_s / history_.time_step_s);
  }
  advance([&midpoint](const RigidState&) { return midpoint; }, time_step_s);
  history_ = {loads_now, time_step_s, true};
}

void RigidIntegrator::step(const Eigen::Vector3d& force_N, const Eigen::Vector3d& moment_N_m,
                           double time_step_s, Axes axes) {
  Loads l;
  if (axes == Axes::body) {
    l.force_body_N = force_N;
    l.moment_body_N_m = moment_N_m;
  } else {
    l.force_earth_N = force_N;
    l.moment_earth_N_m = moment_N_m;
  }
  step(l, time_step_s);
}

void RigidIntegrator::step_with(const LoadFunction& loads, double time_step_s) {
  const double t_mid = time_s_ + 0.5 * time_step_s;
  advance([&](const RigidState& mid) { return loads(t_mid, mid); }, time_step_s);
  history_.valid = false;
}

// Implicit midpoint rule: z = y_n + (dt / 2) f(z), y_{n+1} = 2 z - y_n, with z found by Newton
// iteration (finite-difference Jacobian, refreshed when the iteration contracts slowly).
void RigidIntegrator::advance(const MidpointLoads& loads, double time_step_s) {
  if (!(time_step_s > 0.0) || !std::isfinite(time_step_s)) {
    std::ostringstream s;
    s << "rigid integrator: time_step_s must be positive and finite, got " << time_step_s;
    throw InputError(s.str());
  }
  const AttitudeKind kind = state_.attitude.kind;
  const StateVector y0 = pack_state(state_);
  const double h = 0.5 * time_step_s;
  const auto residual = [&](const StateVector& z) -> StateVector {
    const RigidState mid = unpack_state(z, kind);
    return z - y0 - h * pack_rates(rigid_rates(body_, mid, loads(mid)));
  };
  const auto factorise = [&](const StateVector& z, const StateVector& gz) {
    Jacobian j;
    for (int c = 0; c < 13; ++c) {
      StateVector zc = z;
      const double dz = 1.5e-8 * (1.0 + std::abs(z(c)));
      zc(c) += dz;
      j.col(c) = (residual(zc) - gz) / dz;
    }
    return Eigen::PartialPivLU<Jacobian>(j);
  };

  StateVector z = y0 - residual(y0);  // explicit half step as the first guess
  StateVector g = residual(z);
  Eigen::PartialPivLU<Jacobian> lu = factorise(z, g);
  double previous = std::numeric_limits<double>::infinity();
  bool converged = false;
  int it = 0;
  while (it < options_.max_iterations) {
    ++it;
    const StateVector d = -lu.solve(g);
    z += d;
    const double size = scaled_norm(d, z);
    if (!std::isfinite(size)) break;
    // Converged, or stagnating at round-off just above the tolerance.
    if (size <= options_.tolerance || (size >= previous && size <= 100.0 * options_.tolerance)) {
      converged = true;
      break;
    }
    g = residual(z);
    if (size > 0.25 * previous) lu = factorise(z, g);
    previous = size;
  }
  last_iterations_ = it;
  if (!converged) {
    std::ostringstream s;
    s << "rigid integrator: the implicit midpoint iteration did not converge in " << it
      << " iterations at t = " << time_s_ << " s with time step " << time_step_s
      << " s; reduce the time step";
    throw RunError(s.str());
  }

  StateVector y1 = 2.0 * z - y0;
  if (kind == AttitudeKind::quaternion) {
    y1.segment<4>(9).normalize();
  } else if (!(std::abs(y1(10)) <= options_.euler_pitch_limit_rad)) {
    std::ostringstream s;
    s << "rigid integrator: pitch angle theta reached " << degrees(y1(10))
      << " deg at t = " << time_s_ + time_step_s << " s, beyond the Euler-angle limit of "
      << degrees(options_.euler_pitch_limit_rad)
      << " deg (gimbal lock: the Euler kinematics divide by cos theta); use the quaternion "
      << "attitude for this motion. The state at t = " << time_s_ << " s is kept";
    throw RunError(s.str());
  }
  state_ = unpack_state(y1, kind);
  time_s_ += time_step_s;
}

}  // namespace mtsflow::rigid
