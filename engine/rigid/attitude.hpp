#pragma once
// Attitude of the body axes (x forward, y right, z down) relative to the earth axes
// (north, east, down), and its kinematics (paper Eq. 9). Two representations:
//  - Euler angles (phi, theta, psi) = (roll, pitch, yaw), rotation order 3-2-1: the earth axes
//    are turned by psi about z, then theta about the new y, then phi about the new x;
//  - the unit quaternion q = (w, x, y, z) (Hamilton product) with v_earth = q v_body q*,
//    q = q_z(psi) q_y(theta) q_x(phi), free of the Euler singularity at theta = +-90 deg.
#include <Eigen/Dense>

namespace mtsflow::rigid {

enum class AttitudeKind { euler, quaternion };

/// The attitude as stored in a state: Euler angles in value(0..2) (value(3) = 0) or the
/// quaternion (w, x, y, z) in value(0..3).
struct Attitude {
  AttitudeKind kind = AttitudeKind::quaternion;
  Eigen::Vector4d value{1.0, 0.0, 0.0, 0.0};
};

/// An attitude of the given kind from roll, pitch and yaw angles (rad).
Attitude make_attitude(AttitudeKind kind, double roll_rad, double pitch_rad, double yaw_rad);
/// The same orientation in the other representation (quaternion -> Euler picks |theta| <= 90 deg).
Attitude convert_attitude(const Attitude& a, AttitudeKind kind);

/// Rotation matrix body -> earth of Eq. 9 (first three rows), v_earth = R v_body.
Eigen::Matrix3d rotation_from_euler(const Eigen::Vector3d& euler_rad);
/// Rotation matrix body -> earth of a quaternion (w, x, y, z); q need not be of unit length.
Eigen::Matrix3d rotation_from_quaternion(const Eigen::Vector4d& q);
/// Rotation matrix body -> earth of either representation.
Eigen::Matrix3d body_to_earth(const Attitude& a);

Eigen::Vector4d quaternion_from_euler(const Eigen::Vector3d& euler_rad);
/// Euler angles (phi, theta, psi) of a quaternion, theta in [-90, 90] deg, phi and psi in
/// (-180, 180] deg; at theta = +-90 deg phi and psi are not unique (psi = 0 is returned).
Eigen::Vector3d euler_from_quaternion(const Eigen::Vector4d& q);
/// Euler angles of either representation.
Eigen::Vector3d euler_angles_rad(const Attitude& a);

/// Euler-angle rates of Eq. 9 (last three rows) for body angular velocity (p, q, r); singular
/// (division by cos theta) at theta = +-90 deg.
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler_rad,
                            const Eigen::Vector3d& angular_velocity_rad_per_s);
/// Quaternion rate dq/dt = q (0, omega) / 2 for body angular velocity omega.
Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q,
                                const Eigen::Vector3d& angular_velocity_rad_per_s);
/// Hamilton product a b of quaternions (w, x, y, z).
Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b);

}  // namespace mtsflow::rigid
