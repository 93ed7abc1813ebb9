#include "engine/motion/prescribed_motion.hpp"

#include <tbb/parallel_for.h>

#include <array>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/motion/rigid_motion.hpp"

namespace mtsflow::motion {

bool moves(const mesh::ComponentGrid& grid) {
  return grid.motion != mesh::MotionKind::fixed;
}

bool deforms(const mesh::ComponentGrid& grid) {
  return grid.motion == mesh::MotionKind::deform;
}

BoxDeformation box_deformation(const mesh::DeformMotion& d) {
  BoxDeformation b;
  b.min_m = d.min_m;
  b.max_m = d.max_m;
  b.amplitude_m = d.amplitude_m;
  b.angular_frequency_rad_per_s = 2.0 * std::numbers::pi * d.frequency_hz;
  b.direction = d.direction;
  b.twist = d.twist;
  return b;
}

void check_deformation(const mesh::DeformMotion& d, std::string_view key) {
  const double bound = box_deformation(d).max_displacement_gradient();
  if (bound < 1.0) return;
  std::ostringstream text;
  text << key
       << ": expected a deformation that keeps cells from folding (displacement-gradient bound "
          "a pi G (|e| + 2 sqrt(3) |b|) < 1), found a bound of "
       << std::setprecision(4) << bound << " for a = ";
  std::array<char, 32> a{};
  const auto end = std::to_chars(a.data(), a.data() + a.size(), d.amplitude_m).ptr;
  text << std::string_view(a.data(), static_cast<std::size_t>(end - a.data())) << " m";
  throw InputError(text.str());
}

double pitch_angle(const mesh::PitchMotion& p, double time_s) {
  return p.amplitude_rad * std::sin(2.0 * std::numbers::pi * p.frequency_hz * time_s);
}

void move_grid(const mesh::ComponentGrid& grid, std::span<const Vec3> x0, double time_s,
               std::span<Vec3> x) {
  switch (grid.motion) {
    case mesh::MotionKind::fixed:
      std::copy(x0.begin(), x0.end(), x.begin());
      return;
    case mesh::MotionKind::rigid:
      apply_rigid_motion(grid.rigid, x0, time_s, x);
      return;
    case mesh::MotionKind::pitch: {
      const mesh::PitchMotion& p = grid.pitch;
      const Vec3 phi = pitch_angle(p, time_s) * p.axis;
      tbb::parallel_for(std::size_t{0}, x0.size(), [&](std::size_t i) {
        x[i] = p.centre_m + rotate(phi, x0[i] - p.centre_m);
      });
      return;
    }
    case mesh::MotionKind::deform:
      apply_deformation(box_deformation(grid.deform), x0, time_s, x);
      return;
  }
}

RigidVelocity grid_velocity(const mesh::ComponentGrid& grid, double time_s) {
  switch (grid.motion) {
    case mesh::MotionKind::fixed:
      return {};
    case mesh::MotionKind::rigid:
      return {grid.rigid.velocity_m_per_s, grid.rigid.angular_velocity_rad_per_s,
              rigid_position(grid.rigid, grid.rigid.centre_m, time_s)};
    case mesh::MotionKind::pitch: {
      const mesh::PitchMotion& p = grid.pitch;
      const double w = 2.0 * std::numbers::pi * p.frequency_hz;
      return {Vec3{}, (p.amplitude_rad * w * std::cos(w * time_s)) * p.axis, p.centre_m};
    }
    case mesh::MotionKind::deform:
      throw std::logic_error("grid_velocity: grid '" + grid.name +
                             "' deforms; it has no rigid velocity field");
  }
  return {};
}

void point_velocities(const mesh::ComponentGrid& grid, std::span<const Vec3> x0, double time_s,
                      std::span<Vec3> v) {
  if (grid.motion == mesh::MotionKind::deform) {
    const BoxDeformation d = box_deformation(grid.deform);
    tbb::parallel_for(std::size_t{0}, x0.size(),
                      [&](std::size_t i) { v[i] = d.velocity(x0[i], time_s); });
    return;
  }
  std::vector<Vec3> x(x0.size());
  move_grid(grid, x0, time_s, x);
  const RigidVelocity r = grid_velocity(grid, time_s);
  tbb::parallel_for(std::size_t{0}, x0.size(), [&](std::size_t i) { v[i] = r.at(x[i]); });
}

}  // namespace mtsflow::motion
