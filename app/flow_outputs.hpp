#pragma once
// What a flow participant writes: the solution and surface series of an unsteady run, the
// solution, surfaces and report of a steady one, the last good and failed states of a failed
// steady run, the pseudo-time graph (flow_graph.dot) and its timings.
#include <chrono>
#include <filesystem>
#include <span>
#include <string>
#include <utility>

#include "app/flow_run.hpp"
#include "app/pseudo_time_loop.hpp"
#include "io/vtk/pvd_series.hpp"

namespace mtsflow::app {

class FlowOutputs {
 public:
  /// The steady report's timing runs from here.
  FlowOutputs(const flow::Gas& gas, const flow::Prim& inf, double q_inf, std::filesystem::path out);

  /// solution/GRID_NNNNNN.vtu and the wall surfaces of step n, added to solution.pvd and
  /// surface.pvd.
  void write_series(const PreparedGrid& g, const flow::FlowGeometry& geometry,
                    flow::FlowSolver& solver, std::int64_t step, double time_s);
  /// solution.vtu (with the solver's fields) and surface_MARKER.vtp.
  void write_steady(const PreparedGrid& g, const flow::FlowGeometry& geometry,
                    flow::FlowSolver& solver);
  /// last_good.vtu and failed.vtu; returns their paths.
  std::pair<std::filesystem::path, std::filesystem::path> write_failure(
      const PreparedGrid& g, const flow::FlowSolver& solver,
      std::span<const flow::State5> last_good);
  /// The steady run's report (report.txt and stdout), its timings and flow_graph.dot.
  void steady_report(const io::Case& c, const PreparedGrid& g, const flow::FlowGeometry& geometry,
                     const flow::FlowSolver& solver, const PseudoTimeLoop& loop);
  /// The pseudo-time stages' timings and flow_graph.dot.
  void write_timings(const PseudoTimeLoop& loop);
  /// report.txt and stdout.
  void write_report(const std::string& report);

 private:
  flow::Gas gas_;
  flow::Prim inf_;
  double q_inf_;
  std::filesystem::path out_;
  io::PvdSeries volume_, surface_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mtsflow::app
