#pragma once
// The flow as a participant of the physical step: one component grid's solver, its moving grid
// and its pseudo-time loop. Steady ([flow] mode = "steady"): the run's single physical step is
// the pseudo-time loop to convergence, one history row per iteration. Unsteady: dual time
// stepping, each physical step keeping level n, moving the grid, refreshing its metrics (and the
// wall distance of a turbulent flow on a deforming grid), iterating in pseudo time, then
// computing the wall loads; history per physical step, solution and surface series.
#include <Eigen/Dense>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/flow_run.hpp"
#include "app/participant.hpp"
#include "engine/coupling/moving_grid.hpp"

namespace mtsflow::app {

class FlowParticipant : public Participant {
 public:
  /// The grid's motion from another participant (the structure's modes, the rigid body); before
  /// start().
  virtual void set_motion_source(std::unique_ptr<coupling::MotionSource> source) = 0;
  /// The pressure force (p_i - p_inf) S_b,i on each vertex of a wall marker at the current state
  /// (the order of the marker's boundary vertices); InputError naming `key` when the grid has
  /// no such wall marker.
  virtual std::vector<Vec3> nodal_pressure_forces(const std::string& marker,
                                                  const std::string& key) const = 0;
  virtual const PreparedGrid& grid() const = 0;
  virtual const flow::FlowSolver& solver() const = 0;
  virtual double freestream_pressure_pa() const = 0;
  virtual bool steady() const = 0;
};

/// The grid moves with its prescribed motion unless set_motion_source replaces it.
std::unique_ptr<FlowParticipant> make_flow_participant(const io::Case& c, PreparedGrid& grid,
                                                       const coupling::Clock& clock,
                                                       const std::filesystem::path& out);

}  // namespace mtsflow::app
