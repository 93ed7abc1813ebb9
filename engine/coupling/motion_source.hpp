#pragma once
// Where a moving grid's points are at a time: its motion source. Three kinds drive the grids of a
// run: the case's prescribed motion (rigid, pitch, box deformation), the rigid-body motion of a
// 6-DOF state (a store's near-body grid), and the modal deformation of an elastic structure
// (modal_motion.hpp). A rigid source also gives the velocity field of the motion, from which the
// ALE face speeds follow exactly; a deforming one does not, and its face speeds come from the
// volumes the dual faces sweep (engine/motion/ale_face_speed.hpp).
#include <array>
#include <functional>
#include <memory>
#include <span>

#include "engine/core/vec3.hpp"
#include "engine/mesh/domain.hpp"
#include "engine/motion/ale_face_speed.hpp"

namespace mtsflow::coupling {

class MotionSource {
 public:
  virtual ~MotionSource() = default;
  /// True when the grid moves as a rigid body (its shape, wall distance and cell quality kept).
  virtual bool rigid() const = 0;
  /// The points at time t from their positions x0 at t = 0.
  virtual void place(double time_s, std::span<const Vec3> x0, std::span<Vec3> x) const = 0;
  /// Rigid sources: the velocity field of the motion at t (std::logic_error for a deforming one).
  virtual motion::RigidVelocity velocity(double time_s) const = 0;
};

/// The case's prescribed motion of a component grid (rigid, pitch, deform); nullptr when it is
/// fixed.
std::unique_ptr<MotionSource> prescribed_motion_source(const mesh::ComponentGrid& grid);

/// A rigid body's pose in CFD axes at the current time: its reference point c (the centre of
/// mass), the rotation R since t = 0 (x = c + R (x0 - c0)), and the velocity of c and the
/// angular velocity.
struct RigidPose {
  Vec3 point_m;
  std::array<Vec3, 3> rotation_rows{Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 1.0}};
  Vec3 velocity_m_per_s;
  Vec3 angular_velocity_rad_per_s;
};

/// A grid carried by a rigid body: `pose` reports the body's current pose (the 6-DOF state; the
/// time argument of place() and velocity() is that of the body's last update), `point0_m` is
/// its reference point at t = 0.
std::unique_ptr<MotionSource> rigid_body_motion_source(std::function<RigidPose()> pose,
                                                       const Vec3& point0_m);

}  // namespace mtsflow::coupling
