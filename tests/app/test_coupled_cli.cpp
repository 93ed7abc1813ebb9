// `mtsflow run` on cases that couple the flow with the modal structure through the one
// physical-step graph: a box whose floor carries the AGARD 445.6 modes (the floor spans the
// wing's planform) in an unsteady stream. A structure held at its initial state gives the bits of
// the flow alone; the coupled run does not depend on the thread count; the flow's work on the
// structure balances the structure's energy; the step graph shows the nested pseudo-time loop and
// the loads and structure stages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.hpp"
#include "coupled_box_case.hpp"
#include "io/hdf5/history.hpp"

namespace {

namespace fs = std::filesystem;
using mtsflow::test::mtsflow;
using mtsflow::test::scratch;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string flow_case(const std::string& name, int steps) {
  return mtsflow::test::coupled_box_case(name, steps);
}

std::string structure_table(const std::string& extra) {
  return mtsflow::test::floor_structure_table(extra);
}

mtsflow::test::Result run(const fs::path& dir, const std::string& text,
                          const std::string& options = "") {
  std::ofstream(dir / "case.toml") << text;
  return mtsflow(options + " --output " + (dir / "out").string() + " run " +
                 (dir / "case.toml").string());
}

TEST(CoupledCli, AHeldStructureGivesTheBitsOfTheFlowAlone) {
  // The structure held at zero: its generalized forces are computed every step, the grid moves
  // by the modes times zero (through the deforming-grid path: dual rebuilt, swept volumes, face
  // speeds), and the flow's history and solution are those of the flow alone, bit for bit.
  const fs::path alone = scratch("coupled_alone"), held = scratch("coupled_held");
  const auto a = run(alone, flow_case("alone", 4));
  ASSERT_EQ(a.code, 0) << a.output;
  const auto h = run(held, flow_case("held", 4) + structure_table("hold = true\n"));
  ASSERT_EQ(h.code, 0) << h.output;
  const mtsflow::io::HistoryData ha =
      mtsflow::io::read_history((alone / "out/history.h5").string());
  const mtsflow::io::HistoryData hh = mtsflow::io::read_history((held / "out/history.h5").string());
  ASSERT_EQ(ha.rows(), 5u);
  ASSERT_EQ(hh.rows(), 5u);
  for (const char* k : {"cl", "cd", "cs", "cm", "inner_iterations", "inner_drop_orders"})
    for (std::size_t n = 0; n < ha.rows(); ++n)
      EXPECT_EQ(ha.column(k)[n], hh.column(k)[n]) << k << " at step " << n;
  EXPECT_NE(ha.column("cl").back(), ha.column("cl").front());  // the flow did evolve
  for (std::size_t n = 0; n < hh.rows(); ++n) EXPECT_EQ(hh.column("wing.xi_1")[n], 0.0);
  // The generalized force of the first bending mode is that of a lifting floor: upward.
  EXPECT_GT(hh.column("wing.Q_1").back(), 0.0);
  const std::string va = slurp(alone / "out/solution/box_000004.vtu");
  ASSERT_FALSE(va.empty());
  EXPECT_EQ(va, slurp(held / "out/solution/box_000004.vtu"));
}

TEST(CoupledCli, ACoupledRunGivesTheSameBitsOnOneAndTwoThreads) {
  const std::string text =
      flow_case("coupled", 4) + structure_table("initial_modal_velocity = [0.2, 0.5]\n");
  const fs::path one = scratch("coupled_1"), two = scratch("coupled_2");
  const auto r1 = run(one, text, "--threads 1");
  ASSERT_EQ(r1.code, 0) << r1.output;
  const auto r2 = run(two, text, "--threads 2");
  ASSERT_EQ(r2.code, 0) << r2.output;
  const std::string csv = slurp(one / "out/history.csv");
  ASSERT_NE(csv.find("wing.Q_4"), std::string::npos);
  EXPECT_EQ(csv, slurp(two / "out/history.csv"));
  EXPECT_EQ(slurp(one / "out/solution/box_000004.vtu"), slurp(two / "out/solution/box_000004.vtu"));
  const mtsflow::io::HistoryData h = mtsflow::io::read_history((one / "out/history.h5").string());
  EXPECT_GT(std::abs(h.column("wing.xi_2").back()), 0.0);  // it moved, and the grid with it
}

TEST(CoupledCli, TheStepGraphNestsThePseudoTimeLoopBetweenMotionAndLoads) {
  const fs::path dir = scratch("coupled_graph");
  const auto r =
      run(dir, flow_case("graph", 2) + structure_table("initial_modal_velocity = [0.2]\n"), "");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string dot = slurp(dir / "out/step_graph.dot");
  for (const char* s : {"structure (SILMS)", "grid_motion box", "pseudo_time box",
                        "box.sweep_forward", "generalized_forces", "wall_loads box", "history",
                        "geometry_ready", "loads_ready", "cluster"})
    EXPECT_NE(dot.find(s), std::string::npos) << s << "\n" << dot;
}

TEST(CoupledCli, TheFlowsWorkOnTheStructureIsTheStructuresEnergyChange) {
  // Started with modal velocities in a stream, the structure exchanges energy with the flow. The
  // SILMS step (trapezoidal in the structure, M = I, G = 0) changes the modal energy by exactly
  // the work of the force it was given over the step, Q* . (xi^(n+1) - xi^n) with
  // Q* = (3 Q^n - Q^(n-1)) / 2 (Q^0 on the first step), and Q^n is the generalized force of the
  // flow at t^n, the history's row n: the balance holds to round-off, and it is not small.
  const fs::path dir = scratch("coupled_energy");
  const auto r =
      run(dir, flow_case("energy", 8) + structure_table("initial_modal_velocity = [2.0, 4.0]\n"));
  ASSERT_EQ(r.code, 0) << r.output;
  const mtsflow::io::HistoryData h = mtsflow::io::read_history((dir / "out/history.h5").string());
  const auto& e = h.column("wing.energy");
  double largest = 0.0;
  for (std::size_t n = 0; n + 1 < h.rows(); ++n) {
    double work = 0.0;
    for (int k = 1; k <= 4; ++k) {
      const std::string m = std::to_string(k);
      const auto& xi = h.column("wing.xi_" + m);
      const auto& q = h.column("wing.Q_" + m);
      const double q_star = n == 0 ? q[0] : 1.5 * q[n] - 0.5 * q[n - 1];
      work += q_star * (xi[n + 1] - xi[n]);
    }
    largest = std::max(largest, std::abs(work));
    EXPECT_NEAR(e[n + 1] - e[n], work, 1e-9 * e.front()) << "step " << n + 1;
  }
  EXPECT_GT(largest, 1e-6 * e.front()) << "no exchange to measure";
}

TEST(CoupledCli, RunsThatCannotBeCoupledYetAreRefusedSayingWhy) {
  // A steady flow with a structure (the static aeroelastic solve comes later), and the flow on
  // one grid with both a structure and a rigid body (each needs its own grid: overset).
  std::string steady = flow_case("steady", 1) + structure_table("");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"mode = \"unsteady\"", "mode = \"steady\""},
        {"inner_iterations = 6\ninner_orders = 6.0", "max_iterations = 5"}})
    steady.replace(steady.find(from), from.size(), to);
  const auto s = run(scratch("coupled_steady"), steady);
  EXPECT_EQ(s.code, 1) << s.output;
  EXPECT_NE(s.output.find("a steady [flow] runs on fixed grids"), std::string::npos) << s.output;
  const auto b = run(scratch("coupled_both"), flow_case("both", 1) + structure_table("") +
                                                  "[rigid]\nwall_marker = \"zmin\"\n");
  EXPECT_EQ(b.code, 1) << b.output;
  EXPECT_NE(b.output.find("both [structure] and [rigid] needs a grid for each"), std::string::npos)
      << b.output;
}

TEST(CoupledCli, AFoldingCellStopsTheRunNamingItAndTheReportGivesTheWorstQuality) {
  // A modal velocity that lifts the floor by metres in one step folds the cells above it: the
  // run stops (exit 2) naming the grid, the time and the cells, and keeps the history so far.
  const fs::path dir = scratch("coupled_folding");
  const auto r =
      run(dir, flow_case("folding", 3) + structure_table("initial_modal_velocity = [500.0]\n"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("grid 'box' deformed at t = 0.001"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inverted cell(s)"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/history.csv"));
  // A run whose cells hold: its report gives the worst skewness met and when.
  const fs::path ok = scratch("coupled_quality");
  const auto q =
      run(ok, flow_case("quality", 2) + structure_table("initial_modal_velocity = [5.0]\n"));
  ASSERT_EQ(q.code, 0) << q.output;
  const std::string report = slurp(ok / "out/report.txt");
  EXPECT_NE(report.find("grid 'box' deformed: worst cell skewness"), std::string::npos) << report;
}

}  // namespace
