#include "engine/motion/deformation.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mtsflow::motion {

Vec3 BoxDeformation::shape(const Vec3& x0) const {
  if (x0.x < min_m.x || x0.y < min_m.y || x0.z < min_m.z || x0.x > max_m.x || x0.y > max_m.y ||
      x0.z > max_m.z)
    return {};
  const double pi = std::numbers::pi;
  const Vec3 l = max_m - min_m;
  const double xi = pi * (x0.x - min_m.x) / l.x, eta = pi * (x0.y - min_m.y) / l.y,
               zeta = pi * (x0.z - min_m.z) / l.z;
  const double sx = std::sin(xi), sy = std::sin(eta), sz = std::sin(zeta);
  const Vec3 chi{sx * std::sin(2.0 * eta) * sz, sx * sy * std::sin(2.0 * zeta),
                 std::sin(2.0 * xi) * sy * sz};
  return (sx * sy * sz) * direction + twist * chi;
}

Vec3 BoxDeformation::displacement(const Vec3& x0, double time_s) const {
  return (amplitude_m * std::sin(angular_frequency_rad_per_s * time_s)) * shape(x0);
}

Vec3 BoxDeformation::velocity(const Vec3& x0, double time_s) const {
  return (amplitude_m * angular_frequency_rad_per_s *
          std::cos(angular_frequency_rad_per_s * time_s)) *
         shape(x0);
}

double BoxDeformation::max_displacement_gradient() const {
  // |grad phi| <= pi G, and each row of grad chi has |grad chi_k| <= 2 pi G.
  const Vec3 l = max_m - min_m;
  const double g = std::sqrt(1.0 / (l.x * l.x) + 1.0 / (l.y * l.y) + 1.0 / (l.z * l.z));
  return std::abs(amplitude_m) * std::numbers::pi * g *
         (norm(direction) + 2.0 * std::sqrt(3.0) * std::abs(twist));
}

void apply_deformation(const BoxDeformation& d, std::span<const Vec3> x0, double time_s,
                       std::span<Vec3> x) {
  if (x0.size() != x.size()) throw std::invalid_argument("apply_deformation: point counts differ");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, x0.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) x[i] = d.position(x0[i], time_s);
  });
}

}  // namespace mtsflow::motion
