#pragma once
// THE physical step t^n -> t^(n+1), written once for every run kind (docs/architecture.md). The
// participants of a run (moving grids, the flow, the modal structure, the rigid body, the
// recorders) add their stages to its phases; the phases run in this order, each after every
// stage of the last earlier phase that has stages, and the edges between them are named after the
// data they hand over:
//   begin     the participants keep their level-n states (dual time: U^n, V^n)
//   advance   structure (a sub-cycle of k small steps) and rigid body move to t^(n+1) with the
//             loads of t^n                                              -> "state_ready"
//   motion    each grid moves to t^(n+1) (prescribed, modal or 6-DOF)  -> "geometry_ready"
//   geometry  wall distance, overset assembly, the solver's cached metrics -> "metrics_ready"
//   flow      the pseudo-time loop (a repeat-until node, one branch per grid)
//                                                                          -> "flow_converged"
//   loads     per-body loads and generalized forces at t^(n+1)          -> "loads_ready"
//   record    history, ParaView series, checkpoint
// The structure and the rigid body lead: their integrators take the loads at the start of a
// step and extrapolate them to its middle, so the grids move to the exact structural and
// rigid-body positions at t^(n+1) and the loads computed at the end of the step are those of
// t^(n+1), the states every recorder sees. A strongly coupled step would put the advance and
// motion stages inside the flow's repeat node instead; the phases allow it.
#include <array>
#include <string>
#include <vector>

#include "graph/stage_graph.hpp"

namespace mtsflow::graph {

enum class Phase { begin, advance, motion, geometry, flow, loads, record };

inline constexpr int phase_count = 7;

/// The name of the data a phase hands to the next: "level_n_kept", "state_ready", ...
const char* phase_product(Phase phase);

class PhysicalStepGraph {
 public:
  PhysicalStepGraph();
  PhysicalStepGraph(const PhysicalStepGraph&) = delete;
  PhysicalStepGraph& operator=(const PhysicalStepGraph&) = delete;

  /// A stage of the step, known by the order it was added in (not a StageGraph id: the graph is
  /// built in phase order at the first run, whatever order the participants added their stages).
  using Handle = int;

  /// Adds a stage to a phase; it runs after every stage of the previous non-empty phase, and
  /// also after the stages in `after` (earlier stages of the same phase, say the motion of the
  /// grid whose wall distance it computes), the edge labelled `data`.
  Handle add(Phase phase, std::string name, StageGraph::Body body,
             const std::vector<Handle>& after = {}, std::string data = {});
  /// A nested graph as one stage of a phase (StageGraph::add_graph); `inner` outlives the step.
  Handle add_graph(Phase phase, std::string name, StageGraph& inner);
  /// A repeat-until node of a phase (StageGraph::add_repeat): the flow's pseudo-time loop, a
  /// sub-cycle; `body` outlives the step.
  Handle add_repeat(Phase phase, std::string name, StageGraph& body,
                    std::function<bool(std::int64_t)> until);

  /// Runs one physical step (the first call builds the graph; no stage may be added after it).
  void run();

  /// The graph (built on first use).
  const StageGraph& stages();
  /// The run count of a repeat node's last firing.
  std::int64_t repeat_count(Handle stage) const;
  bool empty(Phase phase) const;

 private:
  struct Spec {
    Phase phase;
    std::string name;
    StageGraph::Body body;
    StageGraph* inner = nullptr;
    std::function<bool(std::int64_t)> until;  ///< repeat nodes only
    std::vector<Handle> after;
    std::string data;
  };
  Handle push(Spec spec);
  void build();

  std::vector<Spec> specs_;
  std::vector<StageGraph::StageId> ids_;  ///< per handle, once built
  StageGraph graph_{"physical_step"};
  bool built_ = false;
};

}  // namespace mtsflow::graph
