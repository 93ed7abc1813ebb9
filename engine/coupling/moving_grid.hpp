#pragma once
// A component grid that moves: it keeps its points at t = 0, moves its points to a time from its
// motion source, rebuilds its median-dual metrics there and computes the ALE face speeds of the
// step (docs/theory/grid-motion.md):
//   rigid source      s = (v + w x (x - c)) . S from the area vectors and their moments (exact);
//   deforming source  s from the volumes the dual faces sweep over the step, matched to the BDF
//                     scheme of the flow (BDF1 on the first step), so that the discrete GCL holds.
// The mesh and the dual are those of the component grid it is given (moved in place, so that the
// flow's geometry, the writers and the loads see the current positions); the grid owns its
// initial points, its face speeds and the swept volumes of the last two steps.
#include <memory>
#include <span>
#include <vector>

#include "engine/coupling/motion_source.hpp"
#include "engine/mesh/domain.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/swept_volume.hpp"

namespace mtsflow::coupling {

/// The cell quality of a deforming grid over a run: the worst seen at any step.
struct DeformedQuality {
  double initial_max_skewness = 0.0;  ///< at t = 0
  double worst_max_skewness = 0.0;    ///< the largest skewness of any cell at any step
  double worst_time_s = 0.0;          ///< when it was reached
  double min_volume_m3 = 0.0;         ///< the smallest cell volume at any step
};

/// The ALE face speeds of a grid (empty vectors: not computed).
struct FaceSpeeds {
  std::vector<double> edge;                   ///< s of each edge's dual face
  std::vector<std::vector<double>> boundary;  ///< per marker, per boundary vertex
  std::vector<Vec3> vertex_velocity;          ///< each vertex's velocity
};

class MovingGrid {
 public:
  /// `grid` and `dual` outlive the moving grid; `source` null: the grid never moves.
  /// face_speeds: compute them (flow runs) or not (runs that only move grids).
  MovingGrid(mesh::ComponentGrid& grid, mesh::MedianDual& dual,
             std::unique_ptr<MotionSource> source, bool face_speeds = true);

  bool moving() const { return source_ != nullptr; }
  bool deforming() const { return source_ && !source_->rigid(); }
  /// The GCL of a deforming grid's face speeds (BDF2 by default; the first step is BDF1).
  void set_gcl(motion::GclScheme scheme) { gcl_ = scheme; }

  /// The grid at rest in its position at t = 0: a deforming grid keeps its points and gets zero
  /// face speeds; a rigid one is placed at t = 0 with the face speeds of its velocity there.
  void start();
  /// Moves to t^(n+1) = time_s after a step of step_s: points, dual metrics, face speeds. A
  /// deforming grid's cells are checked after each move: RunError naming the grid, the time and
  /// the inverted cells (ids and centroids) when a cell folds.
  void move_to(double time_s, double step_s);
  /// A deforming grid's cell quality over the steps so far (zeros for a rigid or fixed grid).
  const DeformedQuality& deformed_quality() const { return quality_; }

  const mesh::ComponentGrid& grid() const { return grid_; }
  const mesh::MedianDual& dual() const { return dual_; }
  std::span<const Vec3> initial_points() const { return x0_; }
  const FaceSpeeds& face_speeds() const { return speeds_; }
  const MotionSource* source() const { return source_.get(); }

 private:
  void rebuild_dual();
  /// The cells' quality after a move (initial: the grid at t = 0); RunError when one folded.
  void check_cells(double time_s, bool initial);

  mesh::ComponentGrid& grid_;
  mesh::MedianDual& dual_;
  std::unique_ptr<MotionSource> source_;
  bool with_face_speeds_;
  motion::GclScheme gcl_ = motion::GclScheme::bdf2;
  std::vector<Vec3> x0_, x_n_;
  FaceSpeeds speeds_;
  mesh::SweptVolumes swept_, previous_;
  long deform_steps_ = 0;
  DeformedQuality quality_;
};

}  // namespace mtsflow::coupling
