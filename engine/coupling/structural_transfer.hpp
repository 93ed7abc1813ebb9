#pragma once
// Load and displacement transfer between a structural model and the wall vertices of a grid
// (docs/theory/coupling.md): with Phi the mode shapes at the wall points (one 3 x N block per
// point),
//   Q = Phi^T F     generalized forces from one force per wall point,
//   w = Phi xi      the displacement of every wall point,
// the same Phi both ways, so that the virtual work of the wall forces on any modal motion is
// sum_i F_i . w_i = Q . xi. WallTransfer is the interface; make_modal_wall_transfer gives the
// plate-spline modes (structure::SurfaceModes) evaluated at the wall points.
#include <Eigen/Dense>
#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "engine/core/vec3.hpp"
#include "engine/structure/modal_model.hpp"

namespace mtsflow::coupling {

class WallTransfer {
 public:
  virtual ~WallTransfer() = default;
  virtual int mode_count() const = 0;
  virtual std::size_t point_count() const = 0;
  /// Q = Phi^T F: generalized forces from one force per wall point [N]. RunError when the
  /// force count is not point_count().
  virtual Eigen::VectorXd generalized_forces(std::span<const Vec3> nodal_forces_n) const = 0;
  /// Phi xi: the displacement of every wall point [m]. RunError when xi has not mode_count()
  /// entries or out not point_count().
  virtual void displacements_m(const Eigen::VectorXd& xi, std::span<Vec3> out) const = 0;
};

/// The plate-spline modes of `shapes` at the wall points (Phi_i = (0, 0, dz_i): the tabulated
/// shapes carry the out-of-plane deflection only). InputError(key) for invalid shapes
/// (structure::validate_mode_shapes) or nodes the spline cannot be fitted to.
std::unique_ptr<WallTransfer> make_modal_wall_transfer(const structure::ModeShapes& shapes,
                                                       std::span<const Vec3> wall_points_m,
                                                       const std::string& key);

}  // namespace mtsflow::coupling
