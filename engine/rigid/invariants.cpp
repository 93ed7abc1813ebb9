#include "engine/rigid/invariants.hpp"

namespace mtsflow::rigid {

double translational_kinetic_energy_J(const RigidBody& body, const RigidState& s) {
  return 0.5 * body.mass.mass_kg * s.velocity_m_per_s.squaredNorm();
}

double rotational_kinetic_energy_J(const RigidBody& body, const RigidState& s) {
  const Eigen::Vector3d& w = s.angular_velocity_rad_per_s;
  return 0.5 * w.dot(body.inertia_kg_m2 * w);
}

double kinetic_energy_J(const RigidBody& body, const RigidState& s) {
  return translational_kinetic_energy_J(body, s) + rotational_kinetic_energy_J(body, s);
}

double potential_energy_J(const RigidBody& body, const RigidState& s) {
  return -body.mass.mass_kg * body.gravity_earth_m_per_s2.dot(s.position_m);
}

Eigen::Vector3d angular_momentum_body(const RigidBody& body, const RigidState& s) {
  return body.inertia_kg_m2 * s.angular_velocity_rad_per_s;
}

Eigen::Vector3d angular_momentum_earth(const RigidBody& body, const RigidState& s) {
  return body_to_earth(s.attitude) * angular_momentum_body(body, s);
}

Eigen::Vector3d linear_momentum_earth(const RigidBody& body, const RigidState& s) {
  return body.mass.mass_kg * (body_to_earth(s.attitude) * s.velocity_m_per_s);
}

}  // namespace mtsflow::rigid
