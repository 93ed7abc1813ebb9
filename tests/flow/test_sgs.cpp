// Symmetric Gauss-Seidel with flux Jacobians (engine/flow/sgs.hpp) and its use by FlowSolver:
// on a two-vertex system (one vertex per colour) each half sweep solves its block row exactly and
// repeated sweeps reach the exact solution of the coupled block system; a uniform stream is
// preserved; the perturbed box converges 8 orders, faster than LU-SGS with two sweeps; bits do
// not depend on the thread count; names and bad options. The blocks: test_sgs_blocks.cpp.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "box_case.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/flow/sgs.hpp"

namespace mtsflow::flow {
namespace {

using test::make_box;
using test::max_deviation;
using test::perturbed;

/// Two vertices joined by one edge, each dual cell closed by a far-field face: the smallest
/// system with a coupling, one vertex per colour.
struct TwoVertices {
  std::vector<Vec3> points{{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}};
  mesh::MedianDual dual;
  FlowGeometry geometry;
  TwoVertices() {
    const Vec3 s{0.012, 0.002, -0.001};
    dual.edges.i = {0};
    dual.edges.j = {1};
    dual.edges.first = {0, 1, 1};
    dual.edge_area = {s};
    dual.volume = {1.2e-3, 0.9e-3};
    dual.boundary.push_back({"far", {0, 1}, {-1.0 * s, s}, {Vec3{}, Vec3{}}});
    geometry =
        make_flow_geometry(points, dual, [](const std::string&) { return BoundaryKind::farfield; });
  }
};

/// The 10 x 10 block system [D_0, A-_1(S_01); A-_0(S_10), D_1] x = b solved densely.
std::array<State5, 2> dense_solve(const std::array<Matrix5, 4>& blocks,
                                  const std::array<State5, 2>& b) {
  constexpr std::size_t m = 10;
  double a[m][m + 1];
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t c = 0; c < m; ++c) a[r][c] = blocks[2 * (r / 5) + c / 5][5 * (r % 5) + c % 5];
    a[r][m] = b[r / 5][r % 5];
  }
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t p = k;
    for (std::size_t r = k + 1; r < m; ++r)
      if (std::abs(a[r][k]) > std::abs(a[p][k])) p = r;
    for (std::size_t c = 0; c <= m; ++c) std::swap(a[k][c], a[p][c]);
    for (std::size_t r = k + 1; r < m; ++r) {
      const double l = a[r][k] / a[k][k];
      for (std::size_t c = k; c <= m; ++c) a[r][c] -= l * a[k][c];
    }
  }
  double x[m];
  for (std::size_t r = m; r-- > 0;) {
    double y = a[r][m];
    for (std::size_t c = r + 1; c < m; ++c) y -= a[r][c] * x[c];
    x[r] = y / a[r][r];
  }
  std::array<State5, 2> out;
  for (std::size_t r = 0; r < m; ++r) out[r / 5][r % 5] = x[r];
  return out;
}

TEST(SgsSweeps, TwoVertexBlockRowsAreSolvedExactly) {
  const Gas gas;
  const TwoVertices tv;
  const FlowGeometry& g = tv.geometry;
  ASSERT_EQ(g.vertex_colours.colour_count(), 2);
  const double omega = 1.5;
  const std::vector<State5> w = {to_array(freestream_state(gas, {0.6, 0.0, 0.0, 5e4, 250.0})),
                                 to_array(freestream_state(gas, {0.4, 20.0, 5.0, 6e4, 270.0}))};
  const Vec3 s = tv.dual.edge_area[0];
  const Matrix5 a01 = flux_jacobian_split(gas, prim_from_array(w[1]), s, 0.0, -1.0, omega);
  const Matrix5 a10 = flux_jacobian_split(gas, prim_from_array(w[0]), -1.0 * s, 0.0, -1.0, omega);
  // V_i / dt_i = sum lambda / CFL: an edge and a boundary face of the same area.
  const double cfl = 2.0;
  std::vector<double> time_term(2);
  for (std::size_t v = 0; v < 2; ++v)
    time_term[v] = 2.0 * spectral_radius(gas, prim_from_array(w[v]), s, 0.0) / cfl;
  std::vector<Matrix5> d(2);
  sgs_diagonal_blocks(gas, g, {w, time_term, omega}, d);
  std::vector<LuFactors5> f(2);
  sgs_factor_diagonal(gas, g, {w, time_term, omega}, f);
  const std::vector<State5> r = {State5{0.3, -20.0, 4.0, 7.0, 3e4},
                                 State5{-0.1, 11.0, -6.0, 2.0, -5e4}};
  std::vector<SgsVertexTerms> terms(2);
  sgs_vertex_terms(gas, w, terms);
  const SgsInput in{w, r, f, terms, omega};
  const State5 b0 = {-r[0][0], -r[0][1], -r[0][2], -r[0][3], -r[0][4]};
  const State5 b1 = {-r[1][0], -r[1][1], -r[1][2], -r[1][3], -r[1][4]};
  // Block row i: D_i dU_i + A-_j(S_ij) dU_j = -R_i.
  const auto row = [&](std::size_t i, const std::vector<State5>& du) {
    const State5 coupling = multiply(i == 0 ? a01 : a10, du[1 - i]);
    State5 lhs = multiply(d[i], du[i]);
    for (std::size_t q = 0; q < 5; ++q) lhs[q] += coupling[q];
    const State5& b = i == 0 ? b0 : b1;
    double m = 0.0;
    for (std::size_t q = 0; q < 5; ++q) m = std::max(m, std::abs(lhs[q] - b[q]) / std::abs(b[q]));
    return m;
  };

  std::vector<State5> du(2, State5{1e30, 1e30, 1e30, 1e30, 1e30});  // must not be read
  sgs_forward(gas, g, in, du, true);
  // Colour 0 sees no updated neighbour: D_0 dU_0 = -R_0 exactly; then row 1 is solved exactly.
  const State5 x0 = lu_solve(lu_factor(d[0]), b0);
  for (std::size_t q = 0; q < 5; ++q) EXPECT_NEAR(du[0][q], x0[q], 1e-13 * std::abs(x0[q]));
  EXPECT_LT(row(1, du), 1e-12);
  sgs_backward(gas, g, in, du);
  // Colour 1 is not revisited (its inputs have not changed); colour 0 solves its row with the
  // new dU_1 exactly.
  EXPECT_LT(row(0, du), 1e-12);

  // Repeated symmetric sweeps converge to the exact solution of the coupled system.
  std::vector<State5> many(2);
  sgs_solve(gas, g, in, many, 40);
  const std::array<State5, 2> exact = dense_solve({d[0], a01, a10, d[1]}, {b0, b1});
  for (std::size_t v = 0; v < 2; ++v)
    for (std::size_t q = 0; q < 5; ++q)
      EXPECT_NEAR(many[v][q], exact[v][q], 1e-12 * std::abs(exact[v][q])) << v << " " << q;
  EXPECT_LT(row(0, many), 1e-12);
  EXPECT_LT(row(1, many), 1e-12);
}

SolverOptions sgs_options(int sweeps = 1) {
  SolverOptions o;
  o.implicit = ImplicitScheme::sgs;
  o.sgs_sweeps = sweeps;
  return o;
}

TEST(SgsSolver, UniformStreamIsPreserved) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.8, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall);
  const Prim inclined = freestream_state(gas, {1.6, 10.0, 5.0, 5e4, 250.0});
  const auto far = make_box(BoundaryKind::farfield, BoundaryKind::farfield);
  for (FluxScheme scheme : all_flux_schemes) {
    for (int sweeps : {1, 2}) {
      for (bool second : {false, true}) {
        SolverOptions o = sgs_options(sweeps);
        o.cfl = 200.0;
        o.residual.scheme = scheme;
        o.second_order = second;
        FlowSolver solver(gas, box->geometry, inf, o);
        for (int k = 0; k < 10; ++k) solver.iterate();
        EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-12)
            << flux_scheme_name(scheme) << " sweeps " << sweeps << (second ? " second" : "");
      }
      SolverOptions o = sgs_options(sweeps);
      o.cfl = 200.0;
      o.residual.scheme = scheme;
      FlowSolver solver(gas, far->geometry, inclined, o);
      for (int k = 0; k < 10; ++k) solver.iterate();
      EXPECT_LT(max_deviation(solver.primitive(), inclined), 1e-12)
          << flux_scheme_name(scheme) << " inclined, sweeps " << sweeps;
    }
  }
}

/// Iterations for the perturbed box to drop the residual 8 orders (max_iterations + 1: not
/// reached); checks the state returned to the free stream.
int iterations_to_converge(const SolverOptions& o, int max_iterations = 1000) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 3.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield);
  FlowSolver solver(gas, box->geometry, inf, o);
  solver.set_primitive(perturbed(*box, inf));
  double first = 0.0, last = 0.0;
  int iterations = 0;
  try {
    first = last = solver.iterate();
    iterations = 1;
    while (last > 1e-8 * first && iterations < max_iterations && std::isfinite(last)) {
      last = solver.iterate();
      ++iterations;
    }
  } catch (const RunError&) {
    return max_iterations + 1;
  }
  if (!(last <= 1e-8 * first) || max_deviation(solver.primitive(), inf) > 1e-6)
    return max_iterations + 1;
  return iterations;
}

class SgsConvergence : public ::testing::TestWithParam<std::tuple<bool, LimiterKind, double, int>> {
};

TEST_P(SgsConvergence, PerturbationReturnsToTheFreeStreamEightOrders) {
  const auto [second, limiter, cfl, sweeps] = GetParam();
  SolverOptions o = sgs_options(sweeps);
  o.cfl = cfl;
  o.second_order = second;
  o.limiter.kind = limiter;
  const int n = iterations_to_converge(o);
  std::cout << "SGS " << (second ? "second" : "first") << " order, CFL " << cfl << ", " << sweeps
            << " sweep(s): " << n << " iterations\n";
  EXPECT_LE(n, 1000);
}

INSTANTIATE_TEST_SUITE_P(SgsSolver, SgsConvergence,
                         ::testing::Values(std::tuple{false, LimiterKind::none, 50.0, 1},
                                           std::tuple{false, LimiterKind::none, 1000.0, 2},
                                           std::tuple{true, LimiterKind::venkatakrishnan, 200.0, 1},
                                           std::tuple{true, LimiterKind::barth_jespersen, 1000.0,
                                                      2}));

TEST(SgsSolver, TwoSweepsConvergeFasterThanLuSgs) {
  // Measured at first order, CFL 200, omega 1.5: LU-SGS 326 iterations, SGS with two sweeps 202
  // (docs/theory/flow-solver.md); required: at most 80 % of LU-SGS's count.
  SolverOptions o;
  o.cfl = 200.0;
  const int lusgs = iterations_to_converge(o);
  o.implicit = ImplicitScheme::sgs;
  o.sgs_sweeps = 2;
  const int sgs = iterations_to_converge(o);
  std::cout << "CFL 200: LU-SGS " << lusgs << ", SGS x2 " << sgs << " iterations\n";
  EXPECT_LE(lusgs, 1000);
  EXPECT_LE(sgs, 0.8 * lusgs);
}

TEST(SgsSolver, BitsDoNotDependOnTheThreadCount) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.7, 2.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall, 8);
  std::vector<State5> result[2];
  for (int t = 1; t <= 2; ++t) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(t));
    SolverOptions o = sgs_options(2);
    o.cfl = 100.0;
    o.second_order = true;
    FlowSolver solver(gas, box->geometry, inf, o);
    solver.set_primitive(perturbed(*box, inf));
    for (int k = 0; k < 10; ++k) solver.iterate();
    result[t - 1].assign(solver.primitive().begin(), solver.primitive().end());
  }
  ASSERT_EQ(result[0].size(), result[1].size());
  EXPECT_EQ(std::memcmp(result[0].data(), result[1].data(), result[0].size() * sizeof(State5)), 0);
}

TEST(ImplicitScheme, NamesRoundTripAndBadInputIsNamed) {
  for (ImplicitScheme s : all_implicit_schemes)
    EXPECT_EQ(parse_implicit_scheme(implicit_scheme_name(s)), s);
  EXPECT_EQ(implicit_scheme_name(ImplicitScheme::sgs), "sgs");
  EXPECT_EQ(implicit_scheme_name(ImplicitScheme::lusgs), "lusgs");
  try {
    parse_implicit_scheme("gmres");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("flow.implicit"), std::string::npos) << m;
    EXPECT_NE(m.find("gmres"), std::string::npos) << m;
    EXPECT_NE(m.find("lusgs, sgs"), std::string::npos) << m;
  }
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield, 2);
  try {
    FlowSolver solver(gas, box->geometry, inf, sgs_options(0));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flow.sgs_sweeps"), std::string::npos) << e.what();
  }
}

// The CFL study of docs/theory/flow-solver.md (run with --gtest_also_run_disabled_tests).
// The iteration counts of docs/theory/flow-solver.md (run with --gtest_also_run_disabled_tests).
TEST(SgsSolver, DISABLED_CflStudy) {
  for (bool second : {false, true})
    for (double omega : {1.0, 1.5})
      for (double cfl : {5.0, 20.0, 50.0, 200.0, 1000.0, 1e4}) {
        SolverOptions o;
        o.cfl = cfl;
        o.omega = omega;
        o.second_order = second;
        o.limiter.kind = LimiterKind::venkatakrishnan;
        std::cout << (second ? "second" : "first ") << " order, omega " << omega << ", CFL " << cfl
                  << ": LU-SGS " << iterations_to_converge(o);
        o.implicit = ImplicitScheme::sgs;
        for (int sweeps : {1, 2, 3}) {
          o.sgs_sweeps = sweeps;
          std::cout << ", SGS x" << sweeps << " " << iterations_to_converge(o);
        }
        std::cout << std::endl;
      }
}

}  // namespace
}  // namespace mtsflow::flow
