#pragma once
// ALE face speeds of a grid in rigid motion (docs/theory/flow-solver.md, "Moving grids"): with
// the velocity field v(x) = v0 + w x (x - x0) (v0 the velocity of the point x0, w the angular
// velocity), the flux of v through a flat sub-triangle with area vector S and centroid c is
// exactly v(c) . S, so the face speed of a median-dual face made of such triangles is
//   s = sum_tri v(c_tri) . S_tri = v0 . S + w . (M - x0 x S),   M = sum_tri c_tri x S_tri,
// and likewise for each boundary vertex's share of a marker. Around every closed dual cell
// sum S = 0 and sum M = 0 (the integral of x x n over a closed surface), so sum s = 0 to
// round-off: the discrete geometric conservation law of a rigidly moving grid, whose dual volumes
// do not change, holds at any instant and for any time scheme.
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/median_dual.hpp"

namespace mtsflow::motion {

struct RigidVelocity {
  Vec3 velocity_m_per_s;            ///< v0, the velocity of the point x0
  Vec3 angular_velocity_rad_per_s;  ///< w
  Vec3 point_m;                     ///< x0 at the current time
  Vec3 at(const Vec3& x) const {
    return velocity_m_per_s + cross(angular_velocity_rad_per_s, x - point_m);
  }
};

/// Face speeds of every edge (oriented i -> j) and every boundary vertex's marker share, and the
/// velocity of every vertex, at the dual's current geometry.
void rigid_face_speeds(const mesh::MedianDual& dual, std::span<const Vec3> points,
                       const RigidVelocity& motion, std::vector<double>& edge_speed,
                       std::vector<std::vector<double>>& boundary_speed,
                       std::vector<Vec3>& vertex_velocity);

}  // namespace mtsflow::motion
