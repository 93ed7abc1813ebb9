#pragma once
// The stage record of graph::StageGraph, shared by stage_graph.cpp and stage_graph_dot.cpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "graph/stage_graph.hpp"

namespace mtsflow::graph {

struct StageGraph::Stage {
  StageTiming timing;
  std::vector<After> after;
  StageGraph* inner = nullptr;  // the nested graph of a nested or repeat node
  bool repeat = false;
  std::int64_t runs = 0;  // repeat node: runs of the body in the last firing
  std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>> node;
};

}  // namespace mtsflow::graph
