// `mtsflow run` on a case with [flow] and [rigid]: the flow's grid moves rigidly with the body's
// 6-DOF state and the pressure loads on the body's wall marker drive it, through the same
// physical-step graph. A box whose floor is the body's surface, in a stream at incidence: the
// loads handed to the 6-DOF equal the wall loads the flow integrates at every step, and the body's
// first two steps satisfy the Newton-Euler equations (the implicit midpoint rule with those loads,
// held on the first step and extrapolated on the second) to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "engine/rigid/dynamics.hpp"
#include "engine/rigid/frames.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"

namespace {

namespace fs = std::filesystem;
using mtsflow::test::mtsflow;
using mtsflow::test::scratch;
namespace rigid = mtsflow::rigid;

constexpr double alpha_deg = 6.0, step_s = 2e-3;

/// A 1 m x 0.5 m x 0.5 m box whose floor zmin is the body's wall (a slip wall), in a Mach 0.6
/// stream at 6 deg, starting from the steady flow (so that the loads of t = 0 are not zero); the
/// whole grid is carried by a 4.124 kg body whose centre of mass is the floor's centre.
std::string rigid_flow_case(int steps) {
  std::string text = "[case]\nname = \"rigid-flow\"\n[time]\nstep_s = " + std::to_string(step_s) +
                     "\nsteps = " + std::to_string(steps) + R"(
[[grid]]
name = "box"
[grid.mesh]
source = "structured_box"
element = "mixed"
min_m = [0.0, 0.0, 0.0]
max_m = [1.0, 0.5, 0.5]
cells = [6, 3, 3]
perturbation = 0.1
[flow]
mode = "unsteady"
mach = 0.6
angle_of_attack_deg = )" +
                     std::to_string(alpha_deg) +
                     R"(
pressure_pa = 12111.8
temperature_K = 216.65
inner_iterations = 5
initial = "steady"
initial_orders = 4.0
initial_iterations = 200
second_order = true
reference_area_m2 = 1.0
reference_length_m = 1.0
moment_centre_m = [0.5, 0.25, 0.0]
[[flow.boundary]]
marker = "zmin"
kind = "slip_wall"
)";
  for (const char* m : {"xmin", "xmax", "ymin", "ymax", "zmax"})
    text += "[[flow.boundary]]\nmarker = \"" + std::string(m) + "\"\nkind = \"farfield\"\n";
  return text + R"([rigid]
position_m = [0.5, 0.25, 0.0]
wall_marker = "zmin"
)";
}

struct RigidRun {
  mtsflow::io::HistoryData history;
  rigid::StateVector state;  ///< at the end
};

RigidRun run(const std::string& name, int steps) {
  const fs::path dir = scratch(name);
  std::ofstream(dir / "case.toml") << rigid_flow_case(steps);
  const auto r =
      mtsflow("--output " + (dir / "out").string() + " run " + (dir / "case.toml").string());
  EXPECT_EQ(r.code, 0) << r.output;
  RigidRun out{mtsflow::io::read_history((dir / "out/history.h5").string()), {}};
  const std::vector<double> y =
      mtsflow::io::read_checkpoint((dir / "out/checkpoint.h5").string()).reals.at("rigid/state");
  EXPECT_EQ(y.size(), 13u);
  for (int k = 0; k < 13; ++k) out.state(k) = y[static_cast<std::size_t>(k)];
  return out;
}

/// The loads of history row n in earth axes (the 6-DOF's input): T (F, M), CFD -> earth.
rigid::Loads loads_of(const mtsflow::io::HistoryData& h, std::size_t n) {
  rigid::Loads l;
  const Eigen::Vector3d f(h.column("store.Fx")[n], h.column("store.Fy")[n],
                          h.column("store.Fz")[n]);
  const Eigen::Vector3d m(h.column("store.Mx")[n], h.column("store.My")[n],
                          h.column("store.Mz")[n]);
  l.force_earth_N = rigid::cfd_to_earth(f);
  l.moment_earth_N_m = rigid::cfd_to_earth(m);
  return l;
}

TEST(RigidFlowCli, TheLoadsHandedToTheBodyAreTheWallLoadsOfEachStep) {
  const RigidRun r = run("rigid_flow_loads", 3);
  const mtsflow::io::HistoryData& h = r.history;
  ASSERT_EQ(h.rows(), 4u);
  // The flow's coefficients over its walls (the floor only) with q S = q (S = 1 m^2): the force
  // is q (CD d + CL l + CS y), d = (cos a, 0, sin a), l = (-sin a, 0, cos a).
  const double gamma = 1.4, a = alpha_deg * std::numbers::pi / 180.0;
  const double q = 0.5 * gamma * 12111.8 * 0.6 * 0.6;
  for (std::size_t n = 0; n < h.rows(); ++n) {
    const double cd = h.column("cd")[n], cl = h.column("cl")[n], cs = h.column("cs")[n];
    const double fx = q * (cd * std::cos(a) - cl * std::sin(a));
    const double fz = q * (cd * std::sin(a) + cl * std::cos(a));
    const double scale = q * (std::abs(cd) + std::abs(cl) + std::abs(cs));
    EXPECT_NEAR(h.column("store.Fx")[n], fx, 1e-12 * scale) << n;
    EXPECT_NEAR(h.column("store.Fy")[n], q * cs, 1e-12 * scale) << n;
    EXPECT_NEAR(h.column("store.Fz")[n], fz, 1e-12 * scale) << n;
  }
  EXPECT_GT(std::abs(h.column("store.Fz")[0]), 100.0);  // not small: tens of kg of normal force
  // At t = 0 the centre of mass is the moment centre: the pitching moments agree.
  EXPECT_NEAR(h.column("store.My")[0], q * h.column("cm")[0],
              1e-12 * std::abs(q * h.column("cm")[0]));
  EXPECT_NE(h.column("store.My")[0], 0.0);
  // The grid moved with the body: the body dropped or rose, and pitched.
  EXPECT_NE(h.column("store.z").back(), h.column("store.z").front());
  EXPECT_NE(h.column("store.pitch").back(), 0.0);
}

TEST(RigidFlowCli, TheFirstStepsSatisfyTheNewtonEulerEquationsWithThoseLoads) {
  const RigidRun one = run("rigid_flow_1", 1), two = run("rigid_flow_2", 2);
  rigid::MassProperties m;  // the [rigid] defaults: the reference store
  m.mass_kg = 4.124;
  m.ix_kg_m2 = 0.009;
  m.iy_kg_m2 = 0.122;
  m.iz_kg_m2 = 0.126;
  m.ixz_kg_m2 = 0.002;
  const rigid::RigidBody body = rigid::make_rigid_body(m);
  const rigid::StateVector y0 = rigid::pack_state(rigid::RigidState{});  // at rest, level
  const rigid::StateVector& y1 = one.state;
  const rigid::StateVector& y2 = two.state;
  // Both runs take the same first step (a run does not look ahead): its state is run one's end.
  for (const char* c : {"store.x", "store.z", "store.pitch", "store.q", "store.Fz"})
    EXPECT_EQ(one.history.column(c)[1], two.history.column(c)[1]) << c;
  const rigid::Loads l0 = loads_of(two.history, 0), l1 = loads_of(two.history, 1);
  // Step 1: the loads of t = 0 held; step 2: extrapolated to the middle, L0 + 1.5 (L1 - L0).
  const rigid::Loads mid2 = rigid::blend_loads(l0, l1, 1.5);
  const auto check = [&](const rigid::StateVector& a, const rigid::StateVector& b,
                         const rigid::Loads& loads, int step) {
    const rigid::StateVector rate =
        rigid::rigid_derivative(body, rigid::AttitudeKind::quaternion, 0.5 * (a + b), loads);
    const rigid::StateVector change = (b - a) / step_s;
    for (int k = 0; k < 13; ++k)
      EXPECT_NEAR(change(k), rate(k), 1e-9 * (1.0 + rate.cwiseAbs().maxCoeff()))
          << "step " << step << ", component " << k;
  };
  check(y0, y1, l0, 1);
  check(y1, y2, mid2, 2);
  // The aerodynamic loads matter: without them the first step would be a free fall.
  const rigid::StateVector free_fall =
      rigid::rigid_derivative(body, rigid::AttitudeKind::quaternion, 0.5 * (y0 + y1), {});
  EXPECT_GT(std::abs((y1(5) - y0(5)) / step_s - free_fall(5)), 1.0);
}

}  // namespace
