// Median-dual construction, edge extraction, RCM renumbering and edge colouring on a generated
// box of about 1e6 tetrahedra, at 1 and 2 threads (the argument is the thread count).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/colouring.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/renumber.hpp"
#include "engine/mesh/topology.hpp"

namespace {

using namespace mtsflow::mesh;

// 56^3 blocks x 6 Kuhn tetrahedra = 1 053 696 tets, 185 193 vertices, perturbed and renumbered.
const Mesh& million_tets() {
  static const Mesh mesh = [] {
    BoxSpec s;
    s.cells = {56, 56, 56};
    s.pattern = BoxPattern::tet;
    s.perturbation = 0.2;
    Mesh m = make_box_mesh(s);
    prepare_boundary(m, "bench");
    renumber_rcm(m);
    return m;
  }();
  return mesh;
}

void set_counters(benchmark::State& state, const Mesh& m) {
  state.counters["cells"] = m.cell_count();
  state.counters["vertices"] = m.point_count();
  state.counters["cells_per_s"] = benchmark::Counter(static_cast<double>(m.cell_count()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MedianDual(benchmark::State& state) {
  const Mesh& m = million_tets();
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(build_median_dual(m));
  set_counters(state, m);
}

void BM_ExtractEdges(benchmark::State& state) {
  const Mesh& m = million_tets();
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(extract_edges(m));
  set_counters(state, m);
}

void BM_EdgeColouring(benchmark::State& state) {
  const Mesh& m = million_tets();
  const EdgeList edges = extract_edges(m);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  int colours = 0;
  for (auto _ : state) {
    const EdgeColouring c = colour_edges(edges, m.point_count());
    colours = c.colour_count();
    benchmark::DoNotOptimize(c.order.data());
  }
  set_counters(state, m);
  state.counters["edges"] = edges.size();
  state.counters["colours"] = colours;
}

void BM_RcmRenumbering(benchmark::State& state) {
  const Mesh& m = million_tets();
  const EdgeList edges = extract_edges(m);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(rcm_permutation(edges, m.point_count()));
  set_counters(state, m);
}

void BM_CellQuality(benchmark::State& state) {
  const Mesh& m = million_tets();
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(compute_cell_quality(m));
  set_counters(state, m);
}

BENCHMARK(BM_MedianDual)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExtractEdges)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EdgeColouring)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RcmRenumbering)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CellQuality)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
