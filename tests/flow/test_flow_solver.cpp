// The steady solver on box meshes: a uniform stream is preserved to round-off by every scheme
// (far field, symmetry and slip walls parallel to it); a perturbed flow converges back to the
// free stream with the residual down 8 orders; bits do not depend on the thread count; a
// non-physical state stops the run naming the vertex.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <tuple>

#include "engine/core/error.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::flow {
namespace {

struct Box {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  FlowGeometry geometry;
};

/// A perturbed mixed box 2 x 1 x 1 m; markers ymin/ymax as `sides`, zmin as `floor`, the rest
/// far field.
std::unique_ptr<Box> make_box(BoundaryKind sides, BoundaryKind floor, int n = 6,
                              mesh::BoxPattern pattern = mesh::BoxPattern::mixed) {
  auto b = std::make_unique<Box>();
  mesh::BoxSpec s;
  s.max_m = {2.0, 1.0, 1.0};
  s.cells = {2 * n, n, n};
  s.pattern = pattern;
  s.perturbation = 0.15;
  b->mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(b->mesh, "box");
  b->dual = mesh::build_median_dual(b->mesh);
  b->geometry = make_flow_geometry(b->mesh.points(), b->dual, [&](const std::string& m) {
    if (m == "ymin" || m == "ymax") return sides;
    if (m == "zmin") return floor;
    return BoundaryKind::farfield;
  });
  return b;
}

double max_deviation(std::span<const State5> w, const Prim& f) {
  const State5 ref = to_array(f);
  const double scale[5] = {f.rho, norm(f.u), norm(f.u), norm(f.u), f.p};
  double m = 0.0;
  for (const State5& x : w)
    for (std::size_t q = 0; q < 5; ++q) m = std::max(m, std::abs(x[q] - ref[q]) / scale[q]);
  return m;
}

TEST(FlowSolver, UniformStreamIsPreservedByEveryScheme) {
  const Gas gas;
  // Flow along x: the ymin/ymax symmetry planes and the zmin slip wall are parallel to it.
  const Prim inf = freestream_state(gas, {0.8, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall);
  for (FluxScheme scheme : all_flux_schemes) {
    for (bool second : {false, true}) {
      SolverOptions o;
      o.residual.scheme = scheme;
      o.second_order = second;
      FlowSolver solver(gas, box->geometry, inf, o);
      for (int k = 0; k < 20; ++k) solver.iterate();
      EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-12)
          << flux_scheme_name(scheme) << (second ? " second order" : " first order");
    }
  }
}

TEST(FlowSolver, InclinedStreamThroughFarFieldIsPreserved) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {1.6, 10.0, 5.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield);
  for (FluxScheme scheme : all_flux_schemes) {
    SolverOptions o;
    o.residual.scheme = scheme;
    FlowSolver solver(gas, box->geometry, inf, o);
    for (int k = 0; k < 20; ++k) solver.iterate();
    EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-12) << flux_scheme_name(scheme);
  }
}

/// The free stream with a smooth density and pressure bump in the middle of the box.
std::vector<State5> perturbed(const Box& b, const Prim& inf) {
  std::vector<State5> w(b.mesh.points().size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    const Vec3 d = b.mesh.points()[v] - Vec3{1.0, 0.5, 0.5};
    const double bump = 0.2 * std::exp(-dot(d, d) / 0.02);
    w[v] = to_array(Prim{inf.rho * (1.0 + bump), inf.u, inf.p * (1.0 + bump)});
  }
  return w;
}

class Convergence : public ::testing::TestWithParam<std::tuple<bool, GradientKind, LimiterKind>> {};

TEST_P(Convergence, PerturbationReturnsToTheFreeStreamEightOrders) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 3.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield);
  SolverOptions o;
  o.cfl = 20.0;
  o.second_order = std::get<0>(GetParam());
  o.gradient = std::get<1>(GetParam());
  o.limiter.kind = std::get<2>(GetParam());
  FlowSolver solver(gas, box->geometry, inf, o);
  solver.set_primitive(perturbed(*box, inf));
  const double first = solver.iterate();
  double last = first;
  int iterations = 1;
  while (last > 1e-8 * first && iterations < 1000) {
    last = solver.iterate();
    ++iterations;
  }
  std::cout << "residual " << first << " -> " << last << " in " << iterations << " iterations\n";
  EXPECT_LE(last, 1e-8 * first);
  EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    FlowSolver, Convergence,
    ::testing::Values(std::tuple{false, GradientKind::least_squares, LimiterKind::none},
                      std::tuple{true, GradientKind::least_squares, LimiterKind::venkatakrishnan},
                      std::tuple{true, GradientKind::green_gauss, LimiterKind::venkatakrishnan},
                      std::tuple{true, GradientKind::least_squares, LimiterKind::barth_jespersen},
                      std::tuple{true, GradientKind::least_squares, LimiterKind::none}));

TEST(FlowSolver, BitsDoNotDependOnTheThreadCount) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.7, 2.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall, 8);
  std::vector<State5> result[2];
  for (int t = 1; t <= 2; ++t) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(t));
    SolverOptions o;
    o.second_order = true;
    FlowSolver solver(gas, box->geometry, inf, o);
    solver.set_primitive(perturbed(*box, inf));
    for (int k = 0; k < 10; ++k) solver.iterate();
    result[t - 1].assign(solver.primitive().begin(), solver.primitive().end());
  }
  ASSERT_EQ(result[0].size(), result[1].size());
  EXPECT_EQ(std::memcmp(result[0].data(), result[1].data(), result[0].size() * sizeof(State5)), 0);
}

TEST(FlowSolver, NonPhysicalStateNamesTheVertex) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield, 3);
  FlowSolver solver(gas, box->geometry, inf, {});
  std::vector<State5> w(box->mesh.points().size(), to_array(inf));
  w[17][4] = -1.0;
  try {
    solver.set_primitive(w);
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("non-physical flow state at vertex 17"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mtsflow::flow
