// Restart: a run continued from (state, time, load history) reproduces the uninterrupted run
// bit for bit, as the checkpoints of the coupled solver require.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/rigid/integrator.hpp"

namespace mtsflow::rigid {
namespace {

Loads loads_at(double t) {
  Loads l;
  l.force_earth_N = {2.0 * std::sin(3.0 * t), 0.5, -30.0 + std::cos(t)};
  l.moment_body_N_m = {0.01 * std::cos(5.0 * t), -0.02, 0.003 * t};
  return l;
}

TEST(SixDofRestart, ContinuedRunIsBitwiseIdentical) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  RigidState s0;
  s0.attitude = make_attitude(AttitudeKind::quaternion, 0.05, -0.03, 0.02);
  s0.velocity_m_per_s = {2.0, 0.1, 0.3};
  s0.angular_velocity_rad_per_s = {1.0, -0.4, 0.2};
  const double dt = 1e-2;
  RigidIntegrator whole(body, s0);
  RigidState saved_state;
  LoadHistory saved_history;
  double saved_time = 0.0;
  for (int k = 0; k < 100; ++k) {
    if (k == 50) {
      saved_state = whole.state();
      saved_history = whole.load_history();
      saved_time = whole.time_s();
    }
    whole.step(loads_at(whole.time_s()), dt);
  }
  RigidIntegrator restarted(body, saved_state, saved_time);
  restarted.set_load_history(saved_history);
  for (int k = 50; k < 100; ++k) restarted.step(loads_at(restarted.time_s()), dt);
  EXPECT_EQ(pack_state(restarted.state()), pack_state(whole.state()));
  EXPECT_EQ(restarted.time_s(), whole.time_s());
  // Without the history the restart holds the loads constant for one step: not identical.
  RigidIntegrator forgetful(body, saved_state, saved_time);
  for (int k = 50; k < 100; ++k) forgetful.step(loads_at(forgetful.time_s()), dt);
  EXPECT_NE(pack_state(forgetful.state()), pack_state(whole.state()));
}

}  // namespace
}  // namespace mtsflow::rigid
