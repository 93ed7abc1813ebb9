#pragma once
// Pressure loads per body (docs/theory/coupling.md). CFD axes: x aft, y right wing, z up
// (engine/rigid/frames.hpp). On each wall vertex i of a marker, with its outward (out of the
// fluid, into the body) area share S_b,i of the median dual,
//   f_i = (p_i - p_inf) S_b,i                       (the force of the fluid on the body),
//   F = sum_i f_i,   M = sum_i (x_i - x_ref) x f_i  (about the body's reference point),
// the terms and the order of flow::pressure_loads, so that the sums agree bit for bit. A body is a
// group of wall markers; its loads are summed marker by marker in the order listed, then turned
// into body axes by a CFD -> body rotation (the store's: cfd_to_body below).
#include <Eigen/Dense>
#include <span>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/flow/gas.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/rigid/state.hpp"

namespace mtsflow::coupling {

/// f_i = (p_i - p_inf) S_b,i for each vertex of the marker, in the marker's (ascending) order;
/// p_i = w[vertex][4] (primitive states).
std::vector<Vec3> nodal_pressure_forces(const mesh::BoundaryMetrics& marker,
                                        std::span<const flow::State5> w, double p_inf);

struct BodyLoads {
  Vec3 force_cfd_n, moment_cfd_n_m;    ///< CFD axes; the moment about the reference point
  Vec3 force_body_n, moment_body_n_m;  ///< the same in body axes
};

/// The loads in both frames from CFD-axis totals: body = cfd_to_body * cfd.
BodyLoads in_both_frames(const Vec3& force_cfd_n, const Vec3& moment_cfd_n_m,
                         const Eigen::Matrix3d& cfd_to_body);

/// F = sum f_k, M = sum (x_(v_k) - x_ref) x f_k over k in ascending order (serial), one force per
/// vertex id vertices[k]; RunError when the counts differ.
BodyLoads body_loads(std::span<const Vec3> points, std::span<const mesh::Index> vertices,
                     std::span<const Vec3> nodal_forces, const Vec3& reference_point_m,
                     const Eigen::Matrix3d& cfd_to_body);

/// M_ref2 = M_ref1 + (r1 - r2) x F: a moment about r1 taken about r2.
Vec3 transfer_moment(const Vec3& moment_n_m, const Vec3& force_n, const Vec3& from_m,
                     const Vec3& to_m);

/// A body: the wall markers it is made of and the point its moments are taken about (for the
/// 6-DOF store: its centre of mass, in CFD axes).
struct Body {
  std::string name;
  std::vector<std::string> markers;
  Vec3 reference_point_m;
};

/// The pressure loads of a body: body_loads of each of its markers (found by name in
/// `boundary`, the median dual's markers) added in the order listed, then turned into body axes.
/// InputError naming the body for an unknown or repeated marker or a body without markers.
BodyLoads body_pressure_loads(const Body& body, std::span<const mesh::BoundaryMetrics> boundary,
                              std::span<const Vec3> points, std::span<const flow::State5> w,
                              double p_inf, const Eigen::Matrix3d& cfd_to_body);

/// The CFD -> body rotation of a rigid body's state: R^T T, with R the body -> earth rotation of
/// its attitude and T = diag(-1, 1, -1) the CFD <-> earth axes (the inverse of
/// rigid::body_to_cfd(rigid::body_to_earth(attitude))). Body axes: x forward, y right, z down.
Eigen::Matrix3d cfd_to_body(const rigid::RigidState& state);

}  // namespace mtsflow::coupling
