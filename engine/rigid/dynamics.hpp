#pragma once
// Rigid-body dynamics in body axes (paper Eq. 7-8) in the general vector form
//   m (dV/dt + omega x V) = F,      I domega/dt + omega x (I omega) = M,
// with the full inertia tensor I, and the right-hand side of the whole 6-DOF system.
#include <Eigen/Dense>
#include <string_view>

#include "engine/rigid/mass_properties.hpp"
#include "engine/rigid/state.hpp"

namespace mtsflow::rigid {

/// Standard gravity, m/s^2.
inline constexpr double standard_gravity_m_per_s2 = 9.80665;

/// A validated body: mass properties, the tensor and its inverse, and gravity in earth axes
/// (north-east-down, so the default (0, 0, g) points down).
struct RigidBody {
  MassProperties mass;
  Eigen::Matrix3d inertia_kg_m2;
  Eigen::Matrix3d inverse_inertia;
  Eigen::Vector3d gravity_earth_m_per_s2;
};

/// Validates the mass properties (InputError naming mass_key or inertia_key) and builds a body.
RigidBody make_rigid_body(
    const MassProperties& m,
    const Eigen::Vector3d& gravity_earth_m_per_s2 = {0.0, 0.0, standard_gravity_m_per_s2},
    std::string_view mass_key = "rigid.mass_kg",
    std::string_view inertia_key = "rigid.inertia_kg_m2");

/// dV/dt = F / m - omega x V (Eq. 8, first three rows), body axes.
Eigen::Vector3d translational_acceleration(double mass_kg, const Eigen::Vector3d& velocity_m_per_s,
                                           const Eigen::Vector3d& angular_velocity_rad_per_s,
                                           const Eigen::Vector3d& force_body_N);

/// domega/dt = I^-1 (M - omega x (I omega)) (Eq. 8, last three rows), body axes.
Eigen::Vector3d angular_acceleration(const Eigen::Matrix3d& inertia_kg_m2,
                                     const Eigen::Matrix3d& inverse_inertia,
                                     const Eigen::Vector3d& angular_velocity_rad_per_s,
                                     const Eigen::Vector3d& moment_body_N_m);

/// Total force and moment in body axes: body parts, earth parts turned into body axes, and
/// gravity m g (earth axes) turned into body axes, all with the state's attitude.
struct BodyLoads {
  Eigen::Vector3d force_N;
  Eigen::Vector3d moment_N_m;
};
BodyLoads total_body_loads(const RigidBody& body, const RigidState& s, const Loads& loads);

/// The pure right-hand side of the 6-DOF system (Eq. 8 and 9, or the quaternion kinematics).
/// A quaternion attitude need not be of unit length: rotations use q / |q| and the rate is
/// q (0, omega) / 2, which keeps |q| constant.
RigidRates rigid_rates(const RigidBody& body, const RigidState& s, const Loads& loads);

/// The same on packed vectors.
StateVector rigid_derivative(const RigidBody& body, AttitudeKind kind, const StateVector& y,
                             const Loads& loads);

}  // namespace mtsflow::rigid
