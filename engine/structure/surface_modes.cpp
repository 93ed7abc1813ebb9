#include "engine/structure/surface_modes.hpp"

#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::structure {

SurfaceModes::SurfaceModes(const PlateSpline& spline, const ModeShapes& shapes,
                           std::span<const Vec3> points_m)
    : dz_(spline.interpolate(shapes.dz, points_m)) {}

SurfaceModes::SurfaceModes(const ModeShapes& shapes, std::span<const Vec3> points_m,
                           const std::string& key)
    : SurfaceModes(PlateSpline(shapes.nodes_m, key), shapes, points_m) {}

Eigen::VectorXd SurfaceModes::generalized_forces(std::span<const Vec3> forces_n) const {
  if (std::ssize(forces_n) != dz_.rows()) {
    throw RunError("SurfaceModes: " + std::to_string(forces_n.size()) + " forces for " +
                   std::to_string(dz_.rows()) + " points");
  }
  // Only F_z does work on Phi = (0, 0, dz). Summed in point order: no parallel reduction.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(dz_.cols());
  for (Eigen::Index f = 0; f < dz_.rows(); ++f) q += forces_n[f].z * dz_.row(f).transpose();
  return q;
}

void SurfaceModes::displacements_m(const Eigen::VectorXd& xi, std::span<Vec3> out) const {
  if (xi.size() != dz_.cols() || std::ssize(out) != dz_.rows()) {
    throw RunError("SurfaceModes: " + std::to_string(xi.size()) + " coordinates and " +
                   std::to_string(out.size()) + " outputs for " + std::to_string(dz_.cols()) +
                   " modes at " + std::to_string(dz_.rows()) + " points");
  }
  const Eigen::VectorXd w = dz_ * xi;
  for (Eigen::Index k = 0; k < w.size(); ++k) out[k] = {0.0, 0.0, w(k)};
}

std::vector<Vec3> SurfaceModes::displacements_m(const Eigen::VectorXd& xi) const {
  std::vector<Vec3> out(static_cast<std::size_t>(dz_.rows()));
  displacements_m(xi, out);
  return out;
}

Eigen::VectorXd generalized_forces(const ModeShapes& shapes, std::span<const Vec3> points_m,
                                   std::span<const Vec3> forces_n) {
  return SurfaceModes(shapes, points_m).generalized_forces(forces_n);
}

}  // namespace mtsflow::structure
