// The physical step's phases: stages run phase after phase whatever order the participants added
// them in, stages of one phase run concurrently unless chained, the edges between phases carry
// the names of the data handed over, repeat nodes are stages of their phase, and a stage added
// after the first run is refused.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "graph/physical_step_graph.hpp"
#include "stage_sequence.hpp"

namespace mtsflow::graph {
namespace {

using Order = test::Sequence;

TEST(PhysicalStepGraph, PhasesRunInOrderWhateverOrderTheStagesWereAddedIn) {
  for (int threads : {1, 2}) {
    const tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    Order order;
    PhysicalStepGraph step;
    // Added backwards: recorders first, the structure last.
    step.add(Phase::record, "history", order.record("history"));
    step.add(Phase::loads, "loads", order.record("loads"));
    step.add(Phase::motion, "grid_motion a", order.record("grid_motion a"));
    step.add(Phase::motion, "grid_motion b", order.record("grid_motion b"));
    step.add(Phase::begin, "begin", order.record("begin"));
    step.add(Phase::advance, "structure", order.record("structure"));
    step.add(Phase::advance, "rigid", order.record("rigid"));
    for (int n = 0; n < 3; ++n) step.run();
    ASSERT_EQ(order.names.size(), 21u);
    const std::vector<std::string> first(order.names.begin(), order.names.begin() + 7);
    Order one;
    one.names = first;
    EXPECT_EQ(one.at("begin"), 0);
    for (const char* s : {"structure", "rigid"}) {
      EXPECT_GT(one.at(s), one.at("begin")) << s;
      EXPECT_LT(one.at(s), one.at("grid_motion a")) << s;
      EXPECT_LT(one.at(s), one.at("grid_motion b")) << s;
    }
    for (const char* s : {"grid_motion a", "grid_motion b"}) EXPECT_LT(one.at(s), one.at("loads"));
    EXPECT_EQ(one.at("history"), 6);
    EXPECT_TRUE(step.empty(Phase::flow));
    EXPECT_TRUE(step.empty(Phase::geometry));
  }
}

TEST(PhysicalStepGraph, ChainedStagesOfAPhaseKeepTheirOrderAndTheEdgesAreNamed) {
  Order order;
  PhysicalStepGraph step;
  const auto moved = step.add(Phase::geometry, "wall_distance", order.record("wall_distance"));
  step.add(Phase::geometry, "geometry_changed", order.record("geometry_changed"), {moved},
           "distance_ready");
  step.add(Phase::motion, "grid_motion", order.record("grid_motion"));
  step.add(Phase::record, "history", order.record("history"));
  step.run();
  EXPECT_LT(order.at("grid_motion"), order.at("wall_distance"));
  EXPECT_LT(order.at("wall_distance"), order.at("geometry_changed"));
  const std::string dot = step.stages().dot();
  for (const char* label : {"geometry_ready", "distance_ready", "metrics_ready"})
    EXPECT_NE(dot.find(label), std::string::npos) << label << "\n" << dot;
  // No phase between geometry and record has stages: the history follows the metrics.
  EXPECT_EQ(dot.find("flow_converged"), std::string::npos);
}

TEST(PhysicalStepGraph, ARepeatNodeIsAStageOfItsPhase) {
  Order order;
  PhysicalStepGraph step;
  StageGraph body("pseudo_time_iteration");
  int iterations = 0;
  body.add("iteration", [&] { ++iterations; });
  const auto loop =
      step.add_repeat(Phase::flow, "pseudo_time", body, [](std::int64_t k) { return k >= 4; });
  step.add(Phase::motion, "grid_motion", order.record("grid_motion"));
  step.add(Phase::loads, "loads", [&] {
    order.record("loads")();
    EXPECT_EQ(iterations % 4, 0);  // the loop had finished
  });
  step.run();
  step.run();
  EXPECT_EQ(iterations, 8);
  EXPECT_EQ(step.repeat_count(loop), 4);
  EXPECT_NE(step.stages().dot().find("cluster"), std::string::npos);
}

TEST(PhysicalStepGraph, StagesCannotBeAddedOnceTheStepRan) {
  PhysicalStepGraph step;
  step.add(Phase::advance, "structure", [] {});
  step.run();
  EXPECT_THROW(step.add(Phase::loads, "late", [] {}), std::logic_error);
  // A dependency must be an earlier stage of the same phase.
  PhysicalStepGraph other;
  const auto a = other.add(Phase::motion, "a", [] {});
  EXPECT_THROW(other.add(Phase::loads, "b", [] {}, {a}), std::invalid_argument);
}

}  // namespace
}  // namespace mtsflow::graph
