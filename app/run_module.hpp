#pragma once
// One physics module of a run (moving grids, the wing's modal structure, the 6-DOF store). The run
// asks each module for its history columns, lets it add its stages to the step graph, and calls it
// to record, write snapshots and checkpoints and finish. Virtual calls happen once per stage, not
// in inner loops.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/grids.hpp"
#include "graph/stage_graph.hpp"
#include "io/case/case.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"

namespace mtsflow::app {

/// The step being computed; stages read it, only the time loop writes it.
struct RunClock {
  std::int64_t step = 0;
  double time_s = 0.0;
  double step_s = 0.0;
};

class RunModule {
 public:
  virtual ~RunModule() = default;
  virtual std::vector<io::Column> columns() const = 0;
  /// Appends this module's values of the current step, in column order.
  virtual void record(std::vector<double>& row) const = 0;
  /// Adds the module's stages; returns those after which its state belongs to the current step.
  virtual std::vector<graph::StageGraph::StageId> add_stages(graph::StageGraph& g) = 0;
  /// Writes ParaView snapshots of the current step (optional).
  virtual void write_snapshot() {}
  virtual void checkpoint(io::CheckpointData& /*data*/) const {}
  /// After the last step: plots, summaries.
  virtual void finish() {}
};

/// Modules write their ParaView series and plots into the output folder `out`.
std::unique_ptr<RunModule> make_grid_module(std::vector<PreparedGrid> grids, const RunClock& clock,
                                            const std::filesystem::path& out);
std::unique_ptr<RunModule> make_structure_module(const io::StructureSpec& spec,
                                                 const RunClock& clock,
                                                 const std::filesystem::path& out);
std::unique_ptr<RunModule> make_rigid_module(const io::Case& c, const RunClock& clock,
                                             const std::filesystem::path& out);

/// Runs tools/plot_history.py; a missing Python or matplotlib is a warning, not a failure.
void plot_history(const std::filesystem::path& csv, const std::vector<std::string>& columns,
                  const std::filesystem::path& png, const std::filesystem::path& spectrum_png,
                  const std::string& title);

}  // namespace mtsflow::app
