// Dual time stepping on moving grids: a uniform stream stays uniform to round-off on a mixed,
// perturbed grid that translates and rotates rigidly (the grid is moved and its dual rebuilt
// every physical step, face speeds from engine/motion/ale_face_speed.hpp), with BDF1 and BDF2,
// first and second order, LU-SGS and SGS: the discrete geometric conservation law. The same on a
// deforming grid (the analytic box deformation, face speeds from the swept volumes of
// engine/mesh/swept_volume.hpp matched to the BDF1 / BDF2 volume terms), with a negative control:
// BDF1 face speeds in a BDF2 run break the uniform stream.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>

#include "engine/core/error.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/swept_volume.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/ale_face_speed.hpp"
#include "engine/motion/deformation.hpp"
#include "engine/motion/rigid_motion.hpp"

namespace mtsflow::flow {
namespace {

struct MovingGrid {
  mesh::Mesh mesh;
  std::vector<Vec3> x0;
  mesh::MedianDual dual;
  FlowGeometry geometry;
  mesh::RigidMotion motion{{20.0, -5.0, 8.0}, {0.6, -0.9, 1.2}, {0.5, 0.5, 0.5}};

  /// Moves the grid to time t and refreshes its dual and face speeds.
  void move_to(double t) {
    motion::apply_rigid_motion(motion, x0, t, mesh.points());
    dual = mesh::build_median_dual(mesh);
    const motion::RigidVelocity v{motion.velocity_m_per_s, motion.angular_velocity_rad_per_s,
                                  motion::rigid_position(motion, motion.centre_m, t)};
    motion::rigid_face_speeds(dual, mesh.points(), v, geometry.edge_face_speed,
                              geometry.boundary_face_speed, geometry.vertex_velocity);
  }
};

std::unique_ptr<MovingGrid> moving_grid() {
  auto g = std::make_unique<MovingGrid>();
  mesh::BoxSpec s;
  s.cells = {5, 5, 4};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.15;
  g->mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(g->mesh, "box");
  g->x0.assign(g->mesh.points().begin(), g->mesh.points().end());
  g->dual = mesh::build_median_dual(g->mesh);
  g->geometry = make_flow_geometry(g->mesh.points(), g->dual,
                                   [](const std::string&) { return BoundaryKind::farfield; });
  g->move_to(0.0);
  return g;
}

class AleFreestream
    : public ::testing::TestWithParam<std::tuple<TimeScheme, bool, ImplicitScheme>> {};

TEST_P(AleFreestream, UniformStreamStaysUniformOnARigidlyMovingGrid) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.6, 5.0, 3.0, 7e4, 260.0});
  auto g = moving_grid();
  SolverOptions o;
  o.time = std::get<0>(GetParam());
  o.second_order = std::get<1>(GetParam());
  o.implicit = std::get<2>(GetParam());
  o.physical_step_s = 2e-3;
  o.cfl = 100.0;
  FlowSolver solver(gas, g->geometry, inf, o);
  for (int n = 1; n <= 50; ++n) {
    solver.begin_physical_step();
    g->move_to(n * o.physical_step_s);
    solver.geometry_changed();
    for (int k = 0; k < 3; ++k) solver.iterate();
  }
  const State5 ref = to_array(inf);
  const double scale[5] = {inf.rho, norm(inf.u), norm(inf.u), norm(inf.u), inf.p};
  double worst = 0.0;
  for (const State5& w : solver.primitive())
    for (std::size_t q = 0; q < 5; ++q) worst = std::max(worst, std::abs(w[q] - ref[q]) / scale[q]);
  EXPECT_LT(worst, 1e-12);
  // The grid really moved: its centre travelled 50 steps of 2e-3 s at 20 m/s in x.
  EXPECT_NEAR(motion::rigid_position(g->motion, g->motion.centre_m, 0.1).x, 2.5, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    DualTime, AleFreestream,
    ::testing::Values(std::tuple{TimeScheme::bdf1, false, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, false, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, true, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, true, ImplicitScheme::sgs}));

/// A perturbed mixed unit box deforming with the analytic box deformation (one period over 50
/// steps of 2e-3 s, boundary fixed).
struct DeformingGrid {
  mesh::Mesh mesh;
  std::vector<Vec3> x0, x_n;
  mesh::MedianDual dual;
  FlowGeometry geometry;
  mesh::SweptVolumes swept, previous;  ///< steps n -> n+1 and n-1 -> n
  motion::BoxDeformation deformation;
  bool inverted = false;       ///< some cell was inverted at some level
  double volume_change = 0.0;  ///< max |V^(n+1) / V^n - 1| over vertices and steps

  /// Moves the grid from its current level t^n to t^(n+1) = t, rebuilds its dual and sets the
  /// face speeds of the step for `scheme` (BDF1 on the first step).
  void step_to(double t, double dt, motion::GclScheme scheme, bool first) {
    x_n.assign(mesh.points().begin(), mesh.points().end());
    const std::vector<double> volume_n = dual.volume;
    motion::apply_deformation(deformation, x0, t, mesh.points());
    inverted = inverted || !mesh::compute_cell_quality(mesh).inverted.empty();
    dual = mesh::build_median_dual(mesh);
    for (std::size_t v = 0; v < volume_n.size(); ++v)
      volume_change = std::max(volume_change, std::abs(dual.volume[v] / volume_n[v] - 1.0));
    previous.edge.swap(swept.edge);
    previous.boundary.swap(swept.boundary);
    swept = mesh::compute_swept_volumes(mesh, dual, x_n, mesh.points());
    motion::deforming_face_speeds(swept, first ? nullptr : &previous, dt, scheme, x_n,
                                  mesh.points(), geometry.edge_face_speed,
                                  geometry.boundary_face_speed, geometry.vertex_velocity);
  }
};

std::unique_ptr<DeformingGrid> deforming_grid(double period_s) {
  auto g = std::make_unique<DeformingGrid>();
  mesh::BoxSpec s;
  s.cells = {5, 5, 4};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.15;
  g->mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(g->mesh, "box");
  g->x0.assign(g->mesh.points().begin(), g->mesh.points().end());
  g->dual = mesh::build_median_dual(g->mesh);
  g->geometry = make_flow_geometry(g->mesh.points(), g->dual,
                                   [](const std::string&) { return BoundaryKind::farfield; });
  g->deformation.amplitude_m = 0.05;
  g->deformation.angular_frequency_rad_per_s = 2.0 * std::numbers::pi / period_s;
  // At rest at t = 0 (sin 0 = 0), but moving: the solver sees a moving grid from the start.
  g->geometry.edge_face_speed.assign(g->dual.edge_area.size(), 0.0);
  g->geometry.boundary_face_speed.resize(g->dual.boundary.size());
  for (std::size_t m = 0; m < g->dual.boundary.size(); ++m)
    g->geometry.boundary_face_speed[m].assign(g->dual.boundary[m].vertices.size(), 0.0);
  g->geometry.vertex_velocity.assign(g->x0.size(), Vec3{});
  return g;
}

struct DeformingRun {
  double worst = 0.0;  ///< largest deviation from the free stream after the run
  double volume_change = 0.0;
  bool inverted = false;
};

/// 50 physical steps of a uniform stream on the deforming grid, face speeds for `speeds`.
DeformingRun run_deforming(TimeScheme time, bool second_order, ImplicitScheme implicit,
                           motion::GclScheme speeds) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.6, 5.0, 3.0, 7e4, 260.0});
  SolverOptions o;
  o.time = time;
  o.second_order = second_order;
  o.implicit = implicit;
  o.physical_step_s = 2e-3;
  o.cfl = 100.0;
  auto g = deforming_grid(50 * o.physical_step_s);
  FlowSolver solver(gas, g->geometry, inf, o);
  for (int n = 1; n <= 50; ++n) {
    solver.begin_physical_step();  // keeps U and V of level n
    g->step_to(n * o.physical_step_s, o.physical_step_s, speeds, n == 1);
    solver.geometry_changed();
    for (int k = 0; k < 3; ++k) solver.iterate();
  }
  const State5 ref = to_array(inf);
  const double scale[5] = {inf.rho, norm(inf.u), norm(inf.u), norm(inf.u), inf.p};
  DeformingRun r;
  for (const State5& w : solver.primitive())
    for (std::size_t q = 0; q < 5; ++q)
      r.worst = std::max(r.worst, std::abs(w[q] - ref[q]) / scale[q]);
  r.volume_change = g->volume_change;
  r.inverted = g->inverted;
  return r;
}

class AleDeformingFreestream
    : public ::testing::TestWithParam<std::tuple<TimeScheme, bool, ImplicitScheme>> {};

TEST_P(AleDeformingFreestream, UniformStreamStaysUniformOnADeformingGrid) {
  const auto [time, second, implicit] = GetParam();
  const auto speeds = time == TimeScheme::bdf2 ? motion::GclScheme::bdf2 : motion::GclScheme::bdf1;
  const DeformingRun r = run_deforming(time, second, implicit, speeds);
  std::printf("[ deform   ] %s, %s order, %s: worst deviation %.2e, volume change per step %.3f\n",
              time == TimeScheme::bdf2 ? "BDF2" : "BDF1", second ? "second" : "first",
              std::string(implicit_scheme_name(implicit)).c_str(), r.worst, r.volume_change);
  EXPECT_LT(r.worst, 1e-12);
  EXPECT_FALSE(r.inverted);
  EXPECT_GT(r.volume_change, 0.01);  // the dual volumes really change from step to step
}

INSTANTIATE_TEST_SUITE_P(
    DualTime, AleDeformingFreestream,
    ::testing::Values(std::tuple{TimeScheme::bdf1, false, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf1, true, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, false, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, true, ImplicitScheme::lusgs},
                      std::tuple{TimeScheme::bdf2, true, ImplicitScheme::sgs}));

TEST(AleDeformingFreestream, Bdf1FaceSpeedsInABdf2RunBreakTheUniformStream) {
  // The negative control: the same run with the face speeds of the wrong scheme.
  const DeformingRun r =
      run_deforming(TimeScheme::bdf2, true, ImplicitScheme::lusgs, motion::GclScheme::bdf1);
  std::printf("[ deform   ] BDF2 run with BDF1 face speeds: worst deviation %.2e\n", r.worst);
  EXPECT_GT(r.worst, 1e-8);
}

TEST(DualTime, UnsteadyRunOnAMovingGridHasTheSameBitsOnOneAndTwoThreads) {
  // A density bump convected while the grid translates and turns: 8 BDF2 steps, second order.
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.6, 5.0, 3.0, 7e4, 260.0});
  std::vector<State5> result[2];
  for (int t = 1; t <= 2; ++t) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(t));
    auto g = moving_grid();
    SolverOptions o;
    o.time = TimeScheme::bdf2;
    o.second_order = true;
    o.physical_step_s = 2e-3;
    o.cfl = 100.0;
    FlowSolver solver(gas, g->geometry, inf, o);
    std::vector<State5> w;
    for (const Vec3& x : g->mesh.points()) {
      const Vec3 d = x - Vec3{0.5, 0.5, 0.5};
      const double b = 0.1 * std::exp(-dot(d, d) / 0.05);
      w.push_back(to_array(Prim{inf.rho * (1 + b), inf.u, inf.p * (1 + b)}));
    }
    solver.set_primitive(w);
    for (int n = 1; n <= 8; ++n) {
      solver.begin_physical_step();
      g->move_to(n * o.physical_step_s);
      solver.geometry_changed();
      for (int k = 0; k < 5; ++k) solver.iterate();
    }
    result[t - 1].assign(solver.primitive().begin(), solver.primitive().end());
  }
  ASSERT_EQ(result[0].size(), result[1].size());
  EXPECT_EQ(std::memcmp(result[0].data(), result[1].data(), result[0].size() * sizeof(State5)), 0);
}

TEST(DualTime, RefusesANonPositivePhysicalStep) {
  const Gas gas;
  auto g = moving_grid();
  SolverOptions o;
  o.time = TimeScheme::bdf2;
  EXPECT_THROW(FlowSolver(gas, g->geometry, freestream_state(gas, {}), o), InputError);
}

}  // namespace
}  // namespace mtsflow::flow
