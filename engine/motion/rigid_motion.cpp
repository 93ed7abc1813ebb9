#include "engine/motion/rigid_motion.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace mtsflow::motion {

Vec3 rotate(const Vec3& phi, const Vec3& r) {
  const double angle = norm(phi);
  if (angle == 0.0) return r;
  const Vec3 k = (1.0 / angle) * phi;
  const double c = std::cos(angle), s = std::sin(angle);
  return c * r + s * cross(k, r) + ((1.0 - c) * dot(k, r)) * k;
}

Vec3 rigid_position(const mesh::RigidMotion& m, const Vec3& x0, double time_s) {
  return m.centre_m + time_s * m.velocity_m_per_s +
         rotate(time_s * m.angular_velocity_rad_per_s, x0 - m.centre_m);
}

void apply_rigid_motion(const mesh::RigidMotion& m, std::span<const Vec3> x0, double time_s,
                        std::span<Vec3> x) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, x0.size(), 4096), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) x[i] = rigid_position(m, x0[i], time_s);
  });
}

}  // namespace mtsflow::motion
