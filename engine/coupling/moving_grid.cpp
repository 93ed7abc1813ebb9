#include "engine/coupling/moving_grid.hpp"

namespace mtsflow::coupling {

MovingGrid::MovingGrid(mesh::ComponentGrid& grid, mesh::MedianDual& dual,
                       std::unique_ptr<MotionSource> source, bool face_speeds)
    : grid_(grid),
      dual_(dual),
      source_(std::move(source)),
      with_face_speeds_(face_speeds),
      x0_(grid.mesh.points().begin(), grid.mesh.points().end()) {}

void MovingGrid::rebuild_dual() {
  dual_ = mesh::build_median_dual(grid_.mesh, !dual_.cell_pieces.empty());
}

void MovingGrid::start() {
  if (!source_ || !with_face_speeds_) return;
  if (!source_->rigid()) {  // at rest in its initial shape: zero face speeds, but a moving grid
    speeds_.edge.assign(dual_.edge_area.size(), 0.0);
    speeds_.boundary.resize(dual_.boundary.size());
    for (std::size_t m = 0; m < dual_.boundary.size(); ++m)
      speeds_.boundary[m].assign(dual_.boundary[m].vertices.size(), 0.0);
    speeds_.vertex_velocity.assign(x0_.size(), Vec3{});
    return;
  }
  source_->place(0.0, x0_, grid_.mesh.points());
  rebuild_dual();
  motion::rigid_face_speeds(dual_, grid_.mesh.points(), source_->velocity(0.0), speeds_.edge,
                            speeds_.boundary, speeds_.vertex_velocity);
}

void MovingGrid::move_to(double time_s, double step_s) {
  if (!source_) return;
  if (source_->rigid() || !with_face_speeds_) {
    source_->place(time_s, x0_, grid_.mesh.points());
    rebuild_dual();
    if (with_face_speeds_)
      motion::rigid_face_speeds(dual_, grid_.mesh.points(), source_->velocity(time_s), speeds_.edge,
                                speeds_.boundary, speeds_.vertex_velocity);
    return;
  }
  x_n_.assign(grid_.mesh.points().begin(), grid_.mesh.points().end());
  source_->place(time_s, x0_, grid_.mesh.points());
  rebuild_dual();
  previous_.edge.swap(swept_.edge);
  previous_.boundary.swap(swept_.boundary);
  swept_ = mesh::compute_swept_volumes(grid_.mesh, dual_, x_n_, grid_.mesh.points());
  motion::deforming_face_speeds(swept_, deform_steps_++ == 0 ? nullptr : &previous_, step_s, gcl_,
                                x_n_, grid_.mesh.points(), speeds_.edge, speeds_.boundary,
                                speeds_.vertex_velocity);
}

}  // namespace mtsflow::coupling
