#include "engine/motion/ale_face_speed.hpp"

#include <tbb/parallel_for.h>

#include <stdexcept>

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

void deforming_face_speeds(const mesh::SweptVolumes& swept, const mesh::SweptVolumes* previous,
                           double dt_s, GclScheme scheme, std::span<const Vec3> points_n,
                           std::span<const Vec3> points_np1, std::vector<double>& edge_speed,
                           std::vector<std::vector<double>>& boundary_speed,
                           std::vector<Vec3>& vertex_velocity) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("deforming_face_speeds: dt must be positive");
  if (points_n.size() != points_np1.size())
    throw std::invalid_argument("deforming_face_speeds: point counts differ");
  const bool second = scheme == GclScheme::bdf2 && previous != nullptr;
  if (second) {
    bool same = previous->edge.size() == swept.edge.size() &&
                previous->boundary.size() == swept.boundary.size();
    for (std::size_t m = 0; same && m < swept.boundary.size(); ++m)
      same = previous->boundary[m].size() == swept.boundary[m].size();
    if (!same)
      throw std::invalid_argument("deforming_face_speeds: the two steps' swept volumes differ");
  }
  // s = (a dV(n -> n+1) + b dV(n-1 -> n)) / dt.
  const double a = (second ? 1.5 : 1.0) / dt_s, b = second ? -0.5 / dt_s : 0.0;
  auto speed = [&](double now, double before) { return second ? a * now + b * before : a * now; };
  edge_speed.resize(swept.edge.size());
  tbb::parallel_for(std::size_t{0}, edge_speed.size(), [&](std::size_t e) {
    edge_speed[e] = speed(swept.edge[e], second ? previous->edge[e] : 0.0);
  });
  boundary_speed.resize(swept.boundary.size());
  for (std::size_t m = 0; m < swept.boundary.size(); ++m) {
    boundary_speed[m].resize(swept.boundary[m].size());
    for (std::size_t k = 0; k < swept.boundary[m].size(); ++k)
      boundary_speed[m][k] = speed(swept.boundary[m][k], second ? previous->boundary[m][k] : 0.0);
  }
  vertex_velocity.resize(points_n.size());
  for (std::size_t v = 0; v < points_n.size(); ++v)
    vertex_velocity[v] = (1.0 / dt_s) * (points_np1[v] - points_n[v]);
}

}  // namespace mtsflow::motion
