// Mass properties: the store's defaults, tensor layout, and clear errors for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.hpp"
#include "engine/rigid/dynamics.hpp"
#include "engine/rigid/integrator.hpp"
#include "engine/rigid/mass_properties.hpp"

namespace mtsflow::rigid {
namespace {

// Runs f, expects InputError, and returns its message.
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

TEST(RigidBodyMassProperties, DefaultIsTheStoreOfTheMissionBrief) {
  const MassProperties m = store_mass_properties();
  EXPECT_EQ(m.mass_kg, 4.124);
  EXPECT_EQ(m.ix_kg_m2, 0.009);
  EXPECT_EQ(m.iy_kg_m2, 0.122);
  EXPECT_EQ(m.iz_kg_m2, 0.126);
  EXPECT_EQ(m.ixy_kg_m2, 0.0);
  EXPECT_EQ(m.iyz_kg_m2, 0.0);
  EXPECT_EQ(m.ixz_kg_m2, 0.002);
  EXPECT_NO_THROW(validate_mass_properties(m));
}

TEST(RigidBodyMassProperties, TensorCarriesProductsWithMinusSignAndRoundTrips) {
  MassProperties m;
  m.ixy_kg_m2 = 0.001;
  m.iyz_kg_m2 = -0.003;
  const Eigen::Matrix3d t = inertia_tensor(m);
  EXPECT_EQ(t(0, 2), -0.002);
  EXPECT_EQ(t(2, 0), -0.002);
  EXPECT_EQ(t(0, 1), -0.001);
  EXPECT_EQ(t(1, 2), 0.003);
  EXPECT_TRUE(t.isApprox(t.transpose(), 0.0));
  const MassProperties back = mass_properties_from_tensor(m.mass_kg, t);
  EXPECT_EQ(back.ixy_kg_m2, m.ixy_kg_m2);
  EXPECT_EQ(back.iyz_kg_m2, m.iyz_kg_m2);
  EXPECT_EQ(back.ixz_kg_m2, m.ixz_kg_m2);
  // The store's principal moments: Ixz = 0.002 turns the x-z axes by about 1 deg.
  const Eigen::Vector3d i = principal_moments_kg_m2(store_mass_properties());
  EXPECT_NEAR(i(0), 0.008965, 1e-6);
  EXPECT_NEAR(i(1), 0.122, 1e-12);
  EXPECT_NEAR(i(2), 0.126035, 1e-6);
}

TEST(RigidBodyMassProperties, NonPositiveMassIsRefusedNamingTheKey) {
  for (double mass : {0.0, -4.124, std::numeric_limits<double>::quiet_NaN()}) {
    MassProperties m;
    m.mass_kg = mass;
    const std::string msg =
        input_error_message([&] { validate_mass_properties(m, "store.mass_kg", "store.inertia"); });
    EXPECT_NE(msg.find("store.mass_kg"), std::string::npos) << msg;
    EXPECT_NE(msg.find("positive"), std::string::npos) << msg;
  }
}

TEST(RigidBodyMassProperties, NonPositiveDefiniteInertiaIsRefusedNamingTheKey) {
  MassProperties negative;
  negative.ix_kg_m2 = -0.009;
  MassProperties large_product;  // Ix Iz - Ixz^2 < 0
  large_product.ixz_kg_m2 = 0.05;
  MassProperties zero;
  zero.ix_kg_m2 = zero.iy_kg_m2 = zero.iz_kg_m2 = zero.ixz_kg_m2 = 0.0;
  for (const MassProperties& m : {negative, large_product, zero}) {
    const std::string msg = input_error_message([&] { validate_mass_properties(m); });
    EXPECT_NE(msg.find("rigid.inertia_kg_m2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("positive definite"), std::string::npos) << msg;
  }
  const std::string msg = input_error_message([&] {
    make_rigid_body(large_product, {0, 0, 9.8}, "m", "case.store.inertia");
  });
  EXPECT_NE(msg.find("case.store.inertia"), std::string::npos) << msg;
}

TEST(RigidBodyMassProperties, TriangleInequalityViolationIsRefusedAsUnphysical) {
  MassProperties m;
  m.ix_kg_m2 = 0.01;
  m.iy_kg_m2 = 0.01;
  m.iz_kg_m2 = 0.1;
  m.ixz_kg_m2 = 0.0;
  const std::string msg = input_error_message([&] { validate_mass_properties(m); });
  EXPECT_NE(msg.find("rigid.inertia_kg_m2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("triangle inequality"), std::string::npos) << msg;
  EXPECT_NE(msg.find("physical"), std::string::npos) << msg;
  // A thin flat plate sits exactly on the bound and is accepted.
  m.iz_kg_m2 = 0.02;
  EXPECT_NO_THROW(validate_mass_properties(m));
}

TEST(RigidBodyMassProperties, NonFiniteInertiaIsRefused) {
  MassProperties m;
  m.iyz_kg_m2 = std::numeric_limits<double>::infinity();
  const std::string msg = input_error_message([&] { validate_mass_properties(m); });
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
}

TEST(RigidBodyIntegratorInput, BadTimeStepAndEulerStartBeyondLimitAreRefused) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  RigidIntegrator quaternion(body, RigidState{});
  EXPECT_THROW(quaternion.step(Loads{}, 0.0), InputError);
  EXPECT_THROW(quaternion.step(Loads{}, -1e-3), InputError);
  EXPECT_EQ(quaternion.time_s(), 0.0);
  RigidState steep;
  steep.attitude = make_attitude(AttitudeKind::euler, 0.0, 1.57, 0.0);
  const std::string msg = input_error_message([&] { RigidIntegrator euler(body, steep); });
  EXPECT_NE(msg.find("rigid.attitude"), std::string::npos) << msg;
  EXPECT_NE(msg.find("quaternion"), std::string::npos) << msg;
}

}  // namespace
}  // namespace mtsflow::rigid
