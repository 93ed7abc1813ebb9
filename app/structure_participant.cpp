// The carrier wing's modal structure (paper section 2.3; docs/theory/structure.md): released at
// t = 0 from its static deflection under the store's weight (and with its initial modal rates),
// it vibrates in vacuum, or, with a [flow], under the generalized forces Q = Phi^T F of the
// pressure on its wall marker while the flow's grid follows its modal displacement
// (docs/theory/coupling.md). Records the modal coordinates, energy, tip deflections (and the
// generalized forces when coupled), and writes the deforming wing surface.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "app/flow_participant.hpp"
#include "app/modal.hpp"
#include "app/participant.hpp"
#include "app/structure_participant.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/modal_motion.hpp"
#include "engine/coupling/structural_transfer.hpp"
#include "engine/motion/wall_distance.hpp"
#include "engine/structure/agard445.hpp"
#include "engine/structure/modal_model.hpp"
#include "engine/structure/silms.hpp"
#include "engine/structure/static_deflection.hpp"
#include "engine/structure/surface_modes.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtp_writer.hpp"

namespace mtsflow::app {
namespace {

constexpr int span_points = 13, chord_points = 21;

/// The AGARD 445.6 planform as a quadrilateral surface on z = 0 (marker "wing"); the last two
/// points are the tip leading and trailing edges.
mesh::Mesh wing_surface() {
  const auto& p = structure::agard445::planform;
  mesh::Mesh m;
  for (int j = 0; j < span_points; ++j)
    for (int i = 0; i < chord_points; ++i) {
      const double y = p.semi_span_m * j / (span_points - 1);
      m.add_point({p.leading_edge_x_m(y) + p.chord_m(y) * i / (chord_points - 1), y, 0.0});
    }
  for (int j = 0; j + 1 < span_points; ++j)
    for (int i = 0; i + 1 < chord_points; ++i) {
      const mesh::Index a = j * chord_points + i;
      m.add_boundary_face(
          "wing", std::array<mesh::Index, 4>{a, a + 1, a + 1 + chord_points, a + chord_points});
    }
  return m;
}

/// The distance of every vertex of a grid to one of its markers (exact, Embree).
std::vector<double> marker_distances(const mesh::Mesh& mesh, const std::string& marker) {
  motion::WallSurface wall;
  motion::append_wall(mesh, marker, wall);
  const motion::WallDistance distance(wall.points_m, wall.triangles);
  std::vector<double> d(mesh.points().size());
  distance.compute(mesh.points(), d);
  return d;
}

class StructureParticipant final : public Participant {
 public:
  StructureParticipant(const io::StructureSpec& spec, const coupling::Clock& clock,
                       std::filesystem::path out, FlowParticipant* flow)
      : spec_(spec),
        flow_(flow),
        model_(load_model(spec)),
        integrator_(model_, clock.step_s),
        clock_(clock),
        out_(std::move(out)),
        surface_(wing_surface()),
        modes_(model_.shapes, surface_.points(), "structure.modes_file"),
        pvd_(out_ / "wing.pvd") {
    const structure::StaticDeflection released(model_, spec.attachment_point_m,
                                               spec.release_load_n);
    Eigen::VectorXd rate = Eigen::VectorXd::Zero(model_.mode_count());
    for (int k = 0;
         k < model_.mode_count() && k < static_cast<int>(spec.initial_modal_velocity.size()); ++k)
      rate[k] = spec.initial_modal_velocity[static_cast<std::size_t>(k)];
    integrator_.reset(released.xi(), rate, 0.0);
    force_ = Eigen::VectorXd::Zero(model_.mode_count());
    if (flow_) couple();
    x0_.assign(surface_.points().begin(), surface_.points().end());
    spdlog::info(
        "structure: {} modes, released from the static deflection under ({}, {}, {}) N "
        "at ({}, {}, {}) m; tip deflections {:.3f} / {:.3f} mm (LE / TE)",
        model_.mode_count(), spec.release_load_n.x, spec.release_load_n.y, spec.release_load_n.z,
        spec.attachment_point_m.x, spec.attachment_point_m.y, spec.attachment_point_m.z,
        1e3 * tip_dz(span_points * chord_points - chord_points),
        1e3 * tip_dz(span_points * chord_points - 1));
  }

  std::vector<io::Column> columns() const override {
    std::vector<io::Column> c;
    for (int k = 1; k <= model_.mode_count(); ++k)
      c.push_back({fmt::format("wing.xi_{}", k), "m kg^0.5"});
    for (int k = 1; k <= model_.mode_count(); ++k)
      c.push_back({fmt::format("wing.xidot_{}", k), "m kg^0.5/s"});
    c.push_back({"wing.energy", "J"});
    c.push_back({"wing.tip_le_dz", "m"});
    c.push_back({"wing.tip_te_dz", "m"});
    if (flow_)
      for (int k = 1; k <= model_.mode_count(); ++k)
        c.push_back({fmt::format("wing.Q_{}", k), "N m kg^-0.5"});
    return c;
  }

  void record(std::vector<double>& row) const override {
    for (int k = 0; k < model_.mode_count(); ++k) row.push_back(integrator_.xi()[k]);
    for (int k = 0; k < model_.mode_count(); ++k) row.push_back(integrator_.xi_dot()[k]);
    row.push_back(structure::modal_energy(model_, integrator_.xi(), integrator_.xi_dot()));
    row.push_back(tip_dz(span_points * chord_points - chord_points));
    row.push_back(tip_dz(span_points * chord_points - 1));
    if (flow_)
      for (int k = 0; k < model_.mode_count(); ++k) row.push_back(force_[k]);
  }

  void start() override {
    if (flow_) force_ = generalized_forces();
  }

  void add_stages(graph::PhysicalStepGraph& step) override {
    // In vacuum no aerodynamic force (Q = 0) after release; with a flow, Q^n of the loads of
    // t^n (SILMS extrapolates it to the step's middle with Q^(n-1)).
    // The structure's steps of the physical step: a sub-cycle node firing its SILMS step
    // `substeps_` times (1 in the fully coupled schedule, where the structure's step is the
    // flow's; the MTS schedule's ROM/CSD sub-cycle is this node with n = CFD step / ts).
    if (!spec_.hold) {
      substep_.add("structure (SILMS)", [this] { integrator_.step(force_); });
      step.add_repeat(graph::Phase::advance, "structure sub-cycle", substep_,
                      [this](std::int64_t k) { return k >= substeps_; });
    }
    if (flow_)
      step.add(graph::Phase::loads, "generalized_forces",
               [this] { force_ = generalized_forces(); });
  }

  void write_snapshot() override {
    const std::vector<Vec3> w = modes_.displacements_m(integrator_.xi());
    std::vector<double> dz(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      surface_.point(static_cast<mesh::Index>(k)) = x0_[k] + w[k];
      dz[k] = w[k].z;
    }
    const io::Field fields[] = {{"dz", 1, dz}};
    const auto file = out_ / "wing" / fmt::format("wing_{:06d}.vtp", clock_.step);
    io::write_vtp(file, surface_, 0, fields);
    pvd_.add(clock_.time_s, 0, file, "wing");
    pvd_.write();
  }

  void checkpoint(io::CheckpointData& data) const override {
    if (flow_) data.reals["structure/force"] = {force_.data(), force_.data() + force_.size()};
    const structure::SilmsState s = integrator_.state();
    data.reals["structure/xi"] = {s.xi.data(), s.xi.data() + s.xi.size()};
    data.reals["structure/xi_dot"] = {s.xi_dot.data(), s.xi_dot.data() + s.xi_dot.size()};
    data.reals["structure/previous_force"] = {s.previous_force.data(),
                                              s.previous_force.data() + s.previous_force.size()};
    data.integers["structure/step"] = {s.step};
  }

  void finish() override {
    plot_history(
        out_ / "history.csv", {"wing.xi_*"}, out_ / "wing_modes.png",
        out_ / "wing_modes_spectrum.png",
        flow_ ? (spec_.hold ? "AGARD 445.6 held in the flow" : "AGARD 445.6 coupled with the flow")
              : "AGARD 445.6 free vibration in vacuum");
  }

 private:
  double tip_dz(int point) const { return modes_.dz().row(point).dot(integrator_.xi()); }

  /// Q = Phi^T F of the flow's pressure on the wall marker.
  Eigen::VectorXd generalized_forces() const {
    return transfer_->generalized_forces(
        flow_->nodal_pressure_forces(spec_.wall_marker, "structure.wall_marker"));
  }

  /// With a flow: the transfer at the wall marker's vertices, and the flow's grid deformed by
  /// the modes (the provisional fields of engine/coupling/modal_motion.hpp).
  void couple() {
    const PreparedGrid& g = flow_->grid();
    const mesh::BoundaryMetrics* wall = nullptr;
    for (const mesh::BoundaryMetrics& b : g.dual.boundary)
      if (b.marker == spec_.wall_marker) wall = &b;
    if (!wall)
      throw InputError(fmt::format("key 'structure.wall_marker': '{}' is not a marker of grid '{}'",
                                   spec_.wall_marker, g.grid.name));
    std::vector<Vec3> points;
    for (mesh::Index v : wall->vertices) points.push_back(g.grid.mesh.point(v));
    transfer_ = coupling::make_modal_wall_transfer(model_.shapes, points, "structure.modes_file");
    flow_->set_motion_source(coupling::modal_motion_source(
        coupling::modal_deformation_fields(
            model_.shapes, g.grid.mesh.points(), marker_distances(g.grid.mesh, spec_.wall_marker),
            spec_.deformation_radius_m, "structure.deformation_radius_m"),
        [this]() -> const Eigen::VectorXd& { return integrator_.xi(); }));
    spdlog::info("structure coupled with the flow on grid '{}': {} wall vertices of '{}'{}",
                 g.grid.name, points.size(), spec_.wall_marker,
                 spec_.hold ? ", held at its initial state" : "");
  }

  const io::StructureSpec& spec_;
  FlowParticipant* flow_;
  structure::ModalModel model_;
  structure::SilmsIntegrator integrator_;
  std::unique_ptr<coupling::WallTransfer> transfer_;
  const coupling::Clock& clock_;
  std::filesystem::path out_;
  mesh::Mesh surface_;
  structure::SurfaceModes modes_;
  io::PvdSeries pvd_;
  std::vector<Vec3> x0_;
  Eigen::VectorXd force_;  ///< Q at the current time (zero in vacuum)
  graph::StageGraph substep_{"structure_step"};
  std::int64_t substeps_ = 1;  ///< structure steps per physical step
};

}  // namespace

std::unique_ptr<Participant> make_structure_participant(const io::StructureSpec& spec,
                                                        const coupling::Clock& clock,
                                                        const std::filesystem::path& out,
                                                        FlowParticipant* flow) {
  return std::make_unique<StructureParticipant>(spec, clock, out, flow);
}

}  // namespace mtsflow::app
