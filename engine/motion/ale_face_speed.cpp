#include "engine/motion/ale_face_speed.hpp"

#include <tbb/parallel_for.h>

namespace mtsflow::motion {

namespace {

double face_speed(const RigidVelocity& m, const Vec3& area, const Vec3& moment) {
  return dot(m.velocity_m_per_s, area) +
         dot(m.angular_velocity_rad_per_s, moment - cross(m.point_m, area));
}

}  // namespace

void rigid_face_speeds(const mesh::MedianDual& dual, std::span<const Vec3> points,
                       const RigidVelocity& motion, std::vector<double>& edge_speed,
                       std::vector<std::vector<double>>& boundary_speed,
                       std::vector<Vec3>& vertex_velocity) {
  edge_speed.resize(dual.edge_area.size());
  tbb::parallel_for(std::size_t{0}, edge_speed.size(), [&](std::size_t e) {
    edge_speed[e] = face_speed(motion, dual.edge_area[e], dual.edge_moment[e]);
  });
  boundary_speed.resize(dual.boundary.size());
  for (std::size_t m = 0; m < dual.boundary.size(); ++m) {
    const mesh::BoundaryMetrics& b = dual.boundary[m];
    boundary_speed[m].resize(b.vertices.size());
    for (std::size_t k = 0; k < b.vertices.size(); ++k)
      boundary_speed[m][k] = face_speed(motion, b.area[k], b.moment[k]);
  }
  vertex_velocity.resize(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) vertex_velocity[v] = motion.at(points[v]);
}

}  // namespace mtsflow::motion
