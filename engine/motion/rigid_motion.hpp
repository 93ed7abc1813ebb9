#pragma once
// Prescribed rigid motion of a component grid: the centre moves at constant velocity and the grid
// turns at constant angular velocity about it,
//   x(t) = c0 + v t + R(w t) (x0 - c0),
// with R(phi) the rotation by |phi| about phi / |phi| (Rodrigues' formula).
#include <span>

#include "engine/core/vec3.hpp"
#include "engine/mesh/domain.hpp"

namespace mtsflow::motion {

/// Rotation of vector r by the rotation vector phi (angle |phi| about phi / |phi|).
Vec3 rotate(const Vec3& phi, const Vec3& r);

/// Position at time t of the point that was at x0 at t = 0.
Vec3 rigid_position(const mesh::RigidMotion& m, const Vec3& x0, double time_s);

/// Moves every point from its position at t = 0 (x0) to its position at time t (x).
void apply_rigid_motion(const mesh::RigidMotion& m, std::span<const Vec3> x0, double time_s,
                        std::span<Vec3> x);

}  // namespace mtsflow::motion
