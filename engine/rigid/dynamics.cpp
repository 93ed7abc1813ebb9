#include "engine/rigid/dynamics.hpp"

namespace mtsflow::rigid {

RigidBody make_rigid_body(const MassProperties& m, const Eigen::Vector3d& gravity_earth_m_per_s2,
                          std::string_view mass_key, std::string_view inertia_key) {
  validate_mass_properties(m, mass_key, inertia_key);
  RigidBody b;
  b.mass = m;
  b.inertia_kg_m2 = inertia_tensor(m);
  b.inverse_inertia = b.inertia_kg_m2.inverse();
  b.gravity_earth_m_per_s2 = gravity_earth_m_per_s2;
  return b;
}

Eigen::Vector3d translational_acceleration(double mass_kg, const Eigen::Vector3d& v,
                                           const Eigen::Vector3d& w, const Eigen::Vector3d& f) {
  return f / mass_kg - w.cross(v);
}

Eigen::Vector3d angular_acceleration(const Eigen::Matrix3d& inertia,
                                     const Eigen::Matrix3d& inverse_inertia,
                                     const Eigen::Vector3d& w, const Eigen::Vector3d& moment) {
  return inverse_inertia * (moment - w.cross(inertia * w));
}

namespace {

// r: body -> earth rotation of the state's attitude.
BodyLoads body_loads(const RigidBody& body, const Eigen::Matrix3d& r, const Loads& loads) {
  const Eigen::Vector3d f_earth =
      loads.force_earth_N + body.mass.mass_kg * body.gravity_earth_m_per_s2;
  return {loads.force_body_N + r.transpose() * f_earth,
          loads.moment_body_N_m + r.transpose() * loads.moment_earth_N_m};
}

}  // namespace

BodyLoads total_body_loads(const RigidBody& body, const RigidState& s, const Loads& loads) {
  return body_loads(body, body_to_earth(s.attitude), loads);
}

RigidRates rigid_rates(const RigidBody& body, const RigidState& s, const Loads& loads) {
  const Eigen::Matrix3d rotation = body_to_earth(s.attitude);
  const BodyLoads total = body_loads(body, rotation, loads);
  const Eigen::Vector3d& w = s.angular_velocity_rad_per_s;
  RigidRates r;
  r.position_rate_m_per_s = rotation * s.velocity_m_per_s;
  r.velocity_rate_m_per_s2 =
      translational_acceleration(body.mass.mass_kg, s.velocity_m_per_s, w, total.force_N);
  r.angular_acceleration_rad_per_s2 =
      angular_acceleration(body.inertia_kg_m2, body.inverse_inertia, w, total.moment_N_m);
  if (s.attitude.kind == AttitudeKind::euler) {
    const Eigen::Vector3d e = euler_rates(s.attitude.value.head<3>(), w);
    r.attitude_rate << e, 0.0;
  } else {
    r.attitude_rate = quaternion_rate(s.attitude.value, w);
  }
  return r;
}

StateVector rigid_derivative(const RigidBody& body, AttitudeKind kind, const StateVector& y,
                             const Loads& loads) {
  return pack_rates(rigid_rates(body, unpack_state(y, kind), loads));
}

}  // namespace mtsflow::rigid
