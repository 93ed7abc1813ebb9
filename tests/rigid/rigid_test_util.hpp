#pragma once
// Exact solutions and error measures shared by the rigid-body tests.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/rigid/attitude.hpp"
#include "engine/rigid/integrator.hpp"

namespace mtsflow::rigid::test {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return k;
}

/// exp([phi]x): rotation by |phi| about phi / |phi| (Rodrigues).
inline Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  if (a == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k = skew(phi / a);
  return Eigen::Matrix3d::Identity() + std::sin(a) * k + (1.0 - std::cos(a)) * k * k;
}

/// The exact state of a test problem at a time.
struct ExactState {
  Eigen::Vector3d position_m;
  Eigen::Vector3d velocity_body_m_per_s;
  Eigen::Vector3d angular_velocity_rad_per_s;
  Eigen::Matrix3d body_to_earth;
};

/// Error of a computed state against the exact one: the largest of the position, body velocity,
/// angular velocity and attitude (Frobenius norm of the rotation difference) errors.
inline double state_error(const RigidState& s, const ExactState& e) {
  const double ep = (s.position_m - e.position_m).norm();
  const double ev = (s.velocity_m_per_s - e.velocity_body_m_per_s).norm();
  const double ew = (s.angular_velocity_rad_per_s - e.angular_velocity_rad_per_s).norm();
  const double er = (body_to_earth(s.attitude) - e.body_to_earth).norm();
  return std::max({ep, ev, ew, er});
}

inline double attitude_error(const RigidState& s, const Eigen::Matrix3d& exact) {
  return (body_to_earth(s.attitude) - exact).norm();
}

/// log2(e_k / e_{k+1}) for errors on step sizes halved each time.
inline std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> p;
  for (std::size_t k = 0; k + 1 < errors.size(); ++k)
    p.push_back(std::log2(errors[k] / errors[k + 1]));
  return p;
}

/// Prints errors and orders so that test logs carry the measured figures.
inline void report(const std::string& what, const std::vector<int>& steps,
                   const std::vector<double>& errors) {
  const std::vector<double> p = observed_orders(errors);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    std::printf("[ measure  ] %s: N = %4d  error = %.3e", what.c_str(), steps[k], errors[k]);
    if (k > 0) std::printf("  order = %.3f", p[k - 1]);
    std::printf("\n");
  }
}

}  // namespace mtsflow::rigid::test
