#include "graph/stage_graph.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>

namespace mtsflow::graph {

struct StageGraph::Stage {
  StageTiming timing;
  std::vector<StageId> after;
  std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>> node;
};

StageGraph::StageGraph(std::string name) : name_(std::move(name)), start_(graph_) {}

StageGraph::~StageGraph() = default;

StageGraph::StageId StageGraph::add(std::string name, Body body,
                                    const std::vector<StageId>& after) {
  auto stage = std::make_unique<Stage>();
  stage->timing.name = std::move(name);
  stage->after = after;
  Stage* s = stage.get();
  stage->node = std::make_unique<tbb::flow::continue_node<tbb::flow::continue_msg>>(
      graph_, [s, body = std::move(body)](const tbb::flow::continue_msg&) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        s->timing.seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++s->timing.calls;
      });
  if (after.empty()) {
    tbb::flow::make_edge(start_, *stage->node);
  } else {
    for (StageId a : after) {
      if (a < 0 || a >= static_cast<StageId>(stages_.size()))
        throw std::invalid_argument("StageGraph::add: stage '" + s->timing.name +
                                    "' depends on an unknown stage");
      tbb::flow::make_edge(*stages_[a]->node, *stage->node);
    }
  }
  stages_.push_back(std::move(stage));
  return static_cast<StageId>(stages_.size()) - 1;
}

void StageGraph::run() {
  start_.try_put(tbb::flow::continue_msg());
  try {
    graph_.wait_for_all();
  } catch (...) {
    graph_.reset();
    throw;
  }
}

std::vector<StageTiming> StageGraph::timings() const {
  std::vector<StageTiming> t;
  t.reserve(stages_.size());
  for (const auto& s : stages_) t.push_back(s->timing);
  return t;
}

std::string StageGraph::dot() const {
  std::ostringstream os;
  os << "digraph \"" << name_ << "\" {\n  rankdir=LR;\n  node [shape=box];\n";
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const StageTiming& t = stages_[k]->timing;
    os << "  s" << k << " [label=\"" << t.name << "\\n"
       << t.calls << " calls, " << t.seconds << " s\"];\n";
  }
  for (std::size_t k = 0; k < stages_.size(); ++k)
    for (StageId a : stages_[k]->after) os << "  s" << a << " -> s" << k << ";\n";
  os << "}\n";
  return os.str();
}

}  // namespace mtsflow::graph
