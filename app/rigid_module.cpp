// The store as a 6-DOF rigid body in free flight under gravity (paper section 2.4;
// docs/theory/rigid-body.md). Records the trajectory in CFD axes (x aft, y right wing, z up), the
// attitude, the body rates and the invariants (energy, angular momentum).
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <numbers>

#include "app/run_module.hpp"
#include "engine/rigid/attitude.hpp"
#include "engine/rigid/dynamics.hpp"
#include "engine/rigid/frames.hpp"
#include "engine/rigid/integrator.hpp"
#include "engine/rigid/invariants.hpp"
#include "engine/rigid/mass_properties.hpp"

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

class RigidModule final : public RunModule {
 public:
  RigidModule(const io::RigidSpec& spec, const RunClock& clock, std::filesystem::path out)
      : body_(make_body(spec)),
        integrator_(body_, initial_state(spec)),
        origin_cfd_(rigid::to_eigen(spec.position_m)),
        clock_(clock),
        out_(std::move(out)) {
    spdlog::info("rigid body: {} kg, attitude as {}", spec.mass_kg,
                 spec.quaternion ? "quaternion" : "Euler angles");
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
};

}  // namespace

std::unique_ptr<RunModule> make_rigid_module(const io::RigidSpec& spec, const RunClock& clock,
                                             const std::filesystem::path& out) {
  return std::make_unique<RigidModule>(spec, clock, out);
}

}  // namespace mtsflow::app
