#include "engine/coupling/moving_grid.hpp"

#include <algorithm>
#include <string>

#include "engine/core/error.hpp"
#include "engine/mesh/quality.hpp"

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

void MovingGrid::check_cells(double time_s, bool initial) {
  const mesh::CellQuality q = mesh::compute_cell_quality(grid_.mesh);
  double skew = 0.0, volume = q.volume.empty() ? 0.0 : q.volume.front();
  for (std::size_t c = 0; c < q.volume.size(); ++c) {  // serial: same figures on any thread count
    skew = std::max(skew, q.skewness[c]);
    volume = std::min(volume, q.volume[c]);
  }
  if (initial) {
    quality_ = {skew, skew, 0.0, volume};
    return;
  }
  if (skew > quality_.worst_max_skewness) {
    quality_.worst_max_skewness = skew;
    quality_.worst_time_s = time_s;
  }
  quality_.min_volume_m3 = std::min(quality_.min_volume_m3, volume);
  if (q.inverted.empty()) return;
  std::string cells;
  for (std::size_t k = 0; k < std::min<std::size_t>(5, q.inverted.size()); ++k) {
    const mesh::Index c = q.inverted[k];
    Vec3 centroid;
    const auto vs = grid_.mesh.cell(c);
    for (mesh::Index v : vs) centroid += grid_.mesh.point(v);
    centroid = (1.0 / static_cast<double>(vs.size())) * centroid;
    cells += (k ? ", " : "") + std::to_string(c) + " at (" + std::to_string(centroid.x) + ", " +
             std::to_string(centroid.y) + ", " + std::to_string(centroid.z) + ") m";
  }
  throw RunError("grid '" + grid_.name + "' deformed at t = " + std::to_string(time_s) +
                 " s: " + std::to_string(q.inverted.size()) + " inverted cell(s), " + cells +
                 (q.inverted.size() > 5 ? ", ..." : ""));
}

void MovingGrid::start() {
  if (source_ && !source_->rigid()) check_cells(0.0, true);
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
    if (!source_->rigid()) check_cells(time_s, false);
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
  check_cells(time_s, false);
  swept_ = mesh::compute_swept_volumes(grid_.mesh, dual_, x_n_, grid_.mesh.points());
  motion::deforming_face_speeds(swept_, deform_steps_++ == 0 ? nullptr : &previous_, step_s, gcl_,
                                x_n_, grid_.mesh.points(), speeds_.edge, speeds_.boundary,
                                speeds_.vertex_velocity);
}

}  // namespace mtsflow::coupling
