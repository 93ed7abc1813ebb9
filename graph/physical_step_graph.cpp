#include "graph/physical_step_graph.hpp"

#include <stdexcept>

namespace mtsflow::graph {

const char* phase_product(Phase phase) {
  switch (phase) {
    case Phase::begin:
      return "level_n_kept";
    case Phase::advance:
      return "state_ready";
    case Phase::motion:
      return "geometry_ready";
    case Phase::geometry:
      return "metrics_ready";
    case Phase::flow:
      return "flow_converged";
    case Phase::loads:
      return "loads_ready";
    case Phase::record:
      return "recorded";
  }
  return "?";
}

PhysicalStepGraph::PhysicalStepGraph() = default;

PhysicalStepGraph::Handle PhysicalStepGraph::push(Spec spec) {
  if (built_)
    throw std::logic_error("PhysicalStepGraph: stage '" + spec.name +
                           "' added after the step was built");
  for (Handle h : spec.after)
    if (h < 0 || h >= static_cast<Handle>(specs_.size()) || specs_[h].phase != spec.phase)
      throw std::invalid_argument("PhysicalStepGraph: stage '" + spec.name +
                                  "' depends on a stage that is not an earlier one of its phase");
  specs_.push_back(std::move(spec));
  return static_cast<Handle>(specs_.size()) - 1;
}

PhysicalStepGraph::Handle PhysicalStepGraph::add(Phase phase, std::string name,
                                                 StageGraph::Body body,
                                                 const std::vector<Handle>& after,
                                                 std::string data) {
  return push({phase, std::move(name), std::move(body), nullptr, {}, after, std::move(data)});
}

PhysicalStepGraph::Handle PhysicalStepGraph::add_graph(Phase phase, std::string name,
                                                       StageGraph& inner) {
  return push({phase, std::move(name), {}, &inner, {}, {}, {}});
}

PhysicalStepGraph::Handle PhysicalStepGraph::add_repeat(Phase phase, std::string name,
                                                        StageGraph& body,
                                                        std::function<bool(std::int64_t)> until) {
  return push({phase, std::move(name), {}, &body, std::move(until), {}, {}});
}

bool PhysicalStepGraph::empty(Phase phase) const {
  for (const Spec& s : specs_)
    if (s.phase == phase) return false;
  return true;
}

void PhysicalStepGraph::build() {
  ids_.assign(specs_.size(), -1);
  std::vector<StageGraph::StageId> previous;  // the stages of the last non-empty phase
  Phase previous_phase = Phase::begin;
  for (int p = 0; p < phase_count; ++p) {
    const auto phase = static_cast<Phase>(p);
    std::vector<StageGraph::StageId> current;
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      Spec& s = specs_[k];
      if (s.phase != phase) continue;
      std::vector<After> after;
      for (StageGraph::StageId id : previous) after.emplace_back(id, phase_product(previous_phase));
      for (Handle h : s.after) after.emplace_back(ids_[h], s.data);
      if (s.inner && s.until)
        ids_[k] = graph_.add_repeat(s.name, *s.inner, std::move(s.until), after);
      else if (s.inner)
        ids_[k] = graph_.add_graph(s.name, *s.inner, after);
      else
        ids_[k] = graph_.add(s.name, std::move(s.body), after);
      current.push_back(ids_[k]);
    }
    if (!current.empty()) {
      previous = std::move(current);
      previous_phase = phase;
    }
  }
  built_ = true;
}

void PhysicalStepGraph::run() {
  if (!built_) build();
  graph_.run();
}

const StageGraph& PhysicalStepGraph::stages() {
  if (!built_) build();
  return graph_;
}

std::int64_t PhysicalStepGraph::repeat_count(Handle stage) const {
  if (!built_) return 0;
  return graph_.repeat_count(ids_.at(static_cast<std::size_t>(stage)));
}

}  // namespace mtsflow::graph
