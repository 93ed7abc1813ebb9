#include "engine/structure/static_deflection.hpp"

#include "engine/core/error.hpp"
#include "engine/structure/surface_modes.hpp"

namespace mtsflow::structure {

Eigen::VectorXd static_modal_response(const Eigen::MatrixXd& stiffness,
                                      const Eigen::VectorXd& generalized_force,
                                      const std::string& stiffness_key) {
  if (stiffness.rows() != generalized_force.size() || stiffness.cols() != stiffness.rows()) {
    throw InputError(stiffness_key + ": mismatched mode counts: " +
                     std::to_string(stiffness.rows()) + " x " + std::to_string(stiffness.cols()) +
                     " for " + std::to_string(generalized_force.size()) + " generalized forces");
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(stiffness);
  const double scale = stiffness.cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().cwiseAbs().minCoeff() > 1e-12 * scale)) {
    throw InputError(stiffness_key +
                     ": singular generalized stiffness: a zero-frequency mode has no static "
                     "equilibrium");
  }
  return ldlt.solve(generalized_force);
}

StaticDeflection::StaticDeflection(const ModalModel& model, const Vec3& load_point_m,
                                   const Vec3& load_n, const ModalKeys& keys)
    : spline_(model.shapes.nodes_m, keys.modes) {
  const std::vector<Vec3> point{load_point_m};
  const std::vector<Vec3> load{load_n};
  force_ = SurfaceModes(spline_, model.shapes, point).generalized_forces(load);
  xi_ = static_modal_response(model.stiffness, force_, keys.stiffness);
  nodal_deflection_m_ = model.shapes.dz * xi_;
}

std::vector<Vec3> StaticDeflection::displacements_m(std::span<const Vec3> points_m) const {
  const Eigen::VectorXd w = spline_.interpolate(nodal_deflection_m_, points_m);
  std::vector<Vec3> out(points_m.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {0.0, 0.0, w(static_cast<Eigen::Index>(k))};
  return out;
}

double StaticDeflection::deflection_z_m(const Vec3& point_m) const {
  const std::vector<Vec3> point{point_m};
  return displacements_m(point)[0].z;
}

}  // namespace mtsflow::structure
