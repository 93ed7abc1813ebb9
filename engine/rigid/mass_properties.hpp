#pragma once
// Mass properties of a rigid body about its centre of mass, in body axes (x forward, y right,
// z down). Products of inertia follow the flight-mechanics convention Ixz = integral of x z dm,
// so that the inertia tensor carries them with a minus sign (docs/theory/rigid-body.md).
#include <Eigen/Dense>
#include <string_view>

namespace mtsflow::rigid {

struct MassProperties {
  double mass_kg = 4.124;
  double ix_kg_m2 = 0.009;
  double iy_kg_m2 = 0.122;
  double iz_kg_m2 = 0.126;
  double ixy_kg_m2 = 0.0;
  double iyz_kg_m2 = 0.0;
  double ixz_kg_m2 = 0.002;
};

/// The store of the mission brief (paper section 3): 4.124 kg; Ix, Iy, Iz = 0.009, 0.122,
/// 0.126 kg m^2; Ixy = Iyz = 0, Ixz = 0.002 kg m^2 (the default-constructed MassProperties).
MassProperties store_mass_properties();

/// The inertia tensor [[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]] in kg m^2.
Eigen::Matrix3d inertia_tensor(const MassProperties& m);

/// Mass properties of a body whose tensor is given directly (inverse of inertia_tensor).
MassProperties mass_properties_from_tensor(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2);

/// Principal moments of inertia in ascending order, kg m^2.
Eigen::Vector3d principal_moments_kg_m2(const MassProperties& m);

/// Throws InputError naming mass_key or inertia_key when the mass is not positive and finite,
/// the tensor is not symmetric positive definite, or the principal moments violate the triangle
/// inequality I1 + I2 >= I3 that every real mass distribution satisfies.
void validate_mass_properties(const MassProperties& m, std::string_view mass_key = "rigid.mass_kg",
                              std::string_view inertia_key = "rigid.inertia_kg_m2");

}  // namespace mtsflow::rigid
