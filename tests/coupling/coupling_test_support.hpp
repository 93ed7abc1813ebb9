#pragma once
// Shared helpers of the coupling tests: a portable random source and a closed box surface (the
// six markers of a box mesh) turned and moved off the axes.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "engine/core/vec3.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::coupling::test {

/// Portable uniform numbers (mt19937_64 raw output; std distributions are not portable).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double symmetric() { return 2.0 * uniform() - 1.0; }
  Vec3 vec3(double scale = 1.0) {
    return {scale * symmetric(), scale * symmetric(), scale * symmetric()};
  }

 private:
  std::mt19937_64 engine_;
};

/// A box mesh of sides `sides_m` whose points are turned by `rotation` about the origin and moved
/// by `offset_m`, with its median dual. The six markers close the box; their area vectors point
/// out of the box (out of the fluid inside it).
struct BoxSurface {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  double volume_m3 = 0.0;
  Vec3 centroid_m;
};

inline Eigen::Matrix3d turned(double angle_rad, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

inline BoxSurface make_box_surface(mesh::BoxPattern pattern, const Eigen::Matrix3d& rotation,
                                   const Vec3& offset_m, Vec3 sides_m = {1.0, 0.6, 0.4},
                                   std::array<int, 3> cells = {5, 4, 3}) {
  BoxSurface b;
  mesh::BoxSpec s;
  s.max_m = sides_m;
  s.cells = cells;
  s.pattern = pattern;
  s.perturbation = 0.2;  // interior vertices only: the faces stay planar rectangles
  b.mesh = mesh::make_box_mesh(s);
  for (Vec3& x : b.mesh.points()) {
    const Eigen::Vector3d y = rotation * Eigen::Vector3d(x.x, x.y, x.z);
    x = Vec3{y.x(), y.y(), y.z()} + offset_m;
  }
  mesh::prepare_boundary(b.mesh, "box");
  b.dual = mesh::build_median_dual(b.mesh);
  b.volume_m3 = sides_m.x * sides_m.y * sides_m.z;
  const Eigen::Vector3d c =
      rotation * Eigen::Vector3d(0.5 * sides_m.x, 0.5 * sides_m.y, 0.5 * sides_m.z);
  b.centroid_m = Vec3{c.x(), c.y(), c.z()} + offset_m;
  return b;
}

inline double max_abs(const Vec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

}  // namespace mtsflow::coupling::test
