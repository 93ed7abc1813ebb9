#pragma once
// A computational domain made of several component grids (a background grid and near-body grids
// that are overset later), each with its own mesh and its own motion.
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

enum class MotionKind { fixed, rigid };

/// Prescribed rigid motion of a component grid: translation at constant velocity and rotation at
/// constant angular velocity about a centre that moves with the grid.
struct RigidMotion {
  Vec3 velocity_m_per_s;
  Vec3 angular_velocity_rad_per_s;
  Vec3 centre_m;
};

struct ComponentGrid {
  std::string name;
  Mesh mesh;
  MotionKind motion = MotionKind::fixed;
  RigidMotion rigid;
};

struct Domain {
  std::vector<ComponentGrid> grids;
};

}  // namespace mtsflow::mesh
