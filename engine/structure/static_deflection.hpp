#pragma once
// Static deformation under a concentrated load F at a point p:
//   K xi = Phi(p)^T F,   w(x) = sum_i Phi_i(x) xi_i,
// with Phi(p) = [(0, 0, dz_i(p))] from the plate spline of the mode shapes.
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/structure/modal_model.hpp"
#include "engine/structure/plate_spline.hpp"

namespace mtsflow::structure {

/// xi = K^-1 Q. Throws InputError(stiffness_key) when K is singular (a zero-frequency mode has
/// no static equilibrium under a load that works on it).
Eigen::VectorXd static_modal_response(const Eigen::MatrixXd& stiffness,
                                      const Eigen::VectorXd& generalized_force,
                                      const std::string& stiffness_key = "structure.stiffness");

class StaticDeflection {
 public:
  /// Solves K xi = Phi(p)^T F for the model's modes.
  StaticDeflection(const ModalModel& model, const Vec3& load_point_m, const Vec3& load_n,
                   const ModalKeys& keys = {});

  /// Modal coordinates of the equilibrium.
  const Eigen::VectorXd& xi() const { return xi_; }
  /// Generalized force Phi(p)^T F.
  const Eigen::VectorXd& generalized_force() const { return force_; }
  /// Displacement w(x) [m] at the points (Eq. 5).
  std::vector<Vec3> displacements_m(std::span<const Vec3> points_m) const;
  /// Out-of-plane deflection at one point [m].
  double deflection_z_m(const Vec3& point_m) const;

 private:
  PlateSpline spline_;
  Eigen::VectorXd xi_, force_;
  Eigen::VectorXd nodal_deflection_m_;  // dz * xi at the structural nodes
};

}  // namespace mtsflow::structure
