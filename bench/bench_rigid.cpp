// 6-DOF integrator throughput: implicit midpoint steps per second for the store, with Euler-angle
// and quaternion attitude, loads given at the step (coupled form) or through a load function.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/rigid/integrator.hpp"

namespace {

using namespace mtsflow::rigid;

RigidIntegrator make_store(AttitudeKind kind) {
  RigidState s0;
  s0.attitude = make_attitude(kind, 0.05, -0.03, 0.02);
  s0.velocity_m_per_s = {1.0, 0.0, 0.5};
  // Spin close to the stable minor (x) axis, so that a long run never pitches to the Euler limit.
  s0.angular_velocity_rad_per_s = {2.0, 0.05, -0.03};
  return RigidIntegrator(make_rigid_body(store_mass_properties()), s0);
}

void BM_SixDofStep(benchmark::State& state) {
  const auto kind = state.range(0) == 0 ? AttitudeKind::euler : AttitudeKind::quaternion;
  RigidIntegrator integ = make_store(kind);
  Loads l;
  // Lift balancing the weight plus a side force and a small body moment.
  l.force_earth_N = {1.0, 0.5, -store_mass_properties().mass_kg * standard_gravity_m_per_s2};
  l.moment_body_N_m = {1e-4, -2e-4, 0.0};
  double iterations = 0.0;
  for (auto _ : state) {
    integ.step(l, 1e-2);
    iterations += integ.last_iterations();
    benchmark::DoNotOptimize(integ.state());
  }
  state.SetLabel(kind == AttitudeKind::euler ? "euler" : "quaternion");
  state.counters["steps_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["newton_iterations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SixDofStep)->Arg(0)->Arg(1);

void BM_SixDofStepWithLoadFunction(benchmark::State& state) {
  RigidIntegrator integ = make_store(AttitudeKind::quaternion);
  const RigidIntegrator::LoadFunction loads = [](double t, const RigidState& s) {
    Loads l;
    l.force_earth_N = {0.0, 0.0, -40.4 - 0.1 * s.velocity_m_per_s.z()};
    l.moment_body_N_m = {0.0, 1e-4 * std::sin(t), 0.0};
    return l;
  };
  for (auto _ : state) {
    integ.step_with(loads, 1e-2);
    benchmark::DoNotOptimize(integ.state());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SixDofStepWithLoadFunction);

}  // namespace

BENCHMARK_MAIN();
