#pragma once
// A oneTBB flow graph of named, timed stages, built once and replayed every step (architecture
// pattern 7). Stages run as soon as the stages they depend on have finished; independent stages
// (say, the motion of two component grids) run concurrently. A stage can also be a whole graph
// (a nested-graph node) or a loop over one (a repeat-until node), so that the pseudo-time
// iterations or a structure sub-cycle are nodes of the physical step. Every stage is timed and
// the graph can be dumped to Graphviz DOT.
#include <tbb/flow_graph.h>
#include <tbb/task_group.h>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mtsflow::graph {

struct StageTiming {
  std::string name;
  std::int64_t calls = 0;
  double seconds = 0.0;
};

/// A dependency on an earlier stage of the same graph, labelled with the data it hands over
/// ("geometry_ready", "loads_ready"); the label is the DOT edge label. Implicit from a stage id,
/// so `{a, b}` lists two unlabelled dependencies and `{{a, "loads_ready"}}` one labelled one.
struct After {
  int stage;  // a StageGraph::StageId
  std::string data;
  After(int stage_id, std::string data_name = {})  // implicit on purpose
      : stage(stage_id), data(std::move(data_name)) {}
};

class StageGraph {
 public:
  using Body = std::function<void()>;
  using StageId = int;

  explicit StageGraph(std::string name);
  StageGraph(const StageGraph&) = delete;
  StageGraph& operator=(const StageGraph&) = delete;
  ~StageGraph();

  /// A plain stage after every stage in `after` (ids returned by earlier calls on this graph).
  StageId add(std::string name, Body body, const std::vector<After>& after = {});

  /// A nested-graph node: each time it fires it runs `inner` once (all inner stages, in their
  /// dependency order) and waits. `inner` must outlive this graph and can be nested in one node
  /// of one graph only. Timed as one stage here; the inner stages keep their own timings.
  StageId add_graph(std::string name, StageGraph& inner, const std::vector<After>& after = {});

  /// A repeat-until node: each time it fires it runs `body` once, then calls until(k) with k the
  /// number of runs of body in this firing so far (1, 2, ...), and runs body again while until
  /// returns false. (The caller's predicate holds any iteration cap.) Timed as one stage; the
  /// last firing's run count is repeat_count(id); total runs are in the timing's calls of the
  /// inner stages. `body` is nested as by add_graph.
  StageId add_repeat(std::string name, StageGraph& body, std::function<bool(std::int64_t)> until,
                     const std::vector<After>& after = {});

  /// Runs of the body in the last firing of repeat node `id` (0 before the first); throws
  /// std::invalid_argument when `id` is not a repeat node of this graph.
  std::int64_t repeat_count(StageId id) const;

  /// Runs every stage once, in dependency order, and waits. An exception thrown by a stage, or
  /// by a stage of a nested graph at any depth, is rethrown here after every graph involved has
  /// been reset, so the graphs can be run again.
  void run();

  /// This graph's own stages (a nested or repeat node counts as one stage).
  std::vector<StageTiming> timings() const;
  /// Every stage of this graph and, recursively, of its nested graphs, depth first (each node
  /// followed by its inner stages). Names are paths: this graph's name, then the names of the
  /// nested nodes, then the stage's, joined by '/' ("physical step/pseudo_time/wing.gradients");
  /// the inner graphs' own names do not appear.
  std::vector<StageTiming> all_timings() const;
  /// Graphviz DOT of the stages and their dependencies, each labelled with its calls and total
  /// time: nested graphs are clusters holding their stages, a repeat node's cluster is labelled
  /// as a loop with its last run count and has dashed back edges from the body's last stages to
  /// its first; edges carry After::data as their label.
  std::string dot() const;
  const std::string& name() const { return name_; }

 private:
  struct Stage;
  struct ArenaJoin {
    ArenaJoin();
  };
  StageId add_stage(std::unique_ptr<Stage> stage, Body body);
  void check_after(const std::string& stage, const std::vector<After>& after) const;
  void adopt(StageGraph& inner, const std::string& stage);
  bool cancelling() const;
  void collect(const std::string& prefix, std::vector<StageTiming>& out) const;
  void write_dot(std::ostream& os, const std::string& prefix, const std::string& indent) const;
  std::string first_node(std::size_t k, const std::string& prefix, std::string* cluster) const;
  std::string last_node(std::size_t k, const std::string& prefix, std::string* cluster) const;

  std::string name_;
  ArenaJoin arena_join_;  // before graph_: the graph attaches to the constructing thread's arena
  // Isolated: a graph is cancelled only by its own stages' errors, which nodes of enclosing graphs
  // rethrow (mutable: TBB's is_group_execution_cancelled() is not const).
  mutable tbb::task_group_context context_{tbb::task_group_context::isolated};
  tbb::flow::graph graph_{context_};
  tbb::flow::broadcast_node<tbb::flow::continue_msg> start_{graph_};
  std::vector<std::unique_ptr<Stage>> stages_;
  StageGraph* parent_ = nullptr;  // the graph this one is nested in, if any
};

static_assert(std::is_same_v<decltype(After::stage), StageGraph::StageId>);

}  // namespace mtsflow::graph
