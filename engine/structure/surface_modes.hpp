#pragma once
// Mode shapes carried to a set of surface points (CFD face centroids, say) by the plate spline,
// and the two transfers built on them:
//   generalized forces  Q_i = sum_f F_f . Phi_i(p_f)          (virtual work of the face forces)
//   displacements       w(p) = sum_i Phi_i(p) xi_i            (paper Eq. 5)
// with Phi_i = (0, 0, dz_i): the tabulated shapes carry only the out-of-plane deflection.
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/structure/modal_model.hpp"
#include "engine/structure/plate_spline.hpp"

namespace mtsflow::structure {

class SurfaceModes {
 public:
  /// Interpolates every mode of shapes to the points with an existing fit of the shapes' nodes.
  SurfaceModes(const PlateSpline& spline, const ModeShapes& shapes, std::span<const Vec3> points_m);
  /// Fits the spline to the shapes' nodes first (key names the mode data in errors).
  SurfaceModes(const ModeShapes& shapes, std::span<const Vec3> points_m,
               const std::string& key = "structure.modes");

  int point_count() const { return static_cast<int>(dz_.rows()); }
  int mode_count() const { return static_cast<int>(dz_.cols()); }
  /// dz of each mode at each point: point_count x mode_count.
  const Eigen::MatrixXd& dz() const { return dz_; }
  /// Phi_mode at a point.
  Vec3 shape(int point, int mode) const { return {0.0, 0.0, dz_(point, mode)}; }

  /// Q_i = sum_f F_f . Phi_i(p_f); one force [N] per point. RunError on a count mismatch.
  Eigen::VectorXd generalized_forces(std::span<const Vec3> forces_n) const;

  /// w(p) = sum_i Phi_i(p) xi_i at every point [m]; RunError on a count mismatch.
  void displacements_m(const Eigen::VectorXd& xi, std::span<Vec3> out) const;
  std::vector<Vec3> displacements_m(const Eigen::VectorXd& xi) const;

 private:
  Eigen::MatrixXd dz_;
};

/// One-shot form for CFD loads: Q_i = sum_f F_f . Phi_i(p_f) with the shapes fitted afresh.
Eigen::VectorXd generalized_forces(const ModeShapes& shapes, std::span<const Vec3> points_m,
                                   std::span<const Vec3> forces_n);

}  // namespace mtsflow::structure
