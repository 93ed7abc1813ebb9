// The store as a 6-DOF rigid body in free flight under gravity (paper section 2.4;
// docs/theory/rigid-body.md). Records the trajectory in CFD axes (x aft, y right wing, z up), the
// attitude, the body rates and the invariants (energy, angular momentum).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <numbers>
#include <optional>
#include <utility>

#include "app/run_module.hpp"
#include "engine/rigid/attitude.hpp"
#include "engine/rigid/dynamics.hpp"
#include "engine/rigid/frames.hpp"
#include "engine/rigid/integrator.hpp"
#include "engine/rigid/invariants.hpp"
#include "engine/rigid/mass_properties.hpp"
#include "io/geometry/grids.hpp"
#include "io/geometry/shapes.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtp_writer.hpp"

namespace mtsflow::app {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

rigid::RigidBody make_body(const io::RigidSpec& s) {
  rigid::MassProperties m;
  m.mass_kg = s.mass_kg;
  m.ix_kg_m2 = s.inertia_kg_m2[0];
  m.iy_kg_m2 = s.inertia_kg_m2[1];
  m.iz_kg_m2 = s.inertia_kg_m2[2];
  m.ixy_kg_m2 = s.inertia_kg_m2[3];
  m.iyz_kg_m2 = s.inertia_kg_m2[4];
  m.ixz_kg_m2 = s.inertia_kg_m2[5];
  return rigid::make_rigid_body(m, {0.0, 0.0, s.gravity_m_per_s2}, "rigid.mass_kg",
                                "rigid.inertia_kg_m2");
}

rigid::RigidState initial_state(const io::RigidSpec& s) {
  rigid::RigidState x;
  x.position_m = Eigen::Vector3d::Zero();  // earth origin: the centre of mass at t = 0
  x.velocity_m_per_s = rigid::to_eigen(s.velocity_m_per_s);
  x.angular_velocity_rad_per_s = rigid::to_eigen(s.angular_velocity_rad_per_s);
  x.attitude = rigid::make_attitude(
      s.quaternion ? rigid::AttitudeKind::quaternion : rigid::AttitudeKind::euler,
      s.euler_angles_deg.x * deg, s.euler_angles_deg.y * deg, s.euler_angles_deg.z * deg);
  return x;
}

/// The store's surface from the reference geometry's coarse store grid, and its centre of mass.
std::pair<mesh::Mesh, Vec3> store_surface(const io::Case& c, const std::filesystem::path& cache) {
  const geometry::ReferenceGeometry g = reference_geometry(c);
  const geometry::CachedGrid grid =
      geometry::cached_grid(geometry::GridKind::store, g, geometry::MeshLevel::coarse, cache);
  return {geometry::extract_surface(grid.mesh, "store"),
          geometry::store_placement(g.store).centre_of_mass_m};
}

class RigidModule final : public RunModule {
 public:
  RigidModule(const io::Case& c, const RunClock& clock, std::filesystem::path out)
      : body_(make_body(*c.rigid)),
        integrator_(body_, initial_state(*c.rigid)),
        origin_cfd_(rigid::to_eigen(c.rigid->position_m)),
        clock_(clock),
        out_(std::move(out)),
        pvd_(out_ / "store.pvd") {
    spdlog::info("rigid body: {} kg, attitude as {}", c.rigid->mass_kg,
                 c.rigid->quaternion ? "quaternion" : "Euler angles");
    if (c.rigid->write_surface) {
      auto [surface, centre] = store_surface(c, out_ / "cache");
      surface_ = std::move(surface);
      surface_centre_ = centre;
      x0_.assign(surface_->points().begin(), surface_->points().end());
      initial_rotation_ = rigid::body_to_earth(integrator_.state().attitude);
    }
  }

  std::vector<io::Column> columns() const override {
    std::vector<io::Column> c;
    for (const char* a : {"x", "y", "z"}) c.push_back({fmt::format("store.{}", a), "m"});
    for (const char* a : {"roll", "pitch", "yaw"}) c.push_back({fmt::format("store.{}", a), "deg"});
    for (const char* a : {"u", "v", "w"}) c.push_back({fmt::format("store.{}", a), "m/s"});
    for (const char* a : {"p", "q", "r"}) c.push_back({fmt::format("store.{}", a), "rad/s"});
    c.push_back({"store.energy", "J"});
    c.push_back({"store.angular_momentum", "kg m^2/s"});
    return c;
  }

  void record(std::vector<double>& row) const override {
    const rigid::RigidState& s = integrator_.state();
    const Eigen::Vector3d x = rigid::earth_point_to_cfd(s.position_m, origin_cfd_);
    const Eigen::Vector3d e = rigid::euler_angles_rad(s.attitude) / deg;
    row.insert(row.end(), {x.x(), x.y(), x.z(), e.x(), e.y(), e.z()});
    for (int k = 0; k < 3; ++k) row.push_back(s.velocity_m_per_s[k]);
    for (int k = 0; k < 3; ++k) row.push_back(s.angular_velocity_rad_per_s[k]);
    row.push_back(rigid::kinetic_energy_J(body_, s) + rigid::potential_energy_J(body_, s));
    row.push_back(rigid::angular_momentum_earth(body_, s).norm());
  }

  std::vector<graph::StageGraph::StageId> add_stages(graph::StageGraph& g) override {
    // Free flight: gravity only (the body adds it); no aerodynamic loads yet.
    return {g.add("rigid body (6-DOF)", [this] {
      integrator_.step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), clock_.step_s);
    })};
  }

  /// The surface moved rigidly: x = c(t) + R_rel (x0 - c_geometry), with R_rel the body's
  /// rotation since t = 0 in CFD axes (T R(t) R(0)^T T, T = diag(-1, 1, -1)).
  void write_snapshot() override {
    if (!surface_) return;
    const rigid::RigidState& s = integrator_.state();
    const Eigen::Matrix3d t = rigid::cfd_to_earth_rotation();
    const Eigen::Matrix3d r =
        t * rigid::body_to_earth(s.attitude) * initial_rotation_.transpose() * t;
    const Eigen::Vector3d c = rigid::earth_point_to_cfd(s.position_m, origin_cfd_);
    const Eigen::Vector3d c0 = rigid::to_eigen(surface_centre_);
    for (std::size_t k = 0; k < x0_.size(); ++k)
      surface_->point(static_cast<mesh::Index>(k)) =
          rigid::to_vec3(c + r * (rigid::to_eigen(x0_[k]) - c0));
    const auto file = out_ / "store" / fmt::format("store_{:06d}.vtp", clock_.step);
    io::write_vtp(file, *surface_, 0, {});
    pvd_.add(clock_.time_s, 0, file, "store");
    pvd_.write();
  }

  void checkpoint(io::CheckpointData& data) const override {
    const rigid::StateVector y = rigid::pack_state(integrator_.state());
    data.reals["rigid/state"] = {y.data(), y.data() + y.size()};
  }

  void finish() override {
    plot_history(out_ / "history.csv", {"store.[xyz]"}, out_ / "store_trajectory.png", {},
                 "Store trajectory (CFD axes: x aft, y right wing, z up)");
    plot_history(out_ / "history.csv", {"store.roll", "store.pitch", "store.yaw"},
                 out_ / "store_attitude.png", {}, "Store attitude (earth axes)");
  }

 private:
  rigid::RigidBody body_;
  rigid::RigidIntegrator integrator_;
  Eigen::Vector3d origin_cfd_;
  const RunClock& clock_;
  std::filesystem::path out_;
  io::PvdSeries pvd_;
  std::optional<mesh::Mesh> surface_;
  Vec3 surface_centre_;
  std::vector<Vec3> x0_;
  Eigen::Matrix3d initial_rotation_ = Eigen::Matrix3d::Identity();
};

}  // namespace

std::unique_ptr<RunModule> make_rigid_module(const io::Case& c, const RunClock& clock,
                                             const std::filesystem::path& out) {
  return std::make_unique<RigidModule>(c, clock, out);
}

}  // namespace mtsflow::app
