// Overhead of graph::StageGraph per physical step: a graph shaped like the coupled physical step,
// every participant an empty body, against a plain serial loop calling the same bodies.
//   grid_motion wing, grid_motion store (parallel) -> geometry_changed ->
//   pseudo_time: a repeat node running the pseudo-time body graph k times (2 grid branches of
//     16 stages, as graph/pseudo_time_graph.cpp) -> loads ->
//   structure sub-cycle: a repeat node running a 1-stage body 10 times, beside rigid_body ->
//   history, output, checkpoint (parallel).
//   BM_SecondCore/{copies}       one vs two compute-bound loops at once (machine_probe.hpp)
//   BM_StepGraph/{k}/{threads}   one physical step through the graph, 1 or 2 threads
//                                (tbb::global_control); checks the stage counts afterwards
//   BM_PhysicalStep/{k}/{threads} the same empty participants added to the phases of the run's
//                                graph::PhysicalStepGraph (begin -> advance: sub-cycle and rigid
//                                body -> motion -> geometry -> flow -> loads -> record)
//   BM_SerialLoop/{k}            the same bodies called in order by plain loops
// Counters: us_per_step; us_per_iteration (the step's time over k); ns_per_stage (over the
// 32 k + 19 stage calls of a step). The cost of one more pseudo-time iteration is the slope
// between k = 1 and k = 40 (docs/performance.md). Run on an otherwise idle machine: bench/run.sh.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bench/machine_probe.hpp"
#include "graph/physical_step_graph.hpp"
#include "graph/stage_graph.hpp"

namespace {

using namespace mtsflow;
using graph::StageGraph;

constexpr std::int64_t sub_cycles = 10;
const std::array<const char*, 16> pseudo_stages = {
    "gradients",      "limiters",        "edge_fluxes",         "boundary_fluxes",
    "viscous_fluxes", "unsteady_source", "volume_sources",      "strong_conditions",
    "residual_norm",  "time_step",       "sweep_forward",       "sweep_backward",
    "update",         "primitives",      "turbulence_residual", "turbulence_update"};
const std::array<const char*, 2> grids = {"wing", "store"};
const std::array<const char*, 3> recorders = {"history", "output", "checkpoint"};

/// One empty body per participant (each its own std::function, as distinct modules would be).
struct Bodies {
  static StageGraph::Body empty() {
    return [] {};
  }
  std::vector<StageGraph::Body> motion{empty(), empty()};
  StageGraph::Body geometry_changed = empty();
  std::vector<StageGraph::Body> pseudo = std::vector<StageGraph::Body>(32, empty());
  StageGraph::Body loads = empty(), silms = empty(), rigid_body = empty();
  std::vector<StageGraph::Body> recorders{empty(), empty(), empty()};
};

/// Stage calls in one physical step: 32 per pseudo-time iteration, plus grid_motion x 2,
/// geometry_changed, the pseudo_time node, loads, the sub-cycle node, 10 silms, rigid_body and
/// 3 recorders.
constexpr std::int64_t stage_calls(std::int64_t k) {
  return 32 * k + 2 + 1 + 1 + 1 + 1 + sub_cycles + 1 + 3;
}

struct StepGraph {
  StageGraph pseudo{"pseudo_time"}, structure{"structure"}, step{"physical step"};
  StageGraph::StageId pseudo_node = 0, structure_node = 0;

  StepGraph(const Bodies& b, std::int64_t k) {
    const auto wing = step.add("grid_motion wing", b.motion[0]);
    const auto store = step.add("grid_motion store", b.motion[1]);
    const auto changed = step.add("geometry_changed", b.geometry_changed,
                                  {{wing, "grid_moved"}, {store, "grid_moved"}});
    for (std::size_t g = 0; g < grids.size(); ++g) {
      const std::string p = std::string(grids[g]) + ".";
      StageGraph::StageId last = pseudo.add(p + pseudo_stages[0], b.pseudo[16 * g]);
      for (std::size_t s = 1; s < pseudo_stages.size(); ++s)
        last = pseudo.add(p + pseudo_stages[s], b.pseudo[16 * g + s], {last});
    }
    pseudo_node = step.add_repeat("pseudo_time", pseudo, [k](std::int64_t n) { return n >= k; },
                                  {{changed, "geometry_ready"}});
    const auto loads = step.add("loads", b.loads, {{pseudo_node, "flow_converged"}});
    structure.add("silms", b.silms);
    structure_node =
        step.add_repeat("structure sub-cycle", structure,
                        [](std::int64_t n) { return n >= sub_cycles; }, {{loads, "loads_ready"}});
    const auto rigid = step.add("rigid_body", b.rigid_body, {{loads, "loads_ready"}});
    for (std::size_t r = 0; r < recorders.size(); ++r)
      step.add(recorders[r], b.recorders[r],
               {{structure_node, "structure_state"}, {rigid, "rigid_state"}});
  }
};

void serial_step(const Bodies& b, std::int64_t k) {
  for (const auto& f : b.motion) f();
  b.geometry_changed();
  for (std::int64_t n = 0; n < k; ++n)
    for (const auto& f : b.pseudo) f();
  b.loads();
  for (std::int64_t n = 0; n < sub_cycles; ++n) b.silms();
  b.rigid_body();
  for (const auto& f : b.recorders) f();
}

void set_counters(benchmark::State& state, std::int64_t k) {
  using benchmark::Counter;
  const auto per_step = Counter::kIsIterationInvariantRate | Counter::kInvert;
  state.counters["us_per_step"] = Counter(1e-6, per_step);
  state.counters["us_per_iteration"] = Counter(1e-6 * static_cast<double>(k), per_step);
  state.counters["ns_per_stage"] = Counter(1e-9 * static_cast<double>(stage_calls(k)), per_step);
}

// --- the machine ---------------------------------------------------------------------------

std::map<int, double> best_compute_s;  // best wall time of the compute loops, by copies
double sink = 0.0;

void BM_SecondCore(benchmark::State& state) {
  const int copies = static_cast<int>(state.range(0));
  double best = best_compute_s.contains(copies) ? best_compute_s[copies] : 1e300;
  for (auto _ : state) best = std::min(best, bench::compute_copies_s(copies, &sink));
  best_compute_s[copies] = best;
  if (copies == 2 && best_compute_s.contains(1))
    state.counters["second_core_factor"] = 2.0 * best_compute_s[1] / best;
}
BENCHMARK(BM_SecondCore)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// --- the step ------------------------------------------------------------------------------

void BM_StepGraph(benchmark::State& state) {
  const std::int64_t k = state.range(0);
  const auto threads = static_cast<std::size_t>(state.range(1));
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Bodies bodies;
  StepGraph g(bodies, k);
  g.step.run();  // warm up: the worker threads started, the tasks' memory allocated
  for (auto _ : state) g.step.run();
  const auto steps = static_cast<std::int64_t>(state.iterations()) + 1;
  bool counts_right = g.step.repeat_count(g.pseudo_node) == k &&
                      g.step.repeat_count(g.structure_node) == sub_cycles;
  for (const graph::StageTiming& t : g.pseudo.timings()) counts_right &= t.calls == k * steps;
  for (const graph::StageTiming& t : g.structure.timings())
    counts_right &= t.calls == sub_cycles * steps;
  for (const graph::StageTiming& t : g.step.timings()) counts_right &= t.calls == steps;
  if (!counts_right) state.SkipWithError("wrong stage counts");
  set_counters(state, k);
  state.SetLabel(std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}
BENCHMARK(BM_StepGraph)
    ->ArgNames({"k", "threads"})
    ->ArgsProduct({{1, 10, 40}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

/// The same participants through the run's PhysicalStepGraph (its phases and named edges).
struct PhysicalStep {
  StageGraph pseudo{"pseudo_time"}, structure{"structure"};
  graph::PhysicalStepGraph step;
  graph::PhysicalStepGraph::Handle pseudo_node = 0, structure_node = 0;

  PhysicalStep(const Bodies& b, std::int64_t k) {
    using graph::Phase;
    for (std::size_t g = 0; g < grids.size(); ++g) {
      const std::string p = std::string(grids[g]) + ".";
      StageGraph::StageId last = pseudo.add(p + pseudo_stages[0], b.pseudo[16 * g]);
      for (std::size_t s = 1; s < pseudo_stages.size(); ++s)
        last = pseudo.add(p + pseudo_stages[s], b.pseudo[16 * g + s], {last});
    }
    structure.add("silms", b.silms);
    structure_node = step.add_repeat(Phase::advance, "structure sub-cycle", structure,
                                     [](std::int64_t n) { return n >= sub_cycles; });
    step.add(Phase::advance, "rigid_body", b.rigid_body);
    step.add(Phase::motion, "grid_motion wing", b.motion[0]);
    step.add(Phase::motion, "grid_motion store", b.motion[1]);
    step.add(Phase::geometry, "geometry_changed", b.geometry_changed);
    pseudo_node =
        step.add_repeat(Phase::flow, "pseudo_time", pseudo, [k](std::int64_t n) { return n >= k; });
    step.add(Phase::loads, "loads", b.loads);
    for (std::size_t r = 0; r < recorders.size(); ++r)
      step.add(Phase::record, recorders[r], b.recorders[r]);
  }
};

void BM_PhysicalStep(benchmark::State& state) {
  const std::int64_t k = state.range(0);
  const auto threads = static_cast<std::size_t>(state.range(1));
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Bodies bodies;
  PhysicalStep g(bodies, k);
  g.step.run();  // warm up, and the graph is built
  for (auto _ : state) g.step.run();
  const auto steps = static_cast<std::int64_t>(state.iterations()) + 1;
  bool counts_right = g.step.repeat_count(g.pseudo_node) == k &&
                      g.step.repeat_count(g.structure_node) == sub_cycles;
  for (const graph::StageTiming& t : g.pseudo.timings()) counts_right &= t.calls == k * steps;
  for (const graph::StageTiming& t : g.step.stages().timings()) counts_right &= t.calls == steps;
  if (!counts_right) state.SkipWithError("wrong stage counts");
  set_counters(state, k);
  state.SetLabel(std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}
BENCHMARK(BM_PhysicalStep)
    ->ArgNames({"k", "threads"})
    ->ArgsProduct({{1, 10, 40}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void BM_SerialLoop(benchmark::State& state) {
  const std::int64_t k = state.range(0);
  const Bodies bodies;
  for (auto _ : state) {
    serial_step(bodies, k);
    benchmark::ClobberMemory();
  }
  set_counters(state, k);
}
BENCHMARK(BM_SerialLoop)
    ->ArgName("k")
    ->Arg(1)
    ->Arg(10)
    ->Arg(40)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
