#pragma once
// A computational domain made of several component grids (a background grid and near-body grids
// that are overset later), each with its own mesh and its own motion.
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

enum class MotionKind { fixed, rigid, pitch, deform };

/// Prescribed rigid motion of a component grid: translation at constant velocity and rotation at
/// constant angular velocity about a centre that moves with the grid.
struct RigidMotion {
  Vec3 velocity_m_per_s;
  Vec3 angular_velocity_rad_per_s;
  Vec3 centre_m;
};

/// Prescribed harmonic pitching of a component grid: a rotation by
/// theta(t) = amplitude sin(2 pi f t) about the axis through the (fixed) centre.
struct PitchMotion {
  Vec3 axis{0.0, 1.0, 0.0};  ///< unit vector
  Vec3 centre_m;
  double amplitude_rad = 0.0;
  double frequency_hz = 0.0;
};

/// Prescribed smooth deformation of the points inside a box (engine/motion/deformation.hpp):
/// x(t) = x0 + a sin(2 pi f t) [phi(x0) e + b chi(x0)], nothing moves outside the box.
struct DeformMotion {
  Vec3 min_m, max_m;
  double amplitude_m = 0.0;
  double frequency_hz = 0.0;
  Vec3 direction{0.0, 0.0, 1.0};  ///< e
  double twist = 0.0;             ///< b
};

struct ComponentGrid {
  std::string name;
  Mesh mesh;
  MotionKind motion = MotionKind::fixed;
  RigidMotion rigid;
  PitchMotion pitch;
  DeformMotion deform;
};

struct Domain {
  std::vector<ComponentGrid> grids;
};

}  // namespace mtsflow::mesh
