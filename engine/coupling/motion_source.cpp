#include "engine/coupling/motion_source.hpp"

#include <tbb/parallel_for.h>

#include <stdexcept>

#include "engine/motion/prescribed_motion.hpp"

namespace mtsflow::coupling {
namespace {

class PrescribedMotion final : public MotionSource {
 public:
  explicit PrescribedMotion(const mesh::ComponentGrid& grid) : grid_(grid) {}
  bool rigid() const override { return !motion::deforms(grid_); }
  void place(double time_s, std::span<const Vec3> x0, std::span<Vec3> x) const override {
    motion::move_grid(grid_, x0, time_s, x);
  }
  motion::RigidVelocity velocity(double time_s) const override {
    return motion::grid_velocity(grid_, time_s);
  }

 private:
  const mesh::ComponentGrid& grid_;
};

class RigidBodyMotion final : public MotionSource {
 public:
  RigidBodyMotion(std::function<RigidPose()> pose, const Vec3& point0_m)
      : pose_(std::move(pose)), point0_(point0_m) {}
  bool rigid() const override { return true; }
  void place(double /*time_s*/, std::span<const Vec3> x0, std::span<Vec3> x) const override {
    const RigidPose p = pose_();
    tbb::parallel_for(std::size_t{0}, x0.size(), [&](std::size_t i) {
      const Vec3 r = x0[i] - point0_;
      x[i] = p.point_m + Vec3{dot(p.rotation_rows[0], r), dot(p.rotation_rows[1], r),
                              dot(p.rotation_rows[2], r)};
    });
  }
  motion::RigidVelocity velocity(double /*time_s*/) const override {
    const RigidPose p = pose_();
    return {p.velocity_m_per_s, p.angular_velocity_rad_per_s, p.point_m};
  }

 private:
  std::function<RigidPose()> pose_;
  Vec3 point0_;
};

}  // namespace

std::unique_ptr<MotionSource> prescribed_motion_source(const mesh::ComponentGrid& grid) {
  if (!motion::moves(grid)) return nullptr;
  return std::make_unique<PrescribedMotion>(grid);
}

std::unique_ptr<MotionSource> rigid_body_motion_source(std::function<RigidPose()> pose,
                                                       const Vec3& point0_m) {
  return std::make_unique<RigidBodyMotion>(std::move(pose), point0_m);
}

}  // namespace mtsflow::coupling
