// ARX identification cost (paper Eq. 10): fit_arx on N samples of a 4-mode lag model (the
// forces of cases/agard445-rom) driven by white noise, versus N and the orders (na, nb), and the
// whole order search 1..4 x 1..4 on the 3211 training signal with its verifying free vibration.
// The regressor matrix has N rows and na n + nb n + 1 columns (n = 4 modes); column-pivoted QR
// costs O(N p^2), p the column count.
#include <benchmark/benchmark.h>

#include <random>

#include "engine/rom/arx.hpp"
#include "engine/rom/arx_order_search.hpp"
#include "engine/rom/lag_model.hpp"
#include "engine/rom/signal_3211.hpp"

namespace {

using namespace mtsflow::rom;

constexpr double ts = 1e-4, q = 3000.0;

LagModel agard_rom_model() {
  LagModel m;
  m.lag_rates_per_s = Eigen::Vector4d(250.0, 300.0, 350.0, 400.0);
  m.steady_gain.resize(4, 4);
  m.steady_gain << -1.0, 12.0, 0.8, 0.3, -4.0, 5.0, 0.4, 0.2, 0.2, 1.0, -1.0, 0.3, 0.1, 0.4, 0.2,
      -2.0;
  m.lag_gain = Eigen::Vector4d(300.0, 300.0, 300.0, 400.0).asDiagonal();
  m.lag_gain(0, 1) = 5.0;
  return m;
}

Samples noise_samples(Eigen::Index steps) {
  std::mt19937_64 rng(7);
  Samples s;
  s.time_step_s = ts;
  s.u.resize(steps, 4);
  for (Eigen::Index k = 0; k < s.u.size(); ++k)
    s.u.data()[k] = 1e-3 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);
  // Measurement noise keeps the regressors full rank at every order.
  s.y = lag_model_response(agard_rom_model(), q, s.u, ts);
  for (Eigen::Index k = 0; k < s.y.size(); ++k)
    s.y.data()[k] += 1e-6 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);
  return s;
}

void BM_FitArx(benchmark::State& state) {
  const Samples s = noise_samples(state.range(0));
  const ArxOrders orders{static_cast<int>(state.range(1)), static_cast<int>(state.range(2))};
  for (auto _ : state) {
    const ArxModel m = fit_arx(s, orders);
    benchmark::DoNotOptimize(m.a.front().data());
  }
  state.counters["columns"] = 4.0 * (orders.na + orders.nb) + 1.0;
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FitArx)
    ->ArgNames({"steps", "na", "nb"})
    ->Args({1000, 1, 2})
    ->Args({4000, 1, 2})
    ->Args({16000, 1, 2})
    ->Args({64000, 1, 2})
    ->Args({4000, 2, 2})
    ->Args({4000, 4, 4})
    ->Args({4000, 8, 8})
    ->Args({16000, 8, 8})
    ->Unit(benchmark::kMillisecond);

void BM_OrderSearch3211(benchmark::State& state) {
  Signal3211Options o;
  o.time_step_s = ts;
  Samples training = make_signal_3211(o);
  training.y = lag_model_response(agard_rom_model(), q, training.u, ts);
  const Eigen::Vector4d f(9.5992, 38.1644, 48.3464, 91.5446);
  Samples verifying = make_free_vibration(f, Eigen::Vector4d::Zero(), 1e-3 * f, ts, 3000);
  verifying.y = lag_model_response(agard_rom_model(), q, verifying.u, ts);
  for (auto _ : state) {
    const OrderSearchResult r = search_arx_orders(training, verifying);
    benchmark::DoNotOptimize(r.best.na);
  }
}
BENCHMARK(BM_OrderSearch3211)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
