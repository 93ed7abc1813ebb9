// `mtsflow run`: the one time loop of every run kind. The case names its participants (the flow
// on its grid, or moving grids without a flow; the wing's modal structure; the 6-DOF store); the
// run builds them, wires what they exchange (the structure's modes and the store's pose move the
// flow's grid, the flow's wall loads drive them), lets each add its stages to the one
// physical-step graph, and replays that graph once per physical step: a steady flow is a single
// step whose pseudo-time loop runs to convergence. History rows, snapshots and checkpoints are
// the graph's record phase.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>

#include "app/commands.hpp"
#include "app/flow_participant.hpp"
#include "app/grids.hpp"
#include "app/progress.hpp"
#include "app/report.hpp"
#include "app/structure_participant.hpp"
#include "engine/core/error.hpp"
#include "graph/physical_step_graph.hpp"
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

namespace {

/// The participants of case c, wired: the flow first (the others read its loads and move its
/// grid), then the moving grids of a run without a flow, the structure and the rigid body.
Participants make_participants(const io::Case& c, std::vector<PreparedGrid>& grids,
                               const coupling::Clock& clock, const std::filesystem::path& out) {
  Participants participants;
  FlowParticipant* flow = nullptr;
  if (c.flow) {
    if (c.flow->mode == io::FlowMode::steady && (c.structure || c.rigid))
      throw InputError(c.file.string() +
                       ": a steady [flow] runs on fixed grids, without [structure] or [rigid] "
                       "(the static aeroelastic solve is not available yet); use mode = "
                       "\"unsteady\" to couple them");
    if (c.structure && c.rigid)
      throw InputError(c.file.string() +
                       ": [flow] with both [structure] and [rigid] needs a grid for each (the "
                       "wing's deforming background and the store's moving near-body grid), which "
                       "overset assembly will join; it is not available yet");
    if (grids.size() > 1)
      spdlog::warn("[flow]: solving on grid '{}' only (overset assembly is not available yet)",
                   grids.front().grid.name);
    auto f = make_flow_participant(c, grids.front(), clock, out);
    flow = f.get();
    participants.push_back(std::move(f));
  } else if (!grids.empty()) {
    participants.push_back(make_grid_participant(std::move(grids), clock, out));
  }
  if (c.structure)
    participants.push_back(make_structure_participant(*c.structure, clock, out, flow));
  if (c.rigid) participants.push_back(make_rigid_participant(c, clock, out, flow));
  return participants;
}

}  // namespace

int run_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const std::filesystem::path out = output_folder(c, options);
  const bool steady = c.flow && c.flow->mode == io::FlowMode::steady;
  // One clock for the run: a steady flow is one step (its pseudo-time loop is the run).
  const std::int64_t steps = steady ? 1 : c.steps;
  coupling::Clock clock{0, 0.0, c.step_s};
  if (!steady)
    spdlog::info("case '{}': {} steps of {} s, output in {}", c.name, steps, c.step_s,
                 out.string());
  else
    spdlog::info("case '{}': steady flow, output in {}", c.name, out.string());

  std::vector<PreparedGrid> grids;
  if (!c.grids.empty()) {
    grids = build_grids(c, out / "mesh", {out / "cache", options.level});
    fmt::print("{}", grid_table(grids));
  }
  Participants participants = make_participants(c, grids, clock, out);
  for (const auto& p : participants) p->start();

  std::vector<io::Column> columns;
  for (const auto& p : participants)
    for (io::Column& col : p->columns()) columns.push_back(std::move(col));
  io::History history = io::History::create((out / "history.h5").string(), columns);
  bool per_step_history = true;
  for (const auto& p : participants)
    if (p->records_iterations()) {
      p->set_history(&history);
      per_step_history = false;
    }

  const auto append_history = [&] {
    if (!per_step_history) return;
    std::vector<double> row;
    for (const auto& p : participants) p->record(row);
    history.append(clock.step, clock.time_s, row);
  };
  const auto write_snapshots = [&] {
    for (const auto& p : participants) p->write_snapshot();
  };
  const auto write_checkpoint = [&] {
    io::CheckpointData data;
    data.integers["step"] = {clock.step};
    data.reals["time_s"] = {clock.time_s};
    data.strings["case"] = c.name;
    for (const auto& p : participants) p->checkpoint(data);
    io::write_checkpoint((out / "checkpoint.h5").string(), data);
  };

  graph::PhysicalStepGraph step;
  for (const auto& p : participants) p->add_stages(step);
  step.add(graph::Phase::record, "history", append_history);
  step.add(graph::Phase::record, "output", [&] {
    if (!steady && (clock.step % c.write_every_steps == 0 || clock.step == steps))
      write_snapshots();
  });
  step.add(graph::Phase::record, "checkpoint", [&] {
    const bool due = c.checkpoint_every_steps > 0 && clock.step % c.checkpoint_every_steps == 0;
    if (due || clock.step == steps) write_checkpoint();
  });

  append_history();
  if (!steady) write_snapshots();
  Progress progress("run", steps, "steps");
  try {
    for (clock.step = 1; clock.step <= steps; ++clock.step) {
      clock.time_s = steady ? 0.0 : static_cast<double>(clock.step) * c.step_s;
      step.run();
      if (!steady) progress.update(clock.step);
    }
  } catch (const RunError& e) {
    history.close();
    std::string what = e.what();
    for (const auto& p : participants) what = p->failed(what);
    throw RunError(what);
  }
  clock.step = steps;
  if (!steady) progress.finish();
  history.close();

  const std::string dot = step.stages().dot();
  std::ofstream(out / "step_graph.dot") << dot;
  if (!options.dump_graph.empty()) std::ofstream(options.dump_graph) << dot;
  fmt::print("{:<28} {:>8} {:>10}\n", "stage", "calls", "time s");
  for (const graph::StageTiming& t : step.stages().timings())
    fmt::print("{:<28} {:>8} {:>10.3f}\n", t.name, t.calls, t.seconds);
  for (const auto& p : participants) p->finish();
  spdlog::info("wrote {} and {}, checkpoint {}", history.path(), history.csv_path(),
               (out / "checkpoint.h5").string());
  return 0;
}

}  // namespace mtsflow::app
