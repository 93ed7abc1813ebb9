// Dual time stepping on moving grids: a uniform stream stays uniform to round-off on a mixed,
// perturbed grid that translates and rotates rigidly (the grid is moved and its dual rebuilt
// every physical step, face speeds from engine/motion/ale_face_speed.hpp), with BDF1 and BDF2,
// first and second order, LU-SGS and SGS: the discrete geometric conservation law.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "engine/core/error.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/ale_face_speed.hpp"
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

TEST(DualTime, RefusesANonPositivePhysicalStep) {
  const Gas gas;
  auto g = moving_grid();
  SolverOptions o;
  o.time = TimeScheme::bdf2;
  EXPECT_THROW(FlowSolver(gas, g->geometry, freestream_state(gas, {}), o), InputError);
}

}  // namespace
}  // namespace mtsflow::flow
