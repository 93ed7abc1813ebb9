#pragma once
// A oneTBB flow graph of named, timed stages, built once and replayed every step (architecture
// pattern 7). Stages run as soon as the stages they depend on have finished; independent stages
// (say, the motion of two component grids) run concurrently. Every stage is timed and the graph
// can be dumped to Graphviz DOT.
#include <tbb/flow_graph.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mtsflow::graph {

struct StageTiming {
  std::string name;
  std::int64_t calls = 0;
  double seconds = 0.0;
};

class StageGraph {
 public:
  using Body = std::function<void()>;
  using StageId = int;

  explicit StageGraph(std::string name);
  StageGraph(const StageGraph&) = delete;
  StageGraph& operator=(const StageGraph&) = delete;
  ~StageGraph();

  /// Adds a stage that runs after every stage in `after` (ids returned by earlier calls).
  StageId add(std::string name, Body body, const std::vector<StageId>& after = {});

  /// Runs every stage once, in dependency order, and waits. An exception thrown by a stage is
  /// rethrown here after the graph has been reset, so the graph can be run again.
  void run();

  std::vector<StageTiming> timings() const;
  /// Graphviz DOT of the stages and their dependencies, each labelled with its total time.
  std::string dot() const;
  const std::string& name() const { return name_; }

 private:
  struct Stage;
  std::string name_;
  tbb::flow::graph graph_;
  tbb::flow::broadcast_node<tbb::flow::continue_msg> start_;
  std::vector<std::unique_ptr<Stage>> stages_;
};

}  // namespace mtsflow::graph
