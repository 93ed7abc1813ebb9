// Exact wall distance (engine/motion/wall_distance) on the medium reference grids: the wing in
// the background grid and the store in its near-body grid (io/geometry, read from the grid cache
// or generated into it on the first run), walls = the "wing" and "store" markers of both,
// queries = every vertex of both grids.
//   BM_WallBuild/{update mode}/{threads}      building the hierarchy (0 = refit, 1 = rebuild)
//   BM_WallQuery/{mode}/{threads}             all distances with the tree built for that update
//                                             mode; distances per second, closest-point
//                                             evaluations and box rejections per query
//   BM_WallUpdate/{mode}/{drop mm}/{threads}  the store grid falls by `drop` and pitches
//                                             nose-down by 10 degrees per metre of drop about
//                                             its centre of mass: update() (refit or rebuild),
//                                             then every distance again; each part timed
// Checked at set-up: 1 and 2 threads give the same bits, and a sample of points equals a
// brute-force loop over all wall triangles. Run on an otherwise idle machine:
//   build/<preset>/bench/bench_wall_distance --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true --benchmark_out=bench/results/wall_distance.json
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "bench/machine_probe.hpp"
#include "engine/motion/closest_point.hpp"
#include "engine/motion/rigid_motion.hpp"
#include "engine/motion/wall_distance.hpp"
#include "io/geometry/grids.hpp"

namespace {

using namespace mtsflow;
using Clock = std::chrono::steady_clock;

double sink = 0.0;  // keeps the machine probe's loops alive

struct Problem {
  geometry::ReferenceGeometry geometry;
  mesh::Mesh background, store;
  motion::WallSurface wall;
  std::size_t wing_points = 0;  ///< wall points before the store's
  std::vector<Vec3> queries;    ///< background vertices, then store vertices
  std::size_t background_vertices = 0;
  std::size_t slivers = 0;  ///< wall triangles that take the long-double path
  double read_s = 0.0;
  double tree_bytes = 0.0;  ///< resident growth while the first WallDistance was built
  bool same_bits_1_2_threads = false;
  bool sample_equals_brute_force = false;
};

geometry::ReferenceGeometry reference_geometry() {
  geometry::ReferenceGeometry g;
  g.wing.section_file =
      std::filesystem::path(MTSFLOW_SOURCE_DIR) / "data/agard445/naca65a004_half_thickness.csv";
  return g;
}

std::vector<double> all_distances(const motion::WallDistance& wd, std::span<const Vec3> q) {
  std::vector<double> d(q.size());
  wd.compute(q, d);
  return d;
}

const Problem& problem() {
  static std::unique_ptr<Problem> held;
  if (held) return *held;
  auto p = std::make_unique<Problem>();
  p->geometry = reference_geometry();
  const auto t0 = Clock::now();
  const std::filesystem::path cache = MTSFLOW_BENCH_GRID_CACHE;
  p->background = geometry::cached_grid(geometry::GridKind::background, p->geometry,
                                        geometry::MeshLevel::medium, cache)
                      .mesh;
  p->store = geometry::cached_grid(geometry::GridKind::store, p->geometry,
                                   geometry::MeshLevel::medium, cache)
                 .mesh;
  p->read_s = bench::seconds_since(t0);
  motion::append_wall(p->background, "wing", p->wall);
  p->wing_points = p->wall.points_m.size();
  motion::append_wall(p->store, "store", p->wall);
  for (const auto& t : p->wall.triangles)
    p->slivers += motion::detail::is_sliver(p->wall.points_m[t[0]], p->wall.points_m[t[1]],
                                            p->wall.points_m[t[2]]);
  p->queries.assign(p->background.points().begin(), p->background.points().end());
  p->background_vertices = p->queries.size();
  p->queries.insert(p->queries.end(), p->store.points().begin(), p->store.points().end());

  // Same bits on 1 and 2 threads.
  const double rss_before = bench::resident_bytes();
  const motion::WallDistance wd(p->wall);
  p->tree_bytes = bench::resident_bytes() - rss_before;
  std::vector<double> d1, d2;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    d1 = all_distances(wd, p->queries);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    d2 = all_distances(wd, p->queries);
  }
  p->same_bits_1_2_threads = std::memcmp(d1.data(), d2.data(), d1.size() * sizeof(double)) == 0;
  // Every 997th vertex against all wall triangles.
  p->sample_equals_brute_force = true;
  for (std::size_t i = 0; i < p->queries.size(); i += 997) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : p->wall.triangles) {
      const Vec3 e = p->queries[i] - motion::closest_point_on_triangle(
                                         p->queries[i], p->wall.points_m[t[0]],
                                         p->wall.points_m[t[1]], p->wall.points_m[t[2]]);
      best = std::min(best, dot(e, e));
    }
    if (std::sqrt(best) != d1[i]) p->sample_equals_brute_force = false;
  }
  held = std::move(p);
  return *held;
}

void common_counters(benchmark::State& state, const Problem& p) {
  auto& c = state.counters;
  c["queries"] = static_cast<double>(p.queries.size());
  c["wall_triangles"] = static_cast<double>(p.wall.triangles.size());
  c["wall_points"] = static_cast<double>(p.wall.points_m.size());
  c["sliver_triangles"] = static_cast<double>(p.slivers);
  c["tree_rss_B_per_triangle"] = p.tree_bytes / static_cast<double>(p.wall.triangles.size());
  c["same_bits_1_2_threads"] = p.same_bits_1_2_threads ? 1.0 : 0.0;
  c["sample_equals_brute_force"] = p.sample_equals_brute_force ? 1.0 : 0.0;
}

motion::WallDistanceOptions options(std::int64_t mode) {
  return {mode == 0 ? motion::BvhUpdate::refit : motion::BvhUpdate::rebuild, {}};
}

void BM_WallBuild(benchmark::State& state) {
  const Problem& p = problem();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(1)));
  for (auto _ : state) {
    const motion::WallDistance wd(p.wall, options(state.range(0)));
    benchmark::DoNotOptimize(&wd);
  }
  common_counters(state, p);
}
BENCHMARK(BM_WallBuild)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WallQuery(benchmark::State& state) {
  const Problem& p = problem();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(1)));
  const motion::WallDistance wd(p.wall, options(state.range(0)));
  std::vector<double> d(p.queries.size());
  motion::WallQueryStats stats;
  for (auto _ : state) {
    stats = wd.compute(p.queries, d);
    benchmark::DoNotOptimize(d.data());
  }
  common_counters(state, p);
  auto& c = state.counters;
  const double n = static_cast<double>(p.queries.size());
  c["distances_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  c["triangle_tests_per_query"] = static_cast<double>(stats.triangle_tests) / n;
  c["box_rejections_per_query"] = static_cast<double>(stats.box_rejections) / n;
  // The speed-up from alternate 1- and 2-thread sweeps (best of 3 each), which see the
  // machine in the same state (the host's share of the VM drifts over minutes).
  if (state.range(1) == 2) {
    double best[2] = {1e300, 1e300};
    for (int k = 0; k < 3; ++k)
      for (int t = 1; t <= 2; ++t) {
        tbb::global_control alternate(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(t));
        const auto t0 = Clock::now();
        wd.compute(p.queries, d);
        best[t - 1] = std::min(best[t - 1], bench::seconds_since(t0));
      }
    c["interleaved_1_thread_s"] = best[0];
    c["interleaved_2_thread_s"] = best[1];
    c["speedup"] = best[0] / best[1];
    c["second_core_factor"] = bench::measure_second_core_factor(3, &sink);
  }
}
BENCHMARK(BM_WallQuery)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The store's wall points and vertices after a fall of `drop_m` and a nose-down pitch.
struct Moved {
  std::vector<Vec3> wall, queries;
};
Moved moved(const Problem& p, double drop_m) {
  const geometry::StoreSpec& s = p.geometry.store;
  const Vec3 centre = s.nose_position_m + Vec3{s.centre_of_mass_from_nose_m, 0.0, 0.0};
  const double pitch_rad = 10.0 * drop_m * std::numbers::pi / 180.0;  // 10 degrees per metre
  const Vec3 phi{0.0, -pitch_rad, 0.0};  // about -y: the nose (upstream, -x) goes down
  const auto move = [&](const Vec3& x) {
    return centre + Vec3{0.0, 0.0, -drop_m} + motion::rotate(phi, x - centre);
  };
  Moved m{p.wall.points_m, p.queries};
  for (std::size_t k = p.wing_points; k < m.wall.size(); ++k) m.wall[k] = move(m.wall[k]);
  for (std::size_t k = p.background_vertices; k < m.queries.size(); ++k)
    m.queries[k] = move(m.queries[k]);
  return m;
}

void BM_WallUpdate(benchmark::State& state) {
  const Problem& p = problem();
  const double drop_m = static_cast<double>(state.range(1)) * 1e-3;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(2)));
  const Moved m = moved(p, drop_m);
  motion::WallDistance wd(p.wall, options(state.range(0)));
  std::vector<double> d(p.queries.size());
  double update_s = 0.0, requery_s = 0.0, restore_s = 0.0;
  motion::WallQueryStats stats;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    wd.update(m.wall);
    const auto t1 = Clock::now();
    stats = wd.compute(m.queries, d);
    const auto t2 = Clock::now();
    update_s += std::chrono::duration<double>(t1 - t0).count();
    requery_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
    // Back to the starting position (not part of the measured time).
    const auto t3 = Clock::now();
    wd.update(p.wall.points_m);
    restore_s += bench::seconds_since(t3);
  }
  // The moved answer equals a fresh tree's (the same bits whatever the tree).
  wd.update(m.wall);
  const std::vector<double> after = all_distances(wd, m.queries);
  const std::vector<double> fresh =
      all_distances(motion::WallDistance(m.wall, p.wall.triangles), m.queries);
  common_counters(state, p);
  const double n = static_cast<double>(state.iterations());
  auto& c = state.counters;
  c["update_s"] = update_s / n;
  c["requery_s"] = requery_s / n;
  c["restore_s"] = restore_s / n;
  c["triangle_tests_per_query"] =
      static_cast<double>(stats.triangle_tests) / static_cast<double>(p.queries.size());
  c["box_rejections_per_query"] =
      static_cast<double>(stats.box_rejections) / static_cast<double>(p.queries.size());
  c["same_as_fresh_tree"] =
      std::memcmp(after.data(), fresh.data(), after.size() * sizeof(double)) == 0 ? 1.0 : 0.0;
}
BENCHMARK(BM_WallUpdate)
    ->ArgsProduct({{0, 1}, {10, 500}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
