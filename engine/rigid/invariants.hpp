#pragma once
// Energy and momentum of a rigid body: the quantities that torque-free or force-free motion
// conserves, used to check the integrator.
#include <Eigen/Dense>

#include "engine/rigid/dynamics.hpp"

namespace mtsflow::rigid {

/// Translational kinetic energy m |V|^2 / 2, J.
double translational_kinetic_energy_J(const RigidBody& body, const RigidState& s);
/// Rotational kinetic energy omega . (I omega) / 2, J.
double rotational_kinetic_energy_J(const RigidBody& body, const RigidState& s);
/// Total kinetic energy, J.
double kinetic_energy_J(const RigidBody& body, const RigidState& s);
/// Potential energy in the body's uniform gravity field, -m g . x_earth, J.
double potential_energy_J(const RigidBody& body, const RigidState& s);

/// Angular momentum about the centre of mass h = I omega in body axes, kg m^2/s.
Eigen::Vector3d angular_momentum_body(const RigidBody& body, const RigidState& s);
/// The same in earth axes, R h (constant in torque-free motion).
Eigen::Vector3d angular_momentum_earth(const RigidBody& body, const RigidState& s);
/// Linear momentum m R V in earth axes, kg m/s.
Eigen::Vector3d linear_momentum_earth(const RigidBody& body, const RigidState& s);

}  // namespace mtsflow::rigid
