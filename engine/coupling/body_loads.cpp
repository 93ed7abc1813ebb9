#include "engine/coupling/body_loads.hpp"

#include <algorithm>

#include "engine/core/error.hpp"
#include "engine/rigid/attitude.hpp"
#include "engine/rigid/frames.hpp"

namespace mtsflow::coupling {

std::vector<Vec3> nodal_pressure_forces(const mesh::BoundaryMetrics& marker,
                                        std::span<const flow::State5> w, double p_inf) {
  std::vector<Vec3> f(marker.vertices.size());
  for (std::size_t k = 0; k < marker.vertices.size(); ++k)
    f[k] = (w[static_cast<std::size_t>(marker.vertices[k])][4] - p_inf) * marker.area[k];
  return f;
}

BodyLoads in_both_frames(const Vec3& force_cfd_n, const Vec3& moment_cfd_n_m,
                         const Eigen::Matrix3d& cfd_to_body) {
  return {force_cfd_n, moment_cfd_n_m, rigid::to_vec3(cfd_to_body * rigid::to_eigen(force_cfd_n)),
          rigid::to_vec3(cfd_to_body * rigid::to_eigen(moment_cfd_n_m))};
}

BodyLoads body_loads(std::span<const Vec3> points, std::span<const mesh::Index> vertices,
                     std::span<const Vec3> nodal_forces, const Vec3& reference_point_m,
                     const Eigen::Matrix3d& cfd_to_body) {
  if (vertices.size() != nodal_forces.size())
    throw RunError("body_loads: " + std::to_string(nodal_forces.size()) + " forces for " +
                   std::to_string(vertices.size()) + " vertices");
  Vec3 force, moment;
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    force += nodal_forces[k];
    moment +=
        cross(points[static_cast<std::size_t>(vertices[k])] - reference_point_m, nodal_forces[k]);
  }
  return in_both_frames(force, moment, cfd_to_body);
}

Vec3 transfer_moment(const Vec3& moment_n_m, const Vec3& force_n, const Vec3& from_m,
                     const Vec3& to_m) {
  return moment_n_m + cross(from_m - to_m, force_n);
}

BodyLoads body_pressure_loads(const Body& body, std::span<const mesh::BoundaryMetrics> boundary,
                              std::span<const Vec3> points, std::span<const flow::State5> w,
                              double p_inf, const Eigen::Matrix3d& cfd_to_body) {
  if (body.markers.empty()) throw InputError("body '" + body.name + "': expected wall markers");
  Vec3 force, moment;
  for (std::size_t i = 0; i < body.markers.size(); ++i) {
    const std::string& name = body.markers[i];
    if (std::find(body.markers.begin(), body.markers.begin() + static_cast<std::ptrdiff_t>(i),
                  name) != body.markers.begin() + static_cast<std::ptrdiff_t>(i))
      throw InputError("body '" + body.name + "': marker '" + name + "' listed twice");
    const auto m = std::find_if(boundary.begin(), boundary.end(),
                                [&](const mesh::BoundaryMetrics& b) { return b.marker == name; });
    if (m == boundary.end()) {
      std::string known;
      for (const mesh::BoundaryMetrics& b : boundary)
        known += (known.empty() ? "" : ", ") + b.marker;
      throw InputError("body '" + body.name + "': expected a marker of the grid (" + known +
                       "), found '" + name + "'");
    }
    const BodyLoads l = body_loads(points, m->vertices, nodal_pressure_forces(*m, w, p_inf),
                                   body.reference_point_m, Eigen::Matrix3d::Identity());
    force += l.force_cfd_n;
    moment += l.moment_cfd_n_m;
  }
  return in_both_frames(force, moment, cfd_to_body);
}

Eigen::Matrix3d cfd_to_body(const rigid::RigidState& state) {
  return rigid::body_to_cfd(rigid::body_to_earth(state.attitude)).transpose();
}

}  // namespace mtsflow::coupling
