// Throughput of one pseudo-time iteration of the flow solver (second order: least squares
// gradients, Venkatakrishnan limiter; Roe; LU-SGS) on perturbed structured tetrahedral boxes of
// about 1e5 and 3e5 vertices (far field on every marker, a smooth density and pressure bump in
// the initial state), at 1 and 2 threads, with what the machine gives beside it:
//   BM_SecondCore/{copies}      one vs two compute-bound loops at once: the second core's factor
//   BM_CopyBandwidth/{threads}  a 256 MiB memcpy: read + write bytes per second
//   BM_FlowIteration/{vertices}/{threads}
//     one iteration per benchmark iteration, its stages called one by one in iterate()'s order
//     and timed (checked at set-up to give the same bits as iterate()); counters: vertex
//     iterations per second, seconds per stage, memory per vertex (peak and resident growth of
//     building mesh, dual, geometry and solver), the traffic floor (flow_traffic.hpp) over the
//     copy bandwidth measured right after the run and the measured time as a multiple of it; at
//     2 threads the speed-up from alternate 1- and 2-thread iterations and the efficiency
//     against 2 and against the second-core factor measured beside it. The machine is a shared
//     VM whose share of the host drifts over minutes: only quantities measured side by side
//     are compared.
// Run on an otherwise idle machine: bench/run.sh.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/flow_traffic.hpp"
#include "bench/machine_probe.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/renumber.hpp"
#include "engine/mesh/topology.hpp"

namespace {

using namespace mtsflow;
using bench::Stage;
using Clock = std::chrono::steady_clock;

// --- the machine ---------------------------------------------------------------------------

std::map<int, double> best_compute_s;  // best wall time of the compute loops, by copies
double sink = 0.0;

void BM_SecondCore(benchmark::State& state) {
  const int copies = static_cast<int>(state.range(0));
  double best = best_compute_s.contains(copies) ? best_compute_s[copies] : 1e300;
  for (auto _ : state) best = std::min(best, bench::compute_copies_s(copies, &sink));
  best_compute_s[copies] = best;
  state.counters["loops_per_s_best"] = copies / best;
  // 2 t1 / t2 of the best runs so far (all repetitions of /1 run before /2).
  if (copies == 2 && best_compute_s.contains(1))
    state.counters["second_core_factor"] = 2.0 * best_compute_s[1] / best;
}
BENCHMARK(BM_SecondCore)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CopyBandwidth(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  std::vector<char> src(bench::copy_bytes, 1), dst(bench::copy_bytes, 0);
  double best = 1e300;
  for (auto _ : state) best = std::min(best, bench::copy_s(src, dst, threads));
  state.counters["bandwidth_bytes_per_s"] = 2.0 * static_cast<double>(bench::copy_bytes) / best;
  state.SetBytesProcessed(state.iterations() * 2 * static_cast<std::int64_t>(bench::copy_bytes));
}
BENCHMARK(BM_CopyBandwidth)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// --- the flow problem ----------------------------------------------------------------------

struct Problem {
  std::int64_t requested = 0;
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  flow::FlowGeometry geometry;
  std::unique_ptr<flow::FlowSolver> solver;
  std::vector<flow::State5> initial;
  bool same_bits_as_iterate = false;
  bool peak_reset = false;
  // Resident bytes: before building, after each part, and the peak while building (also the
  // peak reached by the end of the mesh and of the dual steps).
  double rss_before = 0, rss_mesh = 0, rss_dual = 0, rss_geometry = 0, rss_solver = 0, peak = 0;
  double peak_mesh = 0, peak_dual = 0;
};

const flow::Gas gas;
const flow::Prim freestream = freestream_state(gas, {0.5, 3.0, 0.0, 5e4, 250.0});

/// The free stream with a smooth density and pressure bump at the centre of the unit box.
std::vector<flow::State5> bump(std::span<const Vec3> points) {
  std::vector<flow::State5> w(points.size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    const Vec3 d = points[v] - Vec3{0.5, 0.5, 0.5};
    const double b = 0.2 * std::exp(-dot(d, d) / 0.02);
    w[v] = to_array(flow::Prim{freestream.rho * (1.0 + b), freestream.u, freestream.p * (1.0 + b)});
  }
  return w;
}

/// iterate()'s stages in its order, each timed into seconds[stage] when given.
double run_stages(flow::FlowSolver& s, double* seconds) {
  auto t = Clock::now();
  const auto lap = [&](std::size_t stage) {
    if (!seconds) return;
    const auto now = Clock::now();
    seconds[stage] += std::chrono::duration<double>(now - t).count();
    t = now;
  };
  s.gradients();
  lap(Stage::gradients);
  s.limiters();
  lap(Stage::limiters);
  s.edge_fluxes();
  lap(Stage::edge_fluxes);
  s.boundary_fluxes();
  lap(Stage::boundary_fluxes);
  s.unsteady_source();
  lap(Stage::unsteady_source);
  const double norm = s.residual_norm();
  lap(Stage::residual_norm);
  s.time_step();
  lap(Stage::time_step);
  s.sweep_forward();
  lap(Stage::sweep_forward);
  s.sweep_backward();
  lap(Stage::sweep_backward);
  s.update();
  lap(Stage::update);
  s.primitives();
  lap(Stage::primitives);
  return norm;
}

/// A tetrahedral box of (n + 1)^3 = `vertices` points; one grid is held at a time, so that the
/// memory counters see only its own.
const Problem& problem(std::int64_t vertices) {
  static std::unique_ptr<Problem> held;
  if (held && held->requested == vertices) return *held;
  held.reset();
  auto p = std::make_unique<Problem>();
  p->requested = vertices;
  p->peak_reset = bench::reset_peak_resident();
  p->rss_before = bench::resident_bytes();

  mesh::BoxSpec spec;
  const int n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(vertices)))) - 1;
  spec.cells = {n, n, n};
  spec.pattern = mesh::BoxPattern::tet;
  spec.perturbation = 0.1;
  p->mesh = mesh::make_box_mesh(spec);
  mesh::prepare_boundary(p->mesh, "bench_flow");
  mesh::renumber_rcm(p->mesh);
  p->rss_mesh = bench::resident_bytes();
  p->peak_mesh = bench::peak_resident_bytes();
  p->dual = mesh::build_median_dual(p->mesh);
  p->rss_dual = bench::resident_bytes();
  p->peak_dual = bench::peak_resident_bytes();
  p->geometry = flow::make_flow_geometry(
      p->mesh.points(), p->dual, [](const std::string&) { return flow::BoundaryKind::farfield; });
  p->rss_geometry = bench::resident_bytes();
  flow::SolverOptions o;
  o.second_order = true;
  o.gradient = flow::GradientKind::least_squares;
  o.limiter.kind = flow::LimiterKind::venkatakrishnan;
  o.residual.scheme = flow::FluxScheme::roe;
  o.implicit = flow::ImplicitScheme::lusgs;
  o.time = flow::TimeScheme::steady;
  p->solver = std::make_unique<flow::FlowSolver>(gas, p->geometry, freestream, o);
  p->rss_solver = bench::resident_bytes();
  p->peak = bench::peak_resident_bytes();

  // The timed loop calls the stages itself: check that they are iterate().
  p->initial = bump(p->mesh.points());
  p->solver->set_primitive(p->initial);
  p->solver->iterate();
  const std::vector<flow::State5> u(p->solver->conservative().begin(),
                                    p->solver->conservative().end());
  p->solver->set_primitive(p->initial);
  run_stages(*p->solver, nullptr);
  p->same_bits_as_iterate =
      std::memcmp(u.data(), p->solver->conservative().data(), u.size() * sizeof(u[0])) == 0;
  held = std::move(p);
  return *held;
}

/// Best wall time of one iteration (all stages) at 1 and at 2 threads, `pairs` of them run
/// alternately, so that both see the machine in the same state.
std::array<double, 2> interleaved_iteration_s(flow::FlowSolver& solver, int pairs) {
  std::array<double, 2> best{1e300, 1e300};
  for (int k = 0; k < pairs; ++k)
    for (int t = 1; t <= 2; ++t) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(t));
      const auto t0 = Clock::now();
      run_stages(solver, nullptr);
      best[t - 1] = std::min(best[t - 1], bench::seconds_since(t0));
    }
  return best;
}

void BM_FlowIteration(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(1));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  const Problem& p = problem(state.range(0));
  if (!p.same_bits_as_iterate) {
    state.SkipWithError("the stages called one by one differ from iterate()");
    return;
  }
  flow::FlowSolver& solver = *p.solver;
  solver.set_primitive(p.initial);
  std::array<double, Stage::count> seconds{};
  double norm = 0.0;
  for (auto _ : state) norm += run_stages(solver, seconds.data());
  benchmark::DoNotOptimize(norm);

  const double iterations = static_cast<double>(state.iterations());
  const double nv = static_cast<double>(p.geometry.vertex_count());
  double total = 0.0;
  for (double s : seconds) total += s;
  const double per_iteration = total / iterations;
  auto& c = state.counters;
  c["vertices"] = nv;
  c["edges"] = static_cast<double>(p.dual.edges.size());
  c["edge_colours"] = p.geometry.edge_colours.colour_count();
  c["vertex_colours"] = p.geometry.vertex_colours.colour_count();
  c["s_per_iteration"] = per_iteration;
  c["vertex_iterations_per_s"] = nv / per_iteration;

  // Traffic floor, whole iteration and per stage.
  const std::array<double, Stage::count> bytes = bench::iteration_traffic(p.geometry);
  // Measured now, beside this run: the copy bandwidth at this thread count (the host's memory
  // system is shared and its share changes over minutes).
  const double bw = bench::measure_copy_bandwidth(threads, 3);
  double all_bytes = 0.0;
  for (std::size_t k = 0; k < Stage::count; ++k) {
    const double stage_s = seconds[k] / iterations;
    c[std::string(bench::stage_names[k]) + "_s"] = stage_s;
    if (bytes[k] > 0)
      c[std::string(bench::stage_names[k]) + "_x_floor"] = stage_s / (bytes[k] / bw);
    all_bytes += bytes[k];
  }
  c["bytes_per_iteration"] = all_bytes;
  c["bytes_per_vertex_iteration"] = all_bytes / nv;
  c["bandwidth_bytes_per_s"] = bw;
  c["floor_s"] = all_bytes / bw;
  c["x_floor"] = per_iteration / (all_bytes / bw);

  // Memory per vertex.
  c["peak_rss_B_per_vertex"] = p.peak / nv;
  c["peak_growth_B_per_vertex"] = (p.peak - p.rss_before) / nv;
  c["peak_growth_mesh_B_per_vertex"] = (p.peak_mesh - p.rss_before) / nv;
  c["peak_growth_dual_B_per_vertex"] = (p.peak_dual - p.rss_before) / nv;
  c["mesh_B_per_vertex"] = (p.rss_mesh - p.rss_before) / nv;
  c["dual_B_per_vertex"] = (p.rss_dual - p.rss_mesh) / nv;
  c["geometry_B_per_vertex"] = (p.rss_geometry - p.rss_dual) / nv;
  c["solver_B_per_vertex"] = (p.rss_solver - p.rss_geometry) / nv;
  c["retained_B_per_vertex"] = (p.rss_solver - p.rss_before) / nv;
  c["peak_was_reset"] = p.peak_reset ? 1.0 : 0.0;

  // Parallel speed-up from alternate 1- and 2-thread iterations, and the second-core factor,
  // both measured now; the efficiency against 2 and against the measured factor.
  if (threads == 2) {
    const std::array<double, 2> best = interleaved_iteration_s(solver, 3);
    const double speedup = best[0] / best[1];
    const double factor = bench::measure_second_core_factor(3, &sink);
    c["interleaved_1_thread_s"] = best[0];
    c["interleaved_2_thread_s"] = best[1];
    c["speedup"] = speedup;
    c["second_core_factor"] = factor;
    c["efficiency_vs_ideal"] = speedup / 2.0;
    c["efficiency_vs_measured"] = speedup / factor;
  }
}
// (n + 1)^3 vertices: 47^3 = 103 823 and 67^3 = 300 763.
BENCHMARK(BM_FlowIteration)
    ->Args({103823, 1})
    ->Args({103823, 2})
    ->Args({300763, 1})
    ->Args({300763, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinWarmUpTime(0.2)
    ->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  // A fixed mmap threshold (glibc otherwise raises it after the first large free): every array
  // of 128 kB or more is mapped on allocation and unmapped on free, so that the resident-size
  // differences between the build steps are the bytes each step keeps.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
