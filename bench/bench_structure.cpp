// SILMS integrator throughput: steps per second for the 4-mode AGARD-like model (M = I, G = 0,
// K = diag(omega^2)) with the force given as a vector and through a callback, and for a denser
// coupled model of N modes (non-diagonal M, G, K).
#include <benchmark/benchmark.h>

#include "engine/structure/agard445.hpp"
#include "engine/structure/silms.hpp"

namespace {

using mtsflow::structure::SilmsIntegrator;

Eigen::MatrixXd agard_stiffness() {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(4, 4);
  for (int i = 0; i < 4; ++i) k(i, i) = mtsflow::structure::agard445::generalized_stiffness[i];
  return k;
}

void BM_SilmsStep4ModesForceVector(benchmark::State& state) {
  SilmsIntegrator silms(Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Zero(4, 4),
                        agard_stiffness(), 1e-4);
  silms.reset(Eigen::VectorXd::Constant(4, 1e-3), Eigen::VectorXd::Zero(4));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(4, 0.5);
  for (auto _ : state) {
    silms.step(q);
    benchmark::DoNotOptimize(silms.xi().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SilmsStep4ModesForceVector);

void BM_SilmsStep4ModesCallback(benchmark::State& state) {
  SilmsIntegrator silms(Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Zero(4, 4),
                        agard_stiffness(), 1e-4);
  silms.reset(Eigen::VectorXd::Constant(4, 1e-3), Eigen::VectorXd::Zero(4));
  const Eigen::MatrixXd ke = Eigen::MatrixXd::Constant(4, 4, 10.0);
  const SilmsIntegrator::ForceFunction force = [&](double, const Eigen::VectorXd& xi,
                                                   const Eigen::VectorXd&) {
    return Eigen::VectorXd(-ke * xi);
  };
  for (auto _ : state) {
    silms.step(force);
    benchmark::DoNotOptimize(silms.xi().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SilmsStep4ModesCallback);

void BM_SilmsStepCoupledModes(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n) + 0.01 * r * r.transpose();
  const Eigen::MatrixXd k = 1e4 * Eigen::MatrixXd::Identity(n, n) + r * r.transpose();
  SilmsIntegrator silms(m, 0.01 * k, k, 1e-4);
  silms.reset(Eigen::VectorXd::Constant(n, 1e-3), Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.5);
  for (auto _ : state) {
    silms.step(q);
    benchmark::DoNotOptimize(silms.xi().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SilmsStepCoupledModes)->Arg(4)->Arg(16)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
