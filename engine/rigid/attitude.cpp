#include "engine/rigid/attitude.hpp"

#include <algorithm>
#include <cmath>

namespace mtsflow::rigid {

Attitude make_attitude(AttitudeKind kind, double roll_rad, double pitch_rad, double yaw_rad) {
  const Eigen::Vector3d e(roll_rad, pitch_rad, yaw_rad);
  if (kind == AttitudeKind::euler) return {kind, Eigen::Vector4d(e(0), e(1), e(2), 0.0)};
  return {kind, quaternion_from_euler(e)};
}

Attitude convert_attitude(const Attitude& a, AttitudeKind kind) {
  if (a.kind == kind) return a;
  const Eigen::Vector3d e = euler_angles_rad(a);
  return make_attitude(kind, e(0), e(1), e(2));
}

Eigen::Matrix3d rotation_from_euler(const Eigen::Vector3d& e) {
  const double sf = std::sin(e(0)), cf = std::cos(e(0));
  const double st = std::sin(e(1)), ct = std::cos(e(1));
  const double sp = std::sin(e(2)), cp = std::cos(e(2));
  Eigen::Matrix3d r;
  r << ct * cp, -sp * cf + sf * st * cp, sp * sf + cf * st * cp,  //
      ct * sp, cp * cf + sf * st * sp, -cp * sf + cf * st * sp,   //
      -st, ct * sf, ct * cf;
  return r;
}

Eigen::Matrix3d rotation_from_quaternion(const Eigen::Vector4d& q_in) {
  const Eigen::Vector4d q = q_in / q_in.norm();
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Eigen::Matrix3d r;
  r << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),   //
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
  return r;
}

Eigen::Matrix3d body_to_earth(const Attitude& a) {
  if (a.kind == AttitudeKind::euler) return rotation_from_euler(a.value.head<3>());
  return rotation_from_quaternion(a.value);
}

Eigen::Vector4d quaternion_from_euler(const Eigen::Vector3d& e) {
  const double sf = std::sin(0.5 * e(0)), cf = std::cos(0.5 * e(0));
  const double st = std::sin(0.5 * e(1)), ct = std::cos(0.5 * e(1));
  const double sp = std::sin(0.5 * e(2)), cp = std::cos(0.5 * e(2));
  // q_z(psi) q_y(theta) q_x(phi)
  return {cp * ct * cf + sp * st * sf, cp * ct * sf - sp * st * cf, cp * st * cf + sp * ct * sf,
          sp * ct * cf - cp * st * sf};
}

Eigen::Vector3d euler_from_quaternion(const Eigen::Vector4d& q) {
  const Eigen::Matrix3d r = rotation_from_quaternion(q);
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  const double theta = std::asin(s);
  if (std::abs(s) >= 1.0 - 1e-15) {
    // Gimbal lock: only phi - psi (theta = +90 deg) or phi + psi (theta = -90 deg) is defined.
    return {std::atan2(-r(1, 2), r(1, 1)), theta, 0.0};
  }
  return {std::atan2(r(2, 1), r(2, 2)), theta, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Vector3d euler_angles_rad(const Attitude& a) {
  if (a.kind == AttitudeKind::euler) return a.value.head<3>();
  return euler_from_quaternion(a.value);
}

Eigen::Vector3d euler_rates(const Eigen::Vector3d& e, const Eigen::Vector3d& w) {
  const double sf = std::sin(e(0)), cf = std::cos(e(0));
  const double ct = std::cos(e(1)), tt = std::tan(e(1));
  return {w(0) + sf * tt * w(1) + cf * tt * w(2), cf * w(1) - sf * w(2),
          (sf * w(1) + cf * w(2)) / ct};
}

Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return {a(0) * b(0) - a(1) * b(1) - a(2) * b(2) - a(3) * b(3),
          a(0) * b(1) + a(1) * b(0) + a(2) * b(3) - a(3) * b(2),
          a(0) * b(2) - a(1) * b(3) + a(2) * b(0) + a(3) * b(1),
          a(0) * b(3) + a(1) * b(2) - a(2) * b(1) + a(3) * b(0)};
}

Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  return 0.5 * quaternion_product(q, Eigen::Vector4d(0.0, w(0), w(1), w(2)));
}

}  // namespace mtsflow::rigid
