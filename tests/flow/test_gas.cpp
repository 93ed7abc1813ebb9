// Ideal gas and states (paper Eq. 2-3): conversions, thermodynamic relations, and the physical ALE
// flux F . n - s U against the Cartesian flux tensor.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/flow/gas.hpp"
#include "flow_test_util.hpp"

namespace mtsflow::flow {
namespace {

using test::Random;

TEST(FlowGas, DefaultsAreDryAir) {
  const Gas gas;
  EXPECT_EQ(gas.gamma, 1.4);
  EXPECT_EQ(gas.gas_constant_J_per_kg_K, 287.053);
}

TEST(FlowGas, SeaLevelAirHasTheTabulatedTemperatureAndSpeedOfSound) {
  const Gas gas;
  const Prim w{1.225, {100.0, 0.0, 0.0}, 101325.0};
  EXPECT_NEAR(temperature_K(gas, w), 288.15, 0.01);  // Eq. 3
  EXPECT_NEAR(sound_speed(gas, w), 340.29, 0.01);
  EXPECT_NEAR(mach(gas, w), 100.0 / 340.294, 1e-5);
}

TEST(FlowGas, PrimitiveConservativeRoundTripAndEq2) {
  const Gas gas{1.3, 300.0};
  Random rng(1);
  for (int k = 0; k < 100; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Cons u = to_cons(gas, w);
    EXPECT_DOUBLE_EQ(u.rho, w.rho);
    // Eq. 2 with e0 = rho E: p = (gamma - 1) (e0 - rho |u|^2 / 2).
    EXPECT_NEAR(pressure(gas, u), w.p, 1e-12 * w.p);
    const Prim back = to_prim(gas, u);
    EXPECT_NEAR(back.p, w.p, 1e-12 * w.p);
    EXPECT_NEAR(norm(back.u - w.u), 0.0, 1e-14 * (norm(w.u) + 1.0));
    // H = (rho E + p) / rho = c^2 / (gamma - 1) + |u|^2 / 2.
    const double h = total_enthalpy(gas, w);
    EXPECT_NEAR(h, (u.rho_E + w.p) / w.rho, 1e-12 * h);
    const double c = sound_speed(gas, w);
    EXPECT_NEAR(h, c * c / (gas.gamma - 1.0) + 0.5 * dot(w.u, w.u), 1e-12 * h);
  }
}

TEST(FlowGas, ArrayViewsRoundTrip) {
  const Prim w{1.1, {2.0, 3.0, 4.0}, 5.0};
  const State5 a = to_array(w);
  EXPECT_EQ(a, (State5{1.1, 2.0, 3.0, 4.0, 5.0}));
  EXPECT_EQ(to_array(prim_from_array(a)), a);
  EXPECT_EQ(to_array(cons_from_array(a)), a);
  EXPECT_EQ(to_array(flux_from_array(a)), a);
}

TEST(FlowGas, PhysicalFluxIsTheCartesianTensorDottedWithNMinusSU) {
  const Gas gas;
  Random rng(2);
  for (int k = 0; k < 100; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    const Cons u = to_cons(gas, w);
    // Cartesian fluxes F_x, F_y, F_z: (rho u_j, rho u u_j + p e_j, (rho E + p) u_j).
    const double uj[3] = {w.u.x, w.u.y, w.u.z}, nj[3] = {n.x, n.y, n.z};
    const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Flux expected;
    for (int j = 0; j < 3; ++j) {
      const Flux fj{w.rho * uj[j], (w.rho * uj[j]) * w.u + w.p * e[j], (u.rho_E + w.p) * uj[j]};
      expected = expected + nj[j] * fj;
    }
    expected = expected - s * flux_from_array(to_array(u));
    const Flux f = physical_flux(gas, w, n, s);
    EXPECT_LT(test::scaled_error(f, expected, test::flux_scale(gas, w, w, n, s)), 1e-14);
  }
}

TEST(FlowGas, SpectralRadiusIsRelativeNormalSpeedPlusSoundSpeedTimesArea) {
  const Gas gas;
  const Prim w{1.0, {30.0, -40.0, 0.0}, 1e5};
  const Vec3 n{0.0, 2.0, 0.0};  // area 2 m^2
  const double c = sound_speed(gas, w);
  EXPECT_DOUBLE_EQ(spectral_radius(gas, w, n, 0.0), 80.0 + 2.0 * c);
  EXPECT_DOUBLE_EQ(spectral_radius(gas, w, n, -100.0), 20.0 + 2.0 * c);
}

}  // namespace
}  // namespace mtsflow::flow
