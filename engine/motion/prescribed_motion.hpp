#pragma once
// The prescribed motion of a component grid, whatever its kind: constant rigid motion
// (rigid_motion.hpp) or harmonic pitching, theta(t) = theta_a sin(2 pi f t) about a fixed axis
// through a centre c:
//   x(t) = c + R(theta(t) e) (x0 - c),   w(t) = theta_a 2 pi f cos(2 pi f t) e,   v(x) = w x (x -
//   c).
// Both are rigid, so the ALE face speeds follow from rigid_face_speeds (ale_face_speed.hpp).
// A deforming grid (kind deform: the box deformation of deformation.hpp) is not rigid: its face
// speeds come from the swept volumes of each step (deforming_face_speeds).
#include <span>
#include <string_view>

#include "engine/mesh/domain.hpp"
#include "engine/motion/ale_face_speed.hpp"
#include "engine/motion/deformation.hpp"

namespace mtsflow::motion {

/// True for every kind but fixed.
bool moves(const mesh::ComponentGrid& grid);
/// True for kind deform: the grid's cells change shape (not a rigid motion).
bool deforms(const mesh::ComponentGrid& grid);

/// The box deformation of a DeformMotion (omega = 2 pi f).
BoxDeformation box_deformation(const mesh::DeformMotion& d);

/// Checks that a deformation keeps cells from folding: InputError "<key>: expected a deformation
/// that keeps cells from folding (...), found a bound of B for a = A m" unless the bound of its
/// displacement gradient, BoxDeformation::max_displacement_gradient, is below 1. `key` names the
/// amplitude (a case file and key, say).
void check_deformation(const mesh::DeformMotion& d, std::string_view key);

/// Moves every point from its position at t = 0 (x0) to its position at time t (x).
void move_grid(const mesh::ComponentGrid& grid, std::span<const Vec3> x0, double time_s,
               std::span<Vec3> x);

/// The grid's rigid velocity field at time t (zero for a fixed grid); std::logic_error for a
/// deforming grid, which has no rigid velocity field (use point_velocities).
RigidVelocity grid_velocity(const mesh::ComponentGrid& grid, double time_s);

/// The velocity at time t of every point that was at x0 at t = 0, for any kind.
void point_velocities(const mesh::ComponentGrid& grid, std::span<const Vec3> x0, double time_s,
                      std::span<Vec3> v);

/// The pitch angle theta(t) of a pitching grid, rad.
double pitch_angle(const mesh::PitchMotion& p, double time_s);

}  // namespace mtsflow::motion
