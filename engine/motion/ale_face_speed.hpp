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
//
// A deforming grid (docs/theory/flow-solver.md, "Moving grids"): the vertices move linearly from
// x^n to x^(n+1) over a physical step and each dual face sweeps the volume dV(n -> n+1)
// (engine/mesh/swept_volume.hpp), whose outward sum around a dual cell is V^(n+1) - V^n exactly.
// The face speeds of step n -> n+1 are
//   BDF1:  s = dV(n -> n+1) / dt,
//   BDF2:  s = [ (3/2) dV(n -> n+1) - (1/2) dV(n-1 -> n) ] / dt   (constant dt),
// the first step of BDF2 taken with BDF1 (no previous step), so that around every dual cell
//   sum_faces s = (c0 V^(n+1) + c1 V^n + c2 V^(n-1)) / dt,
// (c0, c1, c2) = (1, -1, 0) or (3/2, -2, 1/2): the volume terms of the BDF time derivative
// (FlowSolver::unsteady_source), so a uniform flow stays uniform to round-off (the discrete
// geometric conservation law). Vertices move at (x^(n+1) - x^n) / dt (walls move with them).
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/swept_volume.hpp"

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

/// The backward difference whose volume terms the deforming-grid face speeds match.
enum class GclScheme { bdf1, bdf2 };

/// Face speeds of a deforming grid over step n -> n+1 (edges oriented i -> j, boundary shares in
/// the layout of MedianDual::boundary) and vertex velocities (x^(n+1) - x^n) / dt. `swept` are the
/// swept volumes of this step, `previous` those of step n-1 -> n: BDF2 needs them, and takes a
/// BDF1 step when `previous` is null (its first step, as FlowSolver does). std::invalid_argument
/// for dt <= 0 or sizes that differ.
void deforming_face_speeds(const mesh::SweptVolumes& swept, const mesh::SweptVolumes* previous,
                           double dt_s, GclScheme scheme, std::span<const Vec3> points_n,
                           std::span<const Vec3> points_np1, std::vector<double>& edge_speed,
                           std::vector<std::vector<double>>& boundary_speed,
                           std::vector<Vec3>& vertex_velocity);

}  // namespace mtsflow::motion
