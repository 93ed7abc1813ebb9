// The store as a 6-DOF rigid body (paper section 2.4; docs/theory/rigid-body.md): in free flight
// under gravity, or, with a [flow], carrying the flow's grid rigidly and driven by the pressure
// loads on its wall marker "store" about its centre of mass (the body leads the step: it advances
// with the loads of t^n, extrapolated by the integrator, then the grid moves to its pose at
// t^(n+1)). Records the trajectory in CFD axes (x aft, y right wing, z up), the attitude, the
// body rates and the invariants (energy, angular momentum), and the loads when coupled.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <numbers>
#include <optional>
#include <utility>

#include "app/grids.hpp"
#include "app/structure_participant.hpp"
#include "engine/coupling/body_loads.hpp"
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

class RigidParticipant final : public Participant {
 public:
  RigidParticipant(const io::Case& c, const coupling::Clock& clock, std::filesystem::path out,
                   FlowParticipant* flow)
      : flow_(flow),
        marker_(c.rigid->wall_marker),
        body_(make_body(*c.rigid)),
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
    }
    initial_rotation_ = rigid::body_to_earth(integrator_.state().attitude);
    if (flow_)
      flow_->set_motion_source(
          coupling::rigid_body_motion_source([this] { return pose(); }, c.rigid->position_m));
  }

  std::vector<io::Column> columns() const override {
    std::vector<io::Column> c;
    for (const char* a : {"x", "y", "z"}) c.push_back({fmt::format("store.{}", a), "m"});
    for (const char* a : {"roll", "pitch", "yaw"}) c.push_back({fmt::format("store.{}", a), "deg"});
    for (const char* a : {"u", "v", "w"}) c.push_back({fmt::format("store.{}", a), "m/s"});
    for (const char* a : {"p", "q", "r"}) c.push_back({fmt::format("store.{}", a), "rad/s"});
    c.push_back({"store.energy", "J"});
    c.push_back({"store.angular_momentum", "kg m^2/s"});
    if (flow_) {
      for (const char* a : {"x", "y", "z"}) c.push_back({fmt::format("store.F{}", a), "N"});
      for (const char* a : {"x", "y", "z"}) c.push_back({fmt::format("store.M{}", a), "N m"});
    }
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
    if (flow_)
      row.insert(row.end(),
                 {loads_.force_cfd_n.x, loads_.force_cfd_n.y, loads_.force_cfd_n.z,
                  loads_.moment_cfd_n_m.x, loads_.moment_cfd_n_m.y, loads_.moment_cfd_n_m.z});
  }

  void start() override {
    if (flow_) loads_ = body_loads();
  }

  void add_stages(graph::PhysicalStepGraph& step) override {
    // Gravity is the body's own; the flow's loads of t^n (CFD axes) turned into earth axes.
    step.add(graph::Phase::advance, "rigid body (6-DOF)", [this] {
      if (!flow_) {  // free flight
        integrator_.step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), clock_.step_s);
        return;
      }
      integrator_.step(rigid::cfd_to_earth(rigid::to_eigen(loads_.force_cfd_n)),
                       rigid::cfd_to_earth(rigid::to_eigen(loads_.moment_cfd_n_m)), clock_.step_s,
                       rigid::Axes::earth);
    });
    if (flow_) step.add(graph::Phase::loads, "store_loads", [this] { loads_ = body_loads(); });
  }

  /// The body's rotation since t = 0 in CFD axes: T R(t) R(0)^T T, T = diag(-1, 1, -1).
  Eigen::Matrix3d rotation_cfd() const {
    const Eigen::Matrix3d t = rigid::cfd_to_earth_rotation();
    return t * rigid::body_to_earth(integrator_.state().attitude) * initial_rotation_.transpose() *
           t;
  }

  /// The pose that carries the flow's grid: the centre of mass, the rotation since t = 0, the
  /// velocity and angular velocity, all in CFD axes (body rates turned by T R(t)).
  coupling::RigidPose pose() const {
    const rigid::RigidState& s = integrator_.state();
    const Eigen::Matrix3d r = rotation_cfd();
    const Eigen::Matrix3d body_to_cfd = rigid::body_to_cfd(rigid::body_to_earth(s.attitude));
    coupling::RigidPose p;
    p.point_m = rigid::to_vec3(rigid::earth_point_to_cfd(s.position_m, origin_cfd_));
    for (int i = 0; i < 3; ++i) p.rotation_rows[i] = {r(i, 0), r(i, 1), r(i, 2)};
    p.velocity_m_per_s = rigid::to_vec3(body_to_cfd * s.velocity_m_per_s);
    p.angular_velocity_rad_per_s = rigid::to_vec3(body_to_cfd * s.angular_velocity_rad_per_s);
    return p;
  }

  /// The pressure loads on the store's wall about its centre of mass, CFD and body axes.
  coupling::BodyLoads body_loads() const {
    const PreparedGrid& g = flow_->grid();
    const mesh::BoundaryMetrics* wall = nullptr;
    for (const mesh::BoundaryMetrics& b : g.dual.boundary)
      if (b.marker == marker_) wall = &b;
    const std::vector<Vec3> f = flow_->nodal_pressure_forces(marker_, "rigid.wall_marker");
    const rigid::RigidState& s = integrator_.state();
    return coupling::body_loads(
        g.grid.mesh.points(), wall->vertices, f,
        rigid::to_vec3(rigid::earth_point_to_cfd(s.position_m, origin_cfd_)),
        coupling::cfd_to_body(s));
  }

  /// The surface moved rigidly: x = c(t) + R_rel (x0 - c_geometry), with R_rel the body's
  /// rotation since t = 0 in CFD axes.
  void write_snapshot() override {
    if (!surface_) return;
    const rigid::RigidState& s = integrator_.state();
    const Eigen::Matrix3d r = rotation_cfd();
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
  FlowParticipant* flow_;
  std::string marker_;
  coupling::BodyLoads loads_;  ///< zero in free flight
  rigid::RigidBody body_;
  rigid::RigidIntegrator integrator_;
  Eigen::Vector3d origin_cfd_;
  const coupling::Clock& clock_;
  std::filesystem::path out_;
  io::PvdSeries pvd_;
  std::optional<mesh::Mesh> surface_;
  Vec3 surface_centre_;
  std::vector<Vec3> x0_;
  Eigen::Matrix3d initial_rotation_ = Eigen::Matrix3d::Identity();
};

}  // namespace

std::unique_ptr<Participant> make_rigid_participant(const io::Case& c, const coupling::Clock& clock,
                                                    const std::filesystem::path& out,
                                                    FlowParticipant* flow) {
  return std::make_unique<RigidParticipant>(c, clock, out, flow);
}

}  // namespace mtsflow::app
