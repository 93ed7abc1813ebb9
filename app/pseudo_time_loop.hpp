#pragma once
// The flow's pseudo-time loop as graph nodes: a body graph
//   prepare (the CFL ramp and first-order start of a steady loop) -> iteration (the pseudo-time
//   graph of every grid, nested) -> convergence (the residual drop, the limiter freeze, the
//   observer: history rows, progress)
// that a repeat-until node replays until the density residual has dropped the orders asked or
// the iteration cap is reached. One loop serves the steady run, the initial steady solve of an
// unsteady run and the inner iterations of each dual-time step; the drop is measured by
// flow::ResidualDrop (from the largest residual so far in the loop).
#include <cstdint>
#include <functional>
#include <string>

#include "engine/flow/flow_solver.hpp"
#include "engine/flow/residual_drop.hpp"
#include "graph/pseudo_time_graph.hpp"
#include "io/case/case.hpp"

namespace mtsflow::app {

class PseudoTimeLoop {
 public:
  /// Called after each iteration with its number (from 1 in this loop), the residual norm and
  /// the drop.
  using Observer = std::function<void(std::int64_t iteration, double norm, double drop)>;

  /// steady: the CFL ramp, the first-order start and the limiter freeze of [flow] apply (a
  /// steady run, an initial steady solve); otherwise the solver's CFL is kept (dual time).
  PseudoTimeLoop(flow::FlowSolver& solver, const std::string& grid_name, const io::FlowSpec& spec,
                 bool steady, std::int64_t max_iterations, double orders, Observer observer = {});
  PseudoTimeLoop(const PseudoTimeLoop&) = delete;
  PseudoTimeLoop& operator=(const PseudoTimeLoop&) = delete;

  /// The body a repeat-until node replays.
  graph::StageGraph& body() { return body_; }
  /// The repeat node's predicate: converged, or the cap reached.
  bool until(std::int64_t runs) const;
  /// A new loop (each physical step's inner loop): the reference residual is forgotten.
  void reset();

  std::int64_t iterations() const { return iterations_; }
  double drop() const { return drop_.drop(); }
  double norm() const { return norm_; }
  bool converged() const { return drop_.drop() >= orders_; }
  double cfl() const { return cfl_; }
  const graph::PseudoTimeGraph& pseudo_time() const { return pseudo_; }

 private:
  flow::FlowSolver& solver_;
  const io::FlowSpec& spec_;
  bool steady_;
  std::int64_t max_iterations_;
  double orders_;
  Observer observer_;
  graph::PseudoTimeGraph pseudo_;
  graph::StageGraph body_{"pseudo_time_iteration"};
  flow::ResidualDrop drop_;
  std::int64_t iterations_ = 0;
  double norm_ = 0.0, cfl_ = 0.0;
};

}  // namespace mtsflow::app
