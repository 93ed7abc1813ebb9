#include "engine/coupling/modal_motion.hpp"

#include <tbb/parallel_for.h>

#include <stdexcept>

#include "engine/core/error.hpp"
#include "engine/structure/surface_modes.hpp"

namespace mtsflow::coupling {
namespace {

class ModalMotion final : public MotionSource {
 public:
  ModalMotion(std::vector<std::vector<Vec3>> fields, std::function<const Eigen::VectorXd&()> xi)
      : fields_(std::move(fields)), xi_(std::move(xi)) {}
  bool rigid() const override { return false; }
  void place(double /*time_s*/, std::span<const Vec3> x0, std::span<Vec3> x) const override {
    const Eigen::VectorXd& xi = xi_();
    if (xi.size() != static_cast<Eigen::Index>(fields_.size()))
      throw RunError("modal grid motion: " + std::to_string(xi.size()) + " modal coordinates for " +
                     std::to_string(fields_.size()) + " displacement fields");
    tbb::parallel_for(std::size_t{0}, x0.size(), [&](std::size_t v) {
      Vec3 d;  // the modes in order: the same sum whatever the thread count
      for (std::size_t i = 0; i < fields_.size(); ++i)
        d += xi[static_cast<Eigen::Index>(i)] * fields_[i][v];
      x[v] = x0[v] + d;
    });
  }
  motion::RigidVelocity velocity(double /*time_s*/) const override {
    throw std::logic_error("a modal grid motion deforms the grid: it has no rigid velocity");
  }

 private:
  std::vector<std::vector<Vec3>> fields_;
  std::function<const Eigen::VectorXd&()> xi_;
};

}  // namespace

double modal_blend(double r) {
  if (r <= 0.0) return 1.0;
  if (r >= 1.0) return 0.0;
  return 1.0 - r * r * (3.0 - 2.0 * r);
}

std::vector<std::vector<Vec3>> modal_deformation_fields(const structure::ModeShapes& shapes,
                                                        std::span<const Vec3> points_m,
                                                        std::span<const double> wall_distance_m,
                                                        double radius_m, const std::string& key) {
  if (!(radius_m > 0.0))
    throw InputError(key + ": the deformation radius must be positive, found " +
                     std::to_string(radius_m));
  if (wall_distance_m.size() != points_m.size())
    throw std::invalid_argument("modal_deformation_fields: one wall distance per point");
  const structure::SurfaceModes modes(shapes, points_m, key);
  std::vector<std::vector<Vec3>> fields(static_cast<std::size_t>(modes.mode_count()),
                                        std::vector<Vec3>(points_m.size()));
  for (int i = 0; i < modes.mode_count(); ++i)
    for (std::size_t v = 0; v < points_m.size(); ++v)
      fields[static_cast<std::size_t>(i)][v] =
          modal_blend(wall_distance_m[v] / radius_m) * modes.shape(static_cast<int>(v), i);
  return fields;
}

std::unique_ptr<MotionSource> modal_motion_source(std::vector<std::vector<Vec3>> fields,
                                                  std::function<const Eigen::VectorXd&()> xi) {
  return std::make_unique<ModalMotion>(std::move(fields), std::move(xi));
}

}  // namespace mtsflow::coupling
