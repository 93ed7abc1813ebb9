#include "engine/rigid/state.hpp"

namespace mtsflow::rigid {

Loads blend_loads(const Loads& a, const Loads& b, double s) {
  Loads r;
  r.force_body_N = a.force_body_N + s * (b.force_body_N - a.force_body_N);
  r.moment_body_N_m = a.moment_body_N_m + s * (b.moment_body_N_m - a.moment_body_N_m);
  r.force_earth_N = a.force_earth_N + s * (b.force_earth_N - a.force_earth_N);
  r.moment_earth_N_m = a.moment_earth_N_m + s * (b.moment_earth_N_m - a.moment_earth_N_m);
  return r;
}

StateVector pack_state(const RigidState& s) {
  StateVector y;
  y << s.position_m, s.velocity_m_per_s, s.angular_velocity_rad_per_s, s.attitude.value;
  if (s.attitude.kind == AttitudeKind::euler) y(12) = 0.0;
  return y;
}

RigidState unpack_state(const StateVector& y, AttitudeKind kind) {
  RigidState s;
  s.position_m = y.segment<3>(0);
  s.velocity_m_per_s = y.segment<3>(3);
  s.angular_velocity_rad_per_s = y.segment<3>(6);
  s.attitude.kind = kind;
  s.attitude.value = y.segment<4>(9);
  if (kind == AttitudeKind::euler) s.attitude.value(3) = 0.0;
  return s;
}

StateVector pack_rates(const RigidRates& r) {
  StateVector y;
  y << r.position_rate_m_per_s, r.velocity_rate_m_per_s2, r.angular_acceleration_rad_per_s2,
      r.attitude_rate;
  return y;
}

}  // namespace mtsflow::rigid
