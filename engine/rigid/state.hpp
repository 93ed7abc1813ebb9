#pragma once
// The 6-DOF state of a rigid body and the loads that act on it.
#include <Eigen/Dense>

#include "engine/rigid/attitude.hpp"

namespace mtsflow::rigid {

struct RigidState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();        ///< centre of mass, earth axes
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();  ///< (u, v, w), body axes
  Eigen::Vector3d angular_velocity_rad_per_s = Eigen::Vector3d::Zero();  ///< (p, q, r), body
  Attitude attitude;                                                     ///< body -> earth
};

/// Time derivative of a RigidState.
struct RigidRates {
  Eigen::Vector3d position_rate_m_per_s;            ///< earth-axis velocity (Eq. 9, first rows)
  Eigen::Vector3d velocity_rate_m_per_s2;           ///< (du, dv, dw)/dt (Eq. 8, first rows)
  Eigen::Vector3d angular_acceleration_rad_per_s2;  ///< (dp, dq, dr)/dt (Eq. 8, last rows)
  Eigen::Vector4d attitude_rate;  ///< Euler-angle rates (Eq. 9) or quaternion rate, per s
};

/// The axes a force or moment is given in.
enum class Axes { body, earth };

/// External loads other than gravity. Forces act at the centre of mass; moments are about it.
/// The body-axis and earth-axis parts add up; either may be left zero.
struct Loads {
  Eigen::Vector3d force_body_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_earth_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_earth_N_m = Eigen::Vector3d::Zero();
};

/// a + s (b - a): linear interpolation (0 <= s <= 1) or extrapolation (s > 1) of loads.
Loads blend_loads(const Loads& a, const Loads& b, double s);

/// The state as one vector: position (0-2), velocity (3-5), angular velocity (6-8),
/// attitude value (9-12; Euler angles use 9-11 and leave 12 zero).
using StateVector = Eigen::Matrix<double, 13, 1>;

StateVector pack_state(const RigidState& s);
RigidState unpack_state(const StateVector& y, AttitudeKind kind);
StateVector pack_rates(const RigidRates& r);

}  // namespace mtsflow::rigid
