#pragma once
// The CFD frame against the flight-mechanics earth frame (docs/theory/rigid-body.md).
//   CFD frame:   x aft (streamwise, with the free stream), y along the right wing, z up;
//   earth frame: x forward (flight direction, "north"), y right ("east"), z down.
// Both are right-handed; one turns into the other by 180 deg about y:
//   x_earth = -x_cfd,  y_earth = y_cfd,  z_earth = -z_cfd   (T = diag(-1, 1, -1), T = T^-1).
// Forces and moments (a proper rotation keeps axial vectors as they are) transform with T too.
#include <Eigen/Dense>

#include "engine/core/vec3.hpp"

namespace mtsflow::rigid {

/// T = diag(-1, 1, -1): v_earth = T v_cfd and v_cfd = T v_earth.
inline Eigen::Matrix3d cfd_to_earth_rotation() {
  return Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
}

/// A vector (velocity, force, moment) from CFD axes to earth axes, and back.
inline Eigen::Vector3d cfd_to_earth(const Eigen::Vector3d& v_cfd) {
  return {-v_cfd.x(), v_cfd.y(), -v_cfd.z()};
}
inline Eigen::Vector3d earth_to_cfd(const Eigen::Vector3d& v_earth) {
  return {-v_earth.x(), v_earth.y(), -v_earth.z()};
}

/// A point: earth origin at origin_cfd (e.g. the store's centre of mass at release).
inline Eigen::Vector3d cfd_point_to_earth(const Eigen::Vector3d& x_cfd,
                                          const Eigen::Vector3d& origin_cfd) {
  return cfd_to_earth(x_cfd - origin_cfd);
}
inline Eigen::Vector3d earth_point_to_cfd(const Eigen::Vector3d& x_earth,
                                          const Eigen::Vector3d& origin_cfd) {
  return origin_cfd + earth_to_cfd(x_earth);
}

/// Body -> CFD rotation for a body -> earth rotation: R_cfd = T R_earth.
inline Eigen::Matrix3d body_to_cfd(const Eigen::Matrix3d& body_to_earth_rotation) {
  return cfd_to_earth_rotation() * body_to_earth_rotation;
}

inline Eigen::Vector3d to_eigen(const Vec3& v) {
  return {v.x, v.y, v.z};
}
inline Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace mtsflow::rigid
