// Nested StageGraphs under threads and errors: two nested graphs in parallel branches run at the
// same time, an exception deep inside a nested or repeat node comes out of the outermost run()
// with every graph reset and runnable again, and a cancelled graph starts no further repeat runs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

#include "graph/stage_graph.hpp"

namespace mtsflow::graph {
namespace {

using namespace std::chrono_literals;

/// Arrives at a meeting of `n` and waits (up to 5 s) for the others: true when all came.
bool meet(std::atomic<int>& arrived, int n) {
  arrived.fetch_add(1);
  const auto t0 = std::chrono::steady_clock::now();
  while (arrived.load() < n) {
    if (std::chrono::steady_clock::now() - t0 > 5s) return false;
    std::this_thread::yield();
  }
  return true;
}

TEST(StageGraphNesting, NestedGraphsInParallelBranchesRunConcurrently) {
  if (tbb::this_task_arena::max_concurrency() < 2) GTEST_SKIP() << "needs 2 threads";
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  std::atomic<int> arrived{0};
  bool met[2] = {false, false};
  StageGraph left("left"), right("right");
  const auto l0 = left.add("prepare", [] {});
  left.add("meet", [&] { met[0] = meet(arrived, 2); }, {l0});
  const auto r0 = right.add("prepare", [] {});
  right.add("meet", [&] { met[1] = meet(arrived, 2); }, {r0});
  StageGraph outer("outer");
  const auto start = outer.add("start", [] {});
  const auto a = outer.add_graph("left", left, {start});
  const auto b = outer.add_graph("right", right, {start});
  int joined = 0;
  outer.add("join", [&] { ++joined; }, {a, b});
  for (int step = 0; step < 3; ++step) {
    arrived = 0;
    outer.run();
    EXPECT_TRUE(met[0] && met[1]) << "step " << step << ": the inner stages did not overlap";
  }
  EXPECT_EQ(joined, 3);
}

TEST(StageGraphNesting, ErrorDeepInsideARepeatIsRethrownAndEveryGraphRunsAgain) {
  for (const int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    bool fail = true;
    int sweeps = 0, checks = 0, posts = 0, records = 0, sides = 0;
    bool aside_done = false, post_done = false, side_done = false, in_order = true;
    StageGraph body("body");
    const auto sweep = body.add("sweep", [&] {
      if (fail && sweeps == 2) throw std::runtime_error("sweep diverged");
      ++sweeps;
    });
    body.add("check", [&] { ++checks; }, {sweep});
    // Stages that have finished before the error leave the nodes after them half-notified (post
    // and record have one of their two inputs): the reset must clear that, or those nodes would
    // fire early in the next run.
    StageGraph physical("physical");
    const auto move = physical.add("move", [] {});
    const auto aside = physical.add("aside", [&] { aside_done = true; });
    const auto loop = physical.add_repeat("pseudo_time", body,
                                          [](std::int64_t k) { return k == 5; }, {move, aside});
    physical.add("post",
                 [&] {
                   in_order = in_order && sweeps == 5 && aside_done;
                   post_done = true;
                   ++posts;
                 },
                 {loop, aside});
    StageGraph side("side");
    side.add("work", [&] {
      side_done = true;
      ++sides;
    });
    StageGraph outer("outer");
    const auto pre = outer.add("pre", [] {});
    const auto other = outer.add_graph("side", side, {pre});
    const auto step = outer.add_graph("physical step", physical, {pre, other});
    outer.add("record",
              [&] {
                in_order = in_order && post_done && side_done;
                ++records;
              },
              {step, other});
    try {
      outer.run();
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "sweep diverged");
    }
    EXPECT_EQ(sweeps, 2);
    EXPECT_EQ(checks, 2);
    EXPECT_EQ(posts, 0);
    EXPECT_EQ(records, 0);
    EXPECT_EQ(sides, 1);
    fail = false;
    for (int k = 1; k <= 3; ++k) {
      sweeps = checks = 0;
      aside_done = post_done = side_done = false;
      outer.run();
      EXPECT_TRUE(in_order) << "run " << k << ": a stage ran before its inputs were ready";
      EXPECT_EQ(sweeps, 5);
      EXPECT_EQ(checks, 5);
      EXPECT_EQ(physical.repeat_count(loop), 5);
      EXPECT_EQ(posts, k);
      EXPECT_EQ(records, k);
    }
    EXPECT_EQ(sides, 4);
    // The failed firing is not counted in the failing stage's timing, the later ones are.
    EXPECT_EQ(outer.timings()[static_cast<std::size_t>(step)].calls, 3);
    EXPECT_EQ(body.timings()[static_cast<std::size_t>(sweep)].calls, 2 + 15);
  }
}

TEST(StageGraphNesting, ErrorInANestedGraphIsRethrownAndTheGraphRunsAgain) {
  bool fail = true;
  int after = 0;
  StageGraph inner("inner");
  const auto a = inner.add("a", [] {});
  inner.add("b",
            [&] {
              if (fail) throw std::logic_error("bad input");
            },
            {a});
  StageGraph outer("outer");
  const auto n = outer.add_graph("nested", inner);
  outer.add("after", [&] { ++after; }, {n});
  EXPECT_THROW(outer.run(), std::logic_error);
  EXPECT_THROW(outer.run(), std::logic_error);
  EXPECT_EQ(after, 0);
  fail = false;
  outer.run();
  outer.run();
  EXPECT_EQ(after, 2);
  EXPECT_EQ(inner.timings()[0].calls, 4);
  EXPECT_EQ(inner.timings()[1].calls, 2);
}

TEST(StageGraphNesting, ACancelledGraphStartsNoFurtherRepeatRuns) {
  if (tbb::this_task_arena::max_concurrency() < 2) GTEST_SKIP() << "needs 2 threads";
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  constexpr std::int64_t cap = 1'000'000;
  std::int64_t stop = cap;
  bool fail = true;
  std::atomic<std::int64_t> runs{0};
  StageGraph body("body");
  body.add("iterate", [&] { runs.fetch_add(1); });
  StageGraph g("step");
  const auto loop = g.add_repeat("loop", body, [&](std::int64_t k) { return k >= stop; });
  g.add("may fail", [&] {
    if (!fail) return;
    const auto t0 = std::chrono::steady_clock::now();
    while (runs.load() < 2 && std::chrono::steady_clock::now() - t0 < 5s) std::this_thread::yield();
    throw std::runtime_error("failed beside the loop");
  });
  EXPECT_THROW(g.run(), std::runtime_error);
  EXPECT_LT(g.repeat_count(loop), cap);
  EXPECT_LT(runs.load(), cap);
  // Runnable again, the loop to its (now smaller) cap.
  fail = false;
  stop = 10;
  runs = 0;
  g.run();
  EXPECT_EQ(g.repeat_count(loop), 10);
  EXPECT_EQ(runs.load(), 10);
}

}  // namespace
}  // namespace mtsflow::graph
