#include "graph/stage_graph.hpp"

#include <tbb/task_arena.h>

#include <chrono>
#include <stdexcept>

#include "graph/stage_graph_detail.hpp"

namespace mtsflow::graph {

// A thread that has not used TBB yet belongs to no arena, and a flow graph built there makes an
// arena of its own; isolate() makes the thread join its implicit arena first, so every graph
// (outer and nested) built on one thread runs in the same arena.
StageGraph::ArenaJoin::ArenaJoin() {
  tbb::this_task_arena::isolate([] {});
}

StageGraph::StageGraph(std::string name) : name_(std::move(name)) {}

StageGraph::~StageGraph() {
  for (const auto& s : stages_)
    if (s->inner) s->inner->parent_ = nullptr;
}

void StageGraph::check_after(const std::string& stage, const std::vector<After>& after) const {
  for (const After& a : after)
    if (a.stage < 0 || a.stage >= static_cast<StageId>(stages_.size()))
      throw std::invalid_argument("StageGraph::add: stage '" + stage +
                                  "' depends on an unknown stage");
}

void StageGraph::adopt(StageGraph& inner, const std::string& stage) {
  for (const StageGraph* g = this; g; g = g->parent_)
    if (g == &inner)
      throw std::invalid_argument("StageGraph: node '" + stage + "' would nest graph '" +
                                  inner.name_ + "' inside itself");
  if (inner.parent_)
    throw std::invalid_argument("StageGraph: graph '" + inner.name_ + "' of node '" + stage +
                                "' is already nested in graph '" + inner.parent_->name_ + "'");
  inner.parent_ = this;
}

bool StageGraph::cancelling() const {
  for (const StageGraph* g = this; g; g = g->parent_)
    if (g->context_.is_group_execution_cancelled()) return true;
  return false;
}

StageGraph::StageId StageGraph::add_stage(std::unique_ptr<Stage> stage, Body body) {
  Stage* s = stage.get();
  s->node = std::make_unique<tbb::flow::continue_node<tbb::flow::continue_msg>>(
      graph_, [s, body = std::move(body)](const tbb::flow::continue_msg&) {
        const auto t0 = std::chrono::steady_clock::now();
        body();
        s->timing.seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++s->timing.calls;
      });
  if (s->after.empty()) tbb::flow::make_edge(start_, *s->node);
  for (const After& a : s->after) tbb::flow::make_edge(*stages_[a.stage]->node, *s->node);
  stages_.push_back(std::move(stage));
  return static_cast<StageId>(stages_.size()) - 1;
}

StageGraph::StageId StageGraph::add(std::string name, Body body, const std::vector<After>& after) {
  check_after(name, after);
  auto stage = std::make_unique<Stage>();
  stage->timing.name = std::move(name);
  stage->after = after;
  return add_stage(std::move(stage), std::move(body));
}

// A nested graph runs inside a task of this graph: its run() waits on its own flow graph, the
// waiting thread taking part in the inner stages (oneTBB's nested flow graphs). The wait is
// isolated, so that this thread runs only inner tasks meanwhile and never an unrelated stage of
// an outer graph, which would hold the node (and its timing) until that stage ended.
StageGraph::StageId StageGraph::add_graph(std::string name, StageGraph& inner,
                                          const std::vector<After>& after) {
  check_after(name, after);
  adopt(inner, name);
  auto stage = std::make_unique<Stage>();
  stage->timing.name = std::move(name);
  stage->after = after;
  stage->inner = &inner;
  return add_stage(std::move(stage),
                   [g = &inner] { tbb::this_task_arena::isolate([g] { g->run(); }); });
}

StageGraph::StageId StageGraph::add_repeat(std::string name, StageGraph& body,
                                           std::function<bool(std::int64_t)> until,
                                           const std::vector<After>& after) {
  if (!until)
    throw std::invalid_argument("StageGraph::add_repeat: node '" + name + "' has no predicate");
  check_after(name, after);
  adopt(body, name);
  auto stage = std::make_unique<Stage>();
  stage->timing.name = std::move(name);
  stage->after = after;
  stage->inner = &body;
  stage->repeat = true;
  Stage* s = stage.get();
  // Serial in k whatever the thread count. When an enclosing graph has been cancelled (a stage
  // in a parallel branch threw), no further run starts: that graph's run() rethrows anyway.
  return add_stage(std::move(stage), [this, s, g = &body, until = std::move(until)] {
    tbb::this_task_arena::isolate([&] {
      std::int64_t k = 0;
      s->runs = 0;
      do {
        g->run();
        s->runs = ++k;
      } while (!until(k) && !cancelling());
    });
  });
}

std::int64_t StageGraph::repeat_count(StageId id) const {
  if (id < 0 || id >= static_cast<StageId>(stages_.size()) || !stages_[id]->repeat)
    throw std::invalid_argument("StageGraph::repeat_count: stage " + std::to_string(id) +
                                " of graph '" + name_ + "' is not a repeat node");
  return stages_[id]->runs;
}

void StageGraph::run() {
  start_.try_put(tbb::flow::continue_msg());
  try {
    graph_.wait_for_all();
  } catch (...) {
    graph_.reset();
    throw;
  }
  if (graph_.is_cancelled()) {  // cancelled without an exception: some stages did not run
    graph_.reset();
    throw std::runtime_error("StageGraph '" + name_ + "' was cancelled");
  }
}

std::vector<StageTiming> StageGraph::timings() const {
  std::vector<StageTiming> t;
  t.reserve(stages_.size());
  for (const auto& s : stages_) t.push_back(s->timing);
  return t;
}

std::vector<StageTiming> StageGraph::all_timings() const {
  std::vector<StageTiming> t;
  collect(name_ + "/", t);
  return t;
}

void StageGraph::collect(const std::string& prefix, std::vector<StageTiming>& out) const {
  for (const auto& s : stages_) {
    out.push_back(s->timing);
    out.back().name = prefix + s->timing.name;
    if (s->inner) s->inner->collect(out.back().name + "/", out);
  }
}

}  // namespace mtsflow::graph
