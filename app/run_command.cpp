// `mtsflow run`: the time loop. The case's modules (moving component grids, the wing's modal
// structure, the 6-DOF store) each add their stages to one flow graph that every physical step
// replays; then the history row is appended, snapshots and checkpoints are written when due.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>

#include "app/commands.hpp"
#include "app/flow_run.hpp"
#include "app/grids.hpp"
#include "app/progress.hpp"
#include "app/report.hpp"
#include "app/run_module.hpp"
#include "engine/core/error.hpp"
#include "io/case/case.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"

namespace mtsflow::app {

std::filesystem::path output_folder(const io::Case& c, const GlobalOptions& options);

void plot_history(const std::filesystem::path& csv, const std::vector<std::string>& columns,
                  const std::filesystem::path& png, const std::filesystem::path& spectrum_png,
                  const std::string& title) {
  std::string cmd = fmt::format("/usr/bin/python3 '{}/tools/plot_history.py' '{}' --out '{}'",
                                MTSFLOW_SOURCE_DIR, csv.string(), png.string());
  cmd += " --columns";
  for (const std::string& c : columns) cmd += " '" + c + "'";
  if (!spectrum_png.empty())
    cmd += fmt::format(" --spectrum '{}' --max-frequency-hz 200", spectrum_png.string());
  cmd += fmt::format(" --title '{}'", title);
  if (std::system(cmd.c_str()) != 0) {
    spdlog::warn("could not plot {} (needs /usr/bin/python3 with python3-matplotlib): {}",
                 png.string(), cmd);
    return;
  }
  spdlog::info("plotted {}{}", png.string(), spectrum_png.empty() ? "" : " and its spectrum");
}

int run_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const std::filesystem::path out = output_folder(c, options);
  spdlog::info("case '{}': {} steps of {} s, output in {}", c.name, c.steps, c.step_s,
               out.string());
  RunClock clock{0, 0.0, c.step_s};

  std::vector<std::unique_ptr<RunModule>> modules;
  if (c.flow) {
    if (c.structure || c.rigid)
      throw InputError(c.file.string() +
                       ": a steady [flow] runs alone (without [structure] "
                       "or [rigid]); the coupled schedule comes later");
    std::vector<PreparedGrid> grids = build_grids(c, out / "mesh", {out / "cache", options.level});
    fmt::print("{}", grid_table(grids));
    if (c.flow->mode == "unsteady") return unsteady_flow_run(c, grids, out, options.dump_graph);
    return steady_flow_run(c, grids, out, options.dump_graph);
  }
  if (!c.grids.empty()) {
    std::vector<PreparedGrid> grids = build_grids(c, out / "mesh", {out / "cache", options.level});
    fmt::print("{}", grid_table(grids));
    modules.push_back(make_grid_module(std::move(grids), clock, out));
  }
  if (c.structure) modules.push_back(make_structure_module(*c.structure, clock, out));
  if (c.rigid) modules.push_back(make_rigid_module(c, clock, out));

  std::vector<io::Column> columns;
  for (const auto& m : modules)
    for (io::Column& col : m->columns()) columns.push_back(std::move(col));
  io::History history = io::History::create((out / "history.h5").string(), columns);

  auto append_history = [&] {
    std::vector<double> row;
    for (const auto& m : modules) m->record(row);
    history.append(clock.step, clock.time_s, row);
  };
  auto write_snapshots = [&] {
    for (const auto& m : modules) m->write_snapshot();
  };
  auto write_checkpoint = [&] {
    io::CheckpointData data;
    data.integers["step"] = {clock.step};
    data.reals["time_s"] = {clock.time_s};
    data.strings["case"] = c.name;
    for (const auto& m : modules) m->checkpoint(data);
    io::write_checkpoint((out / "checkpoint.h5").string(), data);
  };

  // The physical step: each module's stages, then record and write.
  graph::StageGraph g("physical step");
  std::vector<graph::After> advanced;
  for (const auto& m : modules)
    for (auto id : m->add_stages(g)) advanced.push_back(id);
  g.add("history", append_history, advanced);
  g.add(
      "output",
      [&] {
        if (clock.step % c.write_every_steps == 0 || clock.step == c.steps) write_snapshots();
      },
      advanced);
  g.add(
      "checkpoint",
      [&] {
        const bool due = c.checkpoint_every_steps > 0 && clock.step % c.checkpoint_every_steps == 0;
        if (due || clock.step == c.steps) write_checkpoint();
      },
      advanced);

  append_history();
  write_snapshots();
  Progress progress("run", c.steps, "steps");
  for (clock.step = 1; clock.step <= c.steps; ++clock.step) {
    clock.time_s = static_cast<double>(clock.step) * c.step_s;
    g.run();
    progress.update(clock.step);
  }
  clock.step = c.steps;
  progress.finish();
  history.close();

  std::ofstream(options.dump_graph.empty() ? out / "step_graph.dot" : options.dump_graph)
      << g.dot();
  fmt::print("{:<28} {:>8} {:>10}\n", "stage", "calls", "time s");
  for (const graph::StageTiming& t : g.timings())
    fmt::print("{:<28} {:>8} {:>10.3f}\n", t.name, t.calls, t.seconds);
  for (const auto& m : modules) m->finish();
  spdlog::info("wrote {} and {}, checkpoint {}", history.path(), history.csv_path(),
               (out / "checkpoint.h5").string());
  return 0;
}

}  // namespace mtsflow::app
