// Free fall from rest under gravity with any attitude: the midpoint rule is exact for constant
// acceleration, so the computed fall matches x = g t^2 / 2 to round-off.
#include <gtest/gtest.h>

#include "engine/rigid/integrator.hpp"
#include "engine/rigid/invariants.hpp"

namespace mtsflow::rigid {
namespace {

TEST(SixDofFreeFall, MatchesTheExactParabolaToRoundOff) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  const Eigen::Vector3d g = body.gravity_earth_m_per_s2;
  double worst = 0.0;
  for (AttitudeKind kind : {AttitudeKind::euler, AttitudeKind::quaternion}) {
    for (const Eigen::Vector3d& e : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.7, -1.2, 2.5),
                                     Eigen::Vector3d(-2.9, 0.4, -0.3)}) {
      for (double dt : {1e-2, 1e-3}) {
        RigidState s0;
        s0.position_m = {1.0, -2.0, 0.5};
        s0.attitude = make_attitude(kind, e(0), e(1), e(2));
        RigidIntegrator integ(body, s0);
        const int n = static_cast<int>(std::lround(1.0 / dt));
        for (int k = 1; k <= n; ++k) {
          integ.step(Loads{}, dt);
          const double t = k * dt;
          const RigidState& s = integ.state();
          const Eigen::Vector3d x = s0.position_m + 0.5 * g * t * t;
          const Eigen::Vector3d v = body_to_earth(s.attitude) * s.velocity_m_per_s;
          worst = std::max(
              {worst, (s.position_m - x).norm() / x.norm(), (v - g * t).norm() / (g.norm() * t)});
          ASSERT_LT(s.angular_velocity_rad_per_s.norm(), 1e-15);
        }
        EXPECT_LT((integ.state().attitude.value - s0.attitude.value).norm(), 1e-15);
        // Potential energy turns into kinetic energy.
        const double e_total =
            kinetic_energy_J(body, integ.state()) + potential_energy_J(body, integ.state());
        EXPECT_NEAR(e_total, potential_energy_J(body, s0), 1e-12 * body.mass.mass_kg * 50);
      }
    }
  }
  std::printf(
      "[ measure  ] free fall 1 s (dt 1e-2 and 1e-3 s, 6 attitudes): largest relative "
      "error %.2e\n",
      worst);
  EXPECT_LT(worst, 1e-13);
}

// The paper's Table 2 shows the store 4.50 m lower after 1 s (z CFD = -4.50 m, with lift);
// in vacuum it falls g / 2 = 4.903 m, which is z_earth = +4.903 m, z_CFD = -4.903 m.
TEST(SixDofFreeFall, FallsDownInEarthAxes) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  RigidIntegrator integ(body, RigidState{});
  for (int k = 0; k < 100; ++k) integ.step(Loads{}, 0.01);
  EXPECT_NEAR(integ.state().position_m.z(), 0.5 * standard_gravity_m_per_s2, 1e-12);
}

}  // namespace
}  // namespace mtsflow::rigid
