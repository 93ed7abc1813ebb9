#pragma once
// One participant of a run: moving grids, the flow, the wing's modal structure, the 6-DOF store.
// The run asks each for its history columns, lets it add its stages to the phases of the one
// physical-step graph (graph/physical_step_graph.hpp), and calls it to record, write snapshots
// and checkpoints, report a failure and finish. Virtual calls happen once per stage, never in an
// inner loop. Participants that exchange data (loads, positions) are wired by the run when it
// builds them (app/run_command.cpp), not through this interface.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/coupling/time_scales.hpp"
#include "graph/physical_step_graph.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"

namespace mtsflow::app {

class Participant {
 public:
  virtual ~Participant() = default;
  virtual std::vector<io::Column> columns() const { return {}; }
  /// Appends this participant's values of the current step, in column order.
  virtual void record(std::vector<double>& /*row*/) const {}
  /// Adds the participant's stages to the physical step.
  virtual void add_stages(graph::PhysicalStepGraph& step) = 0;
  /// Before the first step, in the order the participants were built: the initial state and
  /// the loads of t = 0.
  virtual void start() {}
  /// Writes ParaView snapshots of the current step (optional).
  virtual void write_snapshot() {}
  virtual void checkpoint(io::CheckpointData& /*data*/) const {}
  /// A steady flow writes one history row per pseudo-time iteration: it takes the history and
  /// the run writes none per physical step.
  virtual bool records_iterations() const { return false; }
  virtual void set_history(io::History* /*history*/) {}
  /// A step failed with `what`: writes what helps to find the cause and returns the message to
  /// report (what, with the participant's additions).
  virtual std::string failed(const std::string& what) { return what; }
  /// After the last step: plots, reports, summaries.
  virtual void finish() {}
};

using Participants = std::vector<std::unique_ptr<Participant>>;

/// Runs tools/plot_history.py; a missing Python or matplotlib is a warning, not a failure.
void plot_history(const std::filesystem::path& csv, const std::vector<std::string>& columns,
                  const std::filesystem::path& png, const std::filesystem::path& spectrum_png,
                  const std::string& title);

}  // namespace mtsflow::app
