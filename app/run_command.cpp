// `mtsflow run`: the time loop. Until the flow solver exists, a run moves each component grid
// with its prescribed motion, rebuilds its median-dual metrics at every physical step (as the ALE
// solver will), and records the geometric invariants (dual volume, closure, centroid) in the
// history, with ParaView snapshots and checkpoints. Each step is one replay of a timed flow graph.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "app/commands.hpp"
#include "app/grids.hpp"
#include "app/progress.hpp"
#include "app/report.hpp"
#include "engine/core/error.hpp"
#include "engine/motion/rigid_motion.hpp"
#include "graph/stage_graph.hpp"
#include "io/case/case.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtu_writer.hpp"

namespace mtsflow::app {

std::filesystem::path output_folder(const io::Case& c, const GlobalOptions& options);

namespace {

struct GridState {
  std::vector<Vec3> x0;  ///< vertex positions at t = 0
  double volume = 0.0, closure = 0.0;
  Vec3 centroid;
};

void measure(const PreparedGrid& g, GridState& s) {
  s.volume = 0.0;
  Vec3 moment;
  const mesh::Mesh& m = g.grid.mesh;
  for (mesh::Index v = 0; v < m.point_count(); ++v) {  // serial: same bits on any thread count
    s.volume += g.dual.volume[v];
    moment += g.dual.volume[v] * m.point(v);
  }
  s.centroid = (1.0 / s.volume) * moment;
  s.closure = mesh::max_closure_error(m, g.dual);
}

std::vector<double> grid_velocity(const PreparedGrid& g, double time_s) {
  const mesh::Mesh& m = g.grid.mesh;
  std::vector<double> w(3 * static_cast<std::size_t>(m.point_count()), 0.0);
  if (g.grid.motion != mesh::MotionKind::rigid) return w;
  const mesh::RigidMotion& r = g.grid.rigid;
  const Vec3 c = r.centre_m + time_s * r.velocity_m_per_s;
  for (mesh::Index v = 0; v < m.point_count(); ++v) {
    const Vec3 u = r.velocity_m_per_s + cross(r.angular_velocity_rad_per_s, m.point(v) - c);
    w[3 * v] = u.x;
    w[3 * v + 1] = u.y;
    w[3 * v + 2] = u.z;
  }
  return w;
}

}  // namespace

int run_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const std::filesystem::path out = output_folder(c, options);
  spdlog::info("case '{}': {} steps of {} s, output in {}", c.name, c.steps, c.step_s,
               out.string());
  std::vector<PreparedGrid> grids = build_grids(c, out / "mesh");
  fmt::print("{}", grid_table(grids));

  std::vector<GridState> state(grids.size());
  std::vector<io::Column> columns;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const auto& m = grids[k].grid.mesh;
    state[k].x0.assign(m.points().begin(), m.points().end());
    measure(grids[k], state[k]);
    const std::string& n = grids[k].grid.name;
    for (const char* axis : {"x", "y", "z"}) columns.push_back({n + ".centroid_" + axis, "m"});
    columns.push_back({n + ".dual_volume", "m^3"});
    columns.push_back({n + ".closure_error", "1"});
  }

  std::int64_t step = 0;
  double time_s = 0.0;
  io::History history = io::History::create((out / "history.h5").string(), columns);
  io::PvdSeries pvd(out / "solution.pvd");

  auto write_snapshot = [&] {
    for (std::size_t k = 0; k < grids.size(); ++k) {
      const std::vector<double> w = grid_velocity(grids[k], time_s);
      const io::Field fields[] = {{"dual_volume", 1, grids[k].dual.volume},
                                  {"grid_velocity", 3, w}};
      const auto file = out / "solution" / fmt::format("{}_{:06d}.vtu", grids[k].grid.name, step);
      io::write_vtu(file, grids[k].grid.mesh, fields);
      pvd.add(time_s, static_cast<int>(k), file, grids[k].grid.name);
    }
    pvd.write();
  };
  auto append_history = [&] {
    std::vector<double> row;
    for (const GridState& s : state)
      row.insert(row.end(), {s.centroid.x, s.centroid.y, s.centroid.z, s.volume, s.closure});
    history.append(step, time_s, row);
  };
  auto write_checkpoint = [&] {
    io::CheckpointData data;
    data.integers["step"] = {step};
    data.reals["time_s"] = {time_s};
    data.strings["case"] = c.name;
    for (const PreparedGrid& g : grids) {
      std::vector<double> x;
      x.reserve(3 * g.grid.mesh.points().size());
      for (const Vec3& p : g.grid.mesh.points()) x.insert(x.end(), {p.x, p.y, p.z});
      data.reals["grids/" + g.grid.name + "/points"] = std::move(x);
    }
    io::write_checkpoint((out / "checkpoint.h5").string(), data);
  };

  // The physical step: move each grid, rebuild its metrics, then record.
  graph::StageGraph g("physical step");
  std::vector<graph::StageGraph::StageId> measured;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    PreparedGrid& pg = grids[k];
    if (pg.grid.motion != mesh::MotionKind::rigid) continue;
    const auto move = g.add("move " + pg.grid.name, [&, k] {
      motion::apply_rigid_motion(grids[k].grid.rigid, state[k].x0, time_s,
                                 grids[k].grid.mesh.points());
    });
    measured.push_back(g.add("metrics " + pg.grid.name,
                             [&, k] {
                               grids[k].dual = mesh::build_median_dual(grids[k].grid.mesh);
                               measure(grids[k], state[k]);
                             },
                             {move}));
  }
  g.add("history", append_history, measured);
  g.add(
      "output",
      [&] {
        if (step % c.write_every_steps == 0 || step == c.steps) write_snapshot();
      },
      measured);
  g.add(
      "checkpoint",
      [&] {
        const bool due = c.checkpoint_every_steps > 0 && step % c.checkpoint_every_steps == 0;
        if (due || step == c.steps) write_checkpoint();
      },
      measured);

  append_history();
  write_snapshot();
  Progress progress("run", c.steps, "steps");
  for (step = 1; step <= c.steps; ++step) {
    time_s = static_cast<double>(step) * c.step_s;
    g.run();
    for (std::size_t k = 0; k < grids.size(); ++k)
      if (!(state[k].closure < 1e-10))
        throw RunError(
            fmt::format("step {}: grid '{}' lost closure of its control volumes "
                        "(error {:.3e})",
                        step, grids[k].grid.name, state[k].closure));
    progress.update(step);
  }
  progress.finish();
  history.close();

  std::ofstream(out / "step_graph.dot") << g.dot();
  fmt::print("{:<28} {:>8} {:>10}\n", "stage", "calls", "time s");
  for (const graph::StageTiming& t : g.timings())
    fmt::print("{:<28} {:>8} {:>10.3f}\n", t.name, t.calls, t.seconds);
  for (std::size_t k = 0; k < grids.size(); ++k)
    fmt::print("grid '{}': centroid ({:.6f}, {:.6f}, {:.6f}) m, dual volume {:.12e} m^3\n",
               grids[k].grid.name, state[k].centroid.x, state[k].centroid.y, state[k].centroid.z,
               state[k].volume);
  spdlog::info("wrote {}, {} and {}", pvd.path().string(), history.path(),
               (out / "checkpoint.h5").string());
  return 0;
}

}  // namespace mtsflow::app
