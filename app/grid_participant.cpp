// Moving component grids without a flow: each grid moves to its position at the step's time
// (coupling::MovingGrid, as the flow's grids do) and its median-dual metrics are rebuilt; the
// geometric invariants (dual volume, centroid, closure) are recorded.
#include <fmt/core.h>

#include <span>

#include "app/grids.hpp"
#include "app/structure_participant.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/moving_grid.hpp"
#include "engine/motion/prescribed_motion.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtu_writer.hpp"

namespace mtsflow::app {
namespace {

struct GridState {
  double volume = 0.0, closure = 0.0;
  Vec3 centroid;
};

void measure(const PreparedGrid& g, GridState& s) {
  s.volume = 0.0;
  Vec3 moment;
  const mesh::Mesh& m = g.grid.mesh;
  for (mesh::Index v = 0; v < m.point_count(); ++v) {  // serial: same bits on any thread count
    s.volume += g.dual.volume[v];
    moment += g.dual.volume[v] * m.point(v);
  }
  s.centroid = (1.0 / s.volume) * moment;
  s.closure = mesh::max_closure_error(m, g.dual);
}

std::vector<double> grid_velocity(const PreparedGrid& g, std::span<const Vec3> x0, double time_s) {
  const mesh::Mesh& m = g.grid.mesh;
  std::vector<double> w(3 * static_cast<std::size_t>(m.point_count()), 0.0);
  if (!motion::moves(g.grid)) return w;
  std::vector<Vec3> v(x0.size());
  motion::point_velocities(g.grid, x0, time_s, v);
  for (std::size_t k = 0; k < v.size(); ++k) {
    w[3 * k] = v[k].x;
    w[3 * k + 1] = v[k].y;
    w[3 * k + 2] = v[k].z;
  }
  return w;
}

class GridParticipant final : public Participant {
 public:
  GridParticipant(std::vector<PreparedGrid> grids, const coupling::Clock& clock,
                  std::filesystem::path out)
      : grids_(std::move(grids)),
        state_(grids_.size()),
        clock_(clock),
        out_(std::move(out)),
        pvd_(out_ / "solution.pvd") {
    for (std::size_t k = 0; k < grids_.size(); ++k) {
      moving_.push_back(std::make_unique<coupling::MovingGrid>(
          grids_[k].grid, grids_[k].dual, coupling::prescribed_motion_source(grids_[k].grid),
          false));
      measure(grids_[k], state_[k]);
    }
  }

  std::vector<io::Column> columns() const override {
    std::vector<io::Column> c;
    for (const PreparedGrid& g : grids_) {
      const std::string& n = g.grid.name;
      for (const char* axis : {"x", "y", "z"}) c.push_back({n + ".centroid_" + axis, "m"});
      c.push_back({n + ".dual_volume", "m^3"});
      c.push_back({n + ".closure_error", "1"});
    }
    return c;
  }

  void record(std::vector<double>& row) const override {
    for (const GridState& s : state_)
      row.insert(row.end(), {s.centroid.x, s.centroid.y, s.centroid.z, s.volume, s.closure});
  }

  void add_stages(graph::PhysicalStepGraph& step) override {
    for (std::size_t k = 0; k < grids_.size(); ++k) {
      if (!moving_[k]->moving()) continue;
      const auto moved = step.add(graph::Phase::motion, "grid_motion " + grids_[k].grid.name,
                                  [this, k] { moving_[k]->move_to(clock_.time_s, clock_.step_s); });
      step.add(
          graph::Phase::motion, "metrics " + grids_[k].grid.name,
          [this, k] {
            measure(grids_[k], state_[k]);
            if (!(state_[k].closure < 1e-10))
              throw RunError(fmt::format(
                  "step {}: grid '{}' lost closure of its control volumes (error {:.3e})",
                  clock_.step, grids_[k].grid.name, state_[k].closure));
          },
          {moved}, "dual_ready");
    }
  }

  void write_snapshot() override {
    for (std::size_t k = 0; k < grids_.size(); ++k) {
      const std::vector<double> w =
          grid_velocity(grids_[k], moving_[k]->initial_points(), clock_.time_s);
      const io::Field fields[] = {{"dual_volume", 1, grids_[k].dual.volume},
                                  {"grid_velocity", 3, w}};
      const auto file =
          out_ / "solution" / fmt::format("{}_{:06d}.vtu", grids_[k].grid.name, clock_.step);
      io::write_vtu(file, grids_[k].grid.mesh, fields);
      pvd_.add(clock_.time_s, static_cast<int>(k), file, grids_[k].grid.name);
    }
    pvd_.write();
  }

  void checkpoint(io::CheckpointData& data) const override {
    for (const PreparedGrid& g : grids_) {
      std::vector<double> x;
      x.reserve(3 * g.grid.mesh.points().size());
      for (const Vec3& p : g.grid.mesh.points()) x.insert(x.end(), {p.x, p.y, p.z});
      data.reals["grids/" + g.grid.name + "/points"] = std::move(x);
    }
  }

  void finish() override {
    for (std::size_t k = 0; k < grids_.size(); ++k)
      fmt::print("grid '{}': centroid ({:.6f}, {:.6f}, {:.6f}) m, dual volume {:.12e} m^3\n",
                 grids_[k].grid.name, state_[k].centroid.x, state_[k].centroid.y,
                 state_[k].centroid.z, state_[k].volume);
  }

 private:
  std::vector<PreparedGrid> grids_;
  std::vector<GridState> state_;
  std::vector<std::unique_ptr<coupling::MovingGrid>> moving_;
  const coupling::Clock& clock_;
  std::filesystem::path out_;
  io::PvdSeries pvd_;
};

}  // namespace

std::unique_ptr<Participant> make_grid_participant(std::vector<PreparedGrid> grids,
                                                   const coupling::Clock& clock,
                                                   const std::filesystem::path& out) {
  return std::make_unique<GridParticipant>(std::move(grids), clock, out);
}

}  // namespace mtsflow::app
