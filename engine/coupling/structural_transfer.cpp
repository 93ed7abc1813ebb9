#include "engine/coupling/structural_transfer.hpp"

#include <utility>

#include "engine/core/error.hpp"
#include "engine/structure/surface_modes.hpp"

namespace mtsflow::coupling {
namespace {

class ModalWallTransfer final : public WallTransfer {
 public:
  ModalWallTransfer(const structure::ModeShapes& shapes, std::span<const Vec3> points_m,
                    std::string key)
      : modes_(shapes, points_m, key), key_(std::move(key)) {}

  int mode_count() const override { return modes_.mode_count(); }
  std::size_t point_count() const override {
    return static_cast<std::size_t>(modes_.point_count());
  }

  Eigen::VectorXd generalized_forces(std::span<const Vec3> nodal_forces_n) const override {
    if (nodal_forces_n.size() != point_count())
      throw RunError(key_ + ": wall transfer: " + std::to_string(nodal_forces_n.size()) +
                     " forces for " + std::to_string(point_count()) + " wall points");
    return modes_.generalized_forces(nodal_forces_n);
  }

  void displacements_m(const Eigen::VectorXd& xi, std::span<Vec3> out) const override {
    if (xi.size() != mode_count() || out.size() != point_count())
      throw RunError(key_ + ": wall transfer: " + std::to_string(xi.size()) +
                     " modal coordinates and " + std::to_string(out.size()) +
                     " displacements for " + std::to_string(mode_count()) + " modes at " +
                     std::to_string(point_count()) + " wall points");
    modes_.displacements_m(xi, out);
  }

 private:
  structure::SurfaceModes modes_;
  std::string key_;
};

}  // namespace

std::unique_ptr<WallTransfer> make_modal_wall_transfer(const structure::ModeShapes& shapes,
                                                       std::span<const Vec3> wall_points_m,
                                                       const std::string& key) {
  structure::validate_mode_shapes(shapes, shapes.mode_count(), key);
  return std::make_unique<ModalWallTransfer>(shapes, wall_points_m, key);
}

}  // namespace mtsflow::coupling
