// Nested-graph and repeat-until nodes of StageGraph: the order of inner stages relative to the
// outer ones, the number of runs of a repeat body, the state a body hands to its next run, the
// path-named timings of all levels and the DOT clusters, labels and back edges.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "graph/stage_graph.hpp"
#include "stage_sequence.hpp"

namespace mtsflow::graph {
namespace {

using test::Sequence;

TEST(StageGraphNodes, NestedGraphRunsBetweenTheOuterStagesAroundIt) {
  Sequence seq;
  StageGraph inner("inner");
  const auto a = inner.add("a", seq.record("a"));
  const auto b = inner.add("b", seq.record("b"), {a});
  const auto c = inner.add("c", seq.record("c"), {a});
  inner.add("d", seq.record("d"), {b, c});
  StageGraph outer("outer");
  const auto before = outer.add("before", seq.record("before"));
  const auto side = outer.add("side", seq.record("side"));
  const auto nested = outer.add_graph("nested", inner, {before});
  outer.add("after", seq.record("after"), {nested, side});
  for (int step = 0; step < 3; ++step) {
    seq.names.clear();
    outer.run();
    ASSERT_EQ(seq.names.size(), 7u);
    EXPECT_LT(seq.at("before"), seq.at("a"));
    EXPECT_LT(seq.at("a"), seq.at("b"));
    EXPECT_LT(seq.at("a"), seq.at("c"));
    EXPECT_LT(seq.at("b"), seq.at("d"));
    EXPECT_LT(seq.at("c"), seq.at("d"));
    EXPECT_LT(seq.at("d"), seq.at("after"));
    EXPECT_LT(seq.at("side"), seq.at("after"));
    EXPECT_EQ(seq.names.back(), "after");
  }
  for (const StageTiming& t : outer.timings()) EXPECT_EQ(t.calls, 3) << t.name;
  for (const StageTiming& t : inner.timings()) EXPECT_EQ(t.calls, 3) << t.name;
}

TEST(StageGraphNodes, RepeatRunsItsBodyUntilThePredicateHolds) {
  for (const std::int64_t stop : {1, 3, 7}) {
    Sequence seq;
    StageGraph body("body");
    const auto first = body.add("first", seq.record("first"));
    body.add("second", seq.record("second"), {first});
    std::vector<std::int64_t> asked;
    StageGraph g("step");
    const auto pre = g.add("pre", seq.record("pre"));
    const auto loop = g.add_repeat("loop", body,
                                   [&](std::int64_t k) {
                                     asked.push_back(k);
                                     return k >= stop;
                                   },
                                   {pre});
    g.add("post", seq.record("post"), {loop});
    EXPECT_EQ(g.repeat_count(loop), 0);
    for (int firing = 0; firing < 2; ++firing) {
      seq.names.clear();
      asked.clear();
      g.run();
      EXPECT_EQ(g.repeat_count(loop), stop);
      ASSERT_EQ(seq.names.size(), static_cast<std::size_t>(2 * stop + 2));
      EXPECT_EQ(seq.names.front(), "pre");
      EXPECT_EQ(seq.names.back(), "post");
      for (std::int64_t k = 0; k < stop; ++k) {  // first, second, first, second, ...
        EXPECT_EQ(seq.names[static_cast<std::size_t>(1 + 2 * k)], "first");
        EXPECT_EQ(seq.names[static_cast<std::size_t>(2 + 2 * k)], "second");
      }
      std::vector<std::int64_t> expected(static_cast<std::size_t>(stop));
      for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = static_cast<int>(k) + 1;
      EXPECT_EQ(asked, expected);
    }
    for (const StageTiming& t : body.timings()) EXPECT_EQ(t.calls, 2 * stop) << t.name;
    EXPECT_EQ(g.timings()[static_cast<std::size_t>(loop)].calls, 2);
  }
}

/// x <- (x + 2 / x) / 2 in two stages (update, change) until the change is below 1e-15 or 50
/// runs: the body reads the state its previous run left.
struct FixedPoint {
  double x = 1.0, next = 0.0, change = 0.0;
  StageGraph body{"newton"};
  StageGraph step{"step"};
  StageGraph::StageId loop = 0;
  FixedPoint() {
    const auto update = body.add("update", [this] { next = 0.5 * (x + 2.0 / x); });
    body.add("change",
             [this] {
               change = std::abs(next - x);
               x = next;
             },
             {update});
    loop = step.add_repeat("newton", body,
                           [this](std::int64_t k) { return change < 1e-15 || k >= 50; });
  }
};

TEST(StageGraphNodes, RepeatBodySeesThePreviousRunsStateWhateverTheThreadCount) {
  // The same iteration as a plain loop.
  double x = 1.0, change = 0.0;
  std::int64_t runs = 0;
  do {
    const double next = 0.5 * (x + 2.0 / x);
    change = std::abs(next - x);
    x = next;
    ++runs;
  } while (!(change < 1e-15 || runs >= 50));
  ASSERT_GT(runs, 3);
  ASSERT_LT(runs, 50);
  for (const int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    FixedPoint f;
    f.step.run();
    EXPECT_EQ(f.step.repeat_count(f.loop), runs) << threads << " threads";
    EXPECT_EQ(f.x, x) << threads << " threads";
    EXPECT_NEAR(f.x, std::sqrt(2.0), 1e-15);
    f.x = 1.0;  // a second firing starts its count again
    f.step.run();
    EXPECT_EQ(f.step.repeat_count(f.loop), runs);
  }
}

TEST(StageGraphNodes, RepeatInsideANestedGraphAndPathNamedTimings) {
  int sweeps = 0;
  StageGraph sweep("sweep body");
  sweep.add("sweep", [&] { ++sweeps; });
  StageGraph physical("physical");
  const auto move = physical.add("move", [] {});
  const auto loop = physical.add_repeat("pseudo_time", sweep, [](std::int64_t k) { return k == 4; },
                                        {{move, "geometry_ready"}});
  physical.add("loads", [] {}, {{loop, "flow_converged"}});
  StageGraph run("run");
  const auto begin = run.add("begin", [] {});
  run.add_graph("physical step", physical, {begin});
  for (int step = 0; step < 3; ++step) run.run();
  EXPECT_EQ(sweeps, 12);
  EXPECT_EQ(physical.repeat_count(loop), 4);
  const std::vector<StageTiming> t = run.all_timings();
  std::vector<std::string> names;
  for (const StageTiming& s : t) names.push_back(s.name);
  const std::vector<std::string> expected = {"run/begin",
                                             "run/physical step",
                                             "run/physical step/move",
                                             "run/physical step/pseudo_time",
                                             "run/physical step/pseudo_time/sweep",
                                             "run/physical step/loads"};
  EXPECT_EQ(names, expected);
  const std::vector<std::int64_t> calls = {3, 3, 3, 3, 12, 3};
  for (std::size_t k = 0; k < t.size() && k < calls.size(); ++k) {
    EXPECT_EQ(t[k].calls, calls[k]) << t[k].name;
    EXPECT_GE(t[k].seconds, 0.0);
  }
  // A node's time includes its inner stages'.
  EXPECT_GE(t[1].seconds, t[3].seconds);
  EXPECT_GE(t[3].seconds, t[4].seconds);
  EXPECT_EQ(run.timings().size(), 2u);
}

TEST(StageGraphNodes, DotDrawsClustersLabelsAndTheBackEdge) {
  StageGraph body("body");
  const auto b0 = body.add("gradients", [] {});
  body.add("update", [] {}, {{b0, "gradients_ready"}});
  StageGraph inner("inner");
  inner.add("structure", [] {});
  StageGraph g("physical step");
  const auto motion = g.add("grid_motion", [] {});
  const auto loop = g.add_repeat("pseudo_time", body, [](std::int64_t k) { return k == 3; },
                                 {{motion, "geometry_ready"}});
  g.add_graph("sub-cycle", inner, {{loop, "loads_ready"}});
  g.run();
  const std::string dot = g.dot();
  EXPECT_NE(dot.find("compound=true"), std::string::npos) << dot;
  EXPECT_NE(dot.find("subgraph cluster_s1 {"), std::string::npos) << dot;
  EXPECT_NE(dot.find("subgraph cluster_s2 {"), std::string::npos) << dot;
  EXPECT_NE(dot.find("repeat until converged: 3 runs"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s1_0 [label=\"gradients\\n3 calls"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s2_0 [label=\"structure\\n1 calls"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s1_1 -> s1_0 [style=dashed"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s1_0 -> s1_1 [label=\"gradients_ready\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s0 -> s1_0 [label=\"geometry_ready\", lhead=cluster_s1]"), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("s1_1 -> s2_0 [label=\"loads_ready\", ltail=cluster_s1, lhead=cluster_s2]"),
            std::string::npos)
      << dot;
  EXPECT_EQ(std::count(dot.begin(), dot.end(), '{'), std::count(dot.begin(), dot.end(), '}'));
}

TEST(StageGraphNodes, RejectsNestingAGraphTwiceOrInItself) {
  StageGraph inner("inner");
  StageGraph a("a"), b("b");
  a.add_graph("x", inner);
  EXPECT_THROW(b.add_graph("y", inner), std::invalid_argument);
  EXPECT_THROW(b.add_repeat("y", inner, [](std::int64_t) { return true; }), std::invalid_argument);
  EXPECT_THROW(b.add_graph("self", b), std::invalid_argument);
  EXPECT_THROW(inner.add_graph("cycle", a), std::invalid_argument);
  StageGraph free("free");
  EXPECT_THROW(b.add_repeat("no predicate", free, {}), std::invalid_argument);
  EXPECT_THROW(b.add_graph("unknown dependency", free, {5}), std::invalid_argument);
  const auto plain = b.add_graph("nested", free);  // free was not adopted by the failed calls
  EXPECT_THROW((void)b.repeat_count(plain), std::invalid_argument);
  EXPECT_THROW((void)b.repeat_count(7), std::invalid_argument);
}

}  // namespace
}  // namespace mtsflow::graph
