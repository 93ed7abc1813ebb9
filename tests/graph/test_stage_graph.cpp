#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "graph/stage_graph.hpp"

namespace mtsflow::graph {
namespace {

TEST(StageGraph, RunsStagesAfterTheirDependenciesEveryReplay) {
  StageGraph g("step");
  std::atomic<int> clock{0};
  int a_at = -1, b_at = -1, c_at = -1;
  const auto a = g.add("move a", [&] { a_at = clock++; });
  const auto b = g.add("move b", [&] { b_at = clock++; });
  g.add("write", [&] { c_at = clock++; }, {a, b});
  for (int step = 0; step < 5; ++step) {
    g.run();
    EXPECT_GT(c_at, a_at);
    EXPECT_GT(c_at, b_at);
  }
  for (const StageTiming& t : g.timings()) {
    EXPECT_EQ(t.calls, 5) << t.name;
    EXPECT_GE(t.seconds, 0.0);
  }
  EXPECT_EQ(clock.load(), 15);
}

TEST(StageGraph, DotNamesStagesAndEdges) {
  StageGraph g("step");
  const auto a = g.add("move", [] {});
  g.add("metrics", [] {}, {a});
  const std::string dot = g.dot();
  EXPECT_NE(dot.find("digraph \"step\""), std::string::npos);
  EXPECT_NE(dot.find("move"), std::string::npos);
  EXPECT_NE(dot.find("s0 -> s1"), std::string::npos) << dot;
}

TEST(StageGraph, RethrowsAStageErrorAndCanRunAgain) {
  StageGraph g("step");
  bool fail = true;
  int after_runs = 0;
  const auto a = g.add("may fail", [&] {
    if (fail) throw std::runtime_error("diverged");
  });
  g.add("after", [&] { ++after_runs; }, {a});
  EXPECT_THROW(g.run(), std::runtime_error);
  EXPECT_EQ(after_runs, 0);
  fail = false;
  g.run();
  EXPECT_EQ(after_runs, 1);
}

TEST(StageGraph, RejectsUnknownDependency) {
  StageGraph g("step");
  EXPECT_THROW(g.add("x", [] {}, {3}), std::invalid_argument);
}

}  // namespace
}  // namespace mtsflow::graph
