// The carrier wing's modal structure in vacuum: released at t = 0 from its static deflection under
// the store's weight, it vibrates freely (paper section 2.3; docs/theory/structure.md). Records the
// modal coordinates, energy and tip deflections, and writes the deforming wing surface.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "app/modal.hpp"
#include "app/run_module.hpp"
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

class StructureModule final : public RunModule {
 public:
  StructureModule(const io::StructureSpec& spec, const RunClock& clock, std::filesystem::path out)
      : model_(load_model(spec)),
        integrator_(model_, clock.step_s),
        clock_(clock),
        out_(std::move(out)),
        surface_(wing_surface()),
        modes_(model_.shapes, surface_.points(), "structure.modes_file"),
        pvd_(out_ / "wing.pvd") {
    const structure::StaticDeflection released(model_, spec.attachment_point_m,
                                               spec.release_load_n);
    integrator_.reset(released.xi(), Eigen::VectorXd::Zero(model_.mode_count()), 0.0);
    zero_force_ = Eigen::VectorXd::Zero(model_.mode_count());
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
    return c;
  }

  void record(std::vector<double>& row) const override {
    for (int k = 0; k < model_.mode_count(); ++k) row.push_back(integrator_.xi()[k]);
    for (int k = 0; k < model_.mode_count(); ++k) row.push_back(integrator_.xi_dot()[k]);
    row.push_back(structure::modal_energy(model_, integrator_.xi(), integrator_.xi_dot()));
    row.push_back(tip_dz(span_points * chord_points - chord_points));
    row.push_back(tip_dz(span_points * chord_points - 1));
  }

  std::vector<graph::StageGraph::StageId> add_stages(graph::StageGraph& g) override {
    // In vacuum: no aerodynamic force (Q = 0) after release.
    return {g.add("structure (SILMS)", [this] { integrator_.step(zero_force_); })};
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
    const structure::SilmsState s = integrator_.state();
    data.reals["structure/xi"] = {s.xi.data(), s.xi.data() + s.xi.size()};
    data.reals["structure/xi_dot"] = {s.xi_dot.data(), s.xi_dot.data() + s.xi_dot.size()};
    data.reals["structure/previous_force"] = {s.previous_force.data(),
                                              s.previous_force.data() + s.previous_force.size()};
    data.integers["structure/step"] = {s.step};
  }

  void finish() override {
    plot_history(out_ / "history.csv", {"wing.xi_*"}, out_ / "wing_modes.png",
                 out_ / "wing_modes_spectrum.png", "AGARD 445.6 free vibration in vacuum");
  }

 private:
  double tip_dz(int point) const { return modes_.dz().row(point).dot(integrator_.xi()); }

  structure::ModalModel model_;
  structure::SilmsIntegrator integrator_;
  const RunClock& clock_;
  std::filesystem::path out_;
  mesh::Mesh surface_;
  structure::SurfaceModes modes_;
  io::PvdSeries pvd_;
  std::vector<Vec3> x0_;
  Eigen::VectorXd zero_force_;
};

}  // namespace

std::unique_ptr<RunModule> make_structure_module(const io::StructureSpec& spec,
                                                 const RunClock& clock,
                                                 const std::filesystem::path& out) {
  return std::make_unique<StructureModule>(spec, clock, out);
}

}  // namespace mtsflow::app
