#include "engine/rigid/mass_properties.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::rigid {

MassProperties store_mass_properties() {
  return MassProperties{};
}

Eigen::Matrix3d inertia_tensor(const MassProperties& m) {
  Eigen::Matrix3d t;
  t << m.ix_kg_m2, -m.ixy_kg_m2, -m.ixz_kg_m2,  //
      -m.ixy_kg_m2, m.iy_kg_m2, -m.iyz_kg_m2,   //
      -m.ixz_kg_m2, -m.iyz_kg_m2, m.iz_kg_m2;
  return t;
}

MassProperties mass_properties_from_tensor(double mass_kg, const Eigen::Matrix3d& t) {
  MassProperties m;
  m.mass_kg = mass_kg;
  m.ix_kg_m2 = t(0, 0);
  m.iy_kg_m2 = t(1, 1);
  m.iz_kg_m2 = t(2, 2);
  m.ixy_kg_m2 = -0.5 * (t(0, 1) + t(1, 0));
  m.iyz_kg_m2 = -0.5 * (t(1, 2) + t(2, 1));
  m.ixz_kg_m2 = -0.5 * (t(0, 2) + t(2, 0));
  return m;
}

Eigen::Vector3d principal_moments_kg_m2(const MassProperties& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia_tensor(m),
                                                           Eigen::EigenvaluesOnly);
  return eig.eigenvalues();
}

namespace {

std::string tensor_text(const MassProperties& m) {
  std::ostringstream s;
  s << "Ix = " << m.ix_kg_m2 << ", Iy = " << m.iy_kg_m2 << ", Iz = " << m.iz_kg_m2
    << ", Ixy = " << m.ixy_kg_m2 << ", Iyz = " << m.iyz_kg_m2 << ", Ixz = " << m.ixz_kg_m2
    << " kg m^2";
  return s.str();
}

}  // namespace

void validate_mass_properties(const MassProperties& m, std::string_view mass_key,
                              std::string_view inertia_key) {
  if (!std::isfinite(m.mass_kg) || m.mass_kg <= 0.0) {
    std::ostringstream s;
    s << mass_key << ": the mass must be positive and finite (kg), got " << m.mass_kg;
    throw InputError(s.str());
  }
  const double entries[] = {m.ix_kg_m2,  m.iy_kg_m2,  m.iz_kg_m2,
                            m.ixy_kg_m2, m.iyz_kg_m2, m.ixz_kg_m2};
  for (double e : entries) {
    if (!std::isfinite(e)) {
      throw InputError(std::string(inertia_key) + ": every inertia entry must be finite, got " +
                       tensor_text(m));
    }
  }
  const Eigen::Vector3d i = principal_moments_kg_m2(m);
  const double scale = m.ix_kg_m2 + m.iy_kg_m2 + m.iz_kg_m2;
  if (!(i(0) > 0.0) || !(scale > 0.0)) {
    std::ostringstream s;
    s << inertia_key << ": the inertia tensor must be positive definite, but its principal "
      << "moments are " << i(0) << ", " << i(1) << ", " << i(2) << " kg m^2 (" << tensor_text(m)
      << ")";
    throw InputError(s.str());
  }
  // Principal moments are sorted, so I1 + I2 >= I3 is the only one of the three that can fail.
  // I1 + I2 - I3 = 2 * (integral of the squared distance along axis 3) >= 0 for any body.
  if (i(0) + i(1) < i(2) * (1.0 - 1e-12)) {
    std::ostringstream s;
    s << inertia_key << ": the principal moments " << i(0) << ", " << i(1) << ", " << i(2)
      << " kg m^2 violate the triangle inequality I1 + I2 >= I3, which every real mass "
      << "distribution satisfies (I1 + I2 - I3 is twice a second moment of the mass); no "
      << "physical body has these moments (" << tensor_text(m) << ")";
    throw InputError(s.str());
  }
}

}  // namespace mtsflow::rigid
