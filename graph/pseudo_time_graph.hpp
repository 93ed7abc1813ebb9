#pragma once
// The pseudo-time iteration of the flow solver as a oneTBB flow graph, built once and replayed
// every iteration (docs/architecture.md): per component grid a chain of timed stages
//   gradients -> limiters -> edge_fluxes -> boundary_fluxes -> viscous_fluxes -> unsteady_source ->
//   volume_sources -> strong_conditions -> residual_norm ->
//   time_step -> sweep_forward -> sweep_backward -> update -> primitives ->
//   turbulence_residual -> turbulence_update (no-ops without a turbulence model),
// the grids' chains independent branches that run concurrently. Each stage is coarse (a loop
// over a whole grid, parallel inside), and the iteration's result is bitwise that of
// FlowSolver::iterate.
#include <memory>
#include <string>
#include <vector>

#include "engine/flow/flow_solver.hpp"
#include "graph/stage_graph.hpp"

namespace mtsflow::graph {

class PseudoTimeGraph {
 public:
  struct Grid {
    std::string name;
    flow::FlowSolver* solver;
  };
  explicit PseudoTimeGraph(std::vector<Grid> grids);

  /// One pseudo-time iteration of every grid; the residual norm of each grid (as iterate()).
  const std::vector<double>& run();

  const StageGraph& stages() const { return graph_; }
  /// The iteration's graph, to nest in a loop (a repeat-until node).
  StageGraph& stages() { return graph_; }
  /// The residual norms of the last iteration, one per grid.
  const std::vector<double>& norms() const { return norms_; }

 private:
  std::vector<Grid> grids_;
  std::vector<double> norms_;
  StageGraph graph_{"pseudo_time"};
};

}  // namespace mtsflow::graph
