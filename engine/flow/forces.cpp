#include "engine/flow/forces.hpp"

#include <cmath>
#include <numbers>

namespace mtsflow::flow {

Loads pressure_loads(const mesh::BoundaryMetrics& marker, std::span<const Vec3> points,
                     std::span<const State5> w, double p_inf, const Vec3& moment_centre_m) {
  Loads l;
  for (std::size_t k = 0; k < marker.vertices.size(); ++k) {
    const auto v = static_cast<std::size_t>(marker.vertices[k]);
    const Vec3 f = (w[v][4] - p_inf) * marker.area[k];
    l.force_n += f;
    l.moment_n_m += cross(points[v] - moment_centre_m, f);
  }
  return l;
}

Coefficients coefficients(const Loads& loads, double q_inf, double area_m2, double length_m,
                          double alpha_deg, double beta_deg) {
  const double deg = std::numbers::pi / 180.0;
  const double a = alpha_deg * deg, b = beta_deg * deg;
  const Vec3 drag_dir{std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)};
  const Vec3 lift_dir{-std::sin(a), 0.0, std::cos(a)};
  const double qs = q_inf * area_m2;
  return {dot(loads.force_n, lift_dir) / qs, dot(loads.force_n, drag_dir) / qs,
          loads.force_n.y / qs, loads.moment_n_m.y / (qs * length_m)};
}

}  // namespace mtsflow::flow
