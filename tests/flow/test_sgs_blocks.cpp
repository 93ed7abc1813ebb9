// The pieces of symmetric Gauss-Seidel with flux Jacobians (engine/flow/sgs.hpp): the 5x5 LU
// solve without pivoting is exact, also for the worst boundary blocks; the assembled diagonal
// blocks are the sum of the split Jacobians plus the boundary faces' spectral radii; a vertex
// without edges is solved exactly by one sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "box_case.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/flow/sgs.hpp"
#include "flow_test_util.hpp"

namespace mtsflow::flow {
namespace {

using test::make_box;
using test::perturbed;

State5 residual_of(const Matrix5& a, const State5& x, const State5& b) {
  const State5 ax = multiply(a, x);
  State5 r;
  for (std::size_t q = 0; q < 5; ++q) r[q] = ax[q] - b[q];
  return r;
}

/// max_q |r_q| / (sum_c |a_qc x_c| + |b_q|): the residual relative to the size of its terms.
double relative_residual(const Matrix5& a, const State5& x, const State5& b) {
  const State5 r = residual_of(a, x, b);
  double m = 0.0;
  for (std::size_t q = 0; q < 5; ++q) {
    double scale = std::abs(b[q]);
    for (std::size_t c = 0; c < 5; ++c) scale += std::abs(a[5 * q + c] * x[c]);
    m = std::max(m, std::abs(r[q]) / scale);
  }
  return m;
}

TEST(SgsLu, SolveIsExactForDiagonallyDominantMatrices) {
  test::Random rng(7);
  for (int k = 0; k < 200; ++k) {
    Matrix5 a;
    for (double& x : a) x = rng.uniform(-1.0, 1.0);
    for (std::size_t q = 0; q < 5; ++q) a[6 * q] += (a[6 * q] < 0.0 ? -5.0 : 5.0);
    State5 x;
    for (double& v : x) v = rng.uniform(-1.0, 1.0);
    const State5 b = multiply(a, x);
    const State5 y = lu_solve(lu_factor(a), b);
    for (std::size_t q = 0; q < 5; ++q) EXPECT_NEAR(y[q], x[q], 1e-14) << k;
  }
}

TEST(SgsLu, WorstBoundaryBlocksFactoriseWithoutPivoting) {
  // The smallest scalar a boundary vertex's block can have: V/dt -> 0 and sum_j rho_ij ->
  // rho_b (triangle inequality on sum_j S_ij = -S_b), omega = 1, so D = rho_b I - A(S_b)/2
  // (eigenvalues in [rho_b/2, 3 rho_b/2]), for dimensional states up to Mach 3 on moving faces.
  const Gas gas;
  test::Random rng(11);
  for (int k = 0; k < 2000; ++k) {
    const Prim w = test::random_prim(gas, rng, 3.0);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    Matrix5 d = flux_jacobian(gas, w, n, s);
    for (double& x : d) x *= -0.5;
    for (std::size_t q = 0; q < 5; ++q) d[6 * q] += spectral_radius(gas, w, n, s);
    const State5 b = to_array(to_cons(gas, test::random_prim(gas, rng)));
    const State5 x = lu_solve(lu_factor(d), b);
    EXPECT_LT(relative_residual(d, x, b), 1e-13) << k;
  }
}

TEST(SgsLu, SolveIsExactForFlowDiagonalBlocks) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.8, 2.0, 1.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall, 3);
  const auto n = static_cast<std::size_t>(box->geometry.vertex_count());
  const std::vector<State5> w = perturbed(*box, inf);
  const std::vector<double> time_term(n, 123.0);
  std::vector<Matrix5> d(n);
  sgs_diagonal_blocks(gas, box->geometry, {w, time_term, 1.5}, d);
  test::Random rng(3);
  for (std::size_t v = 0; v < n; ++v) {
    const State5 b = {rng.uniform(-1, 1), rng.uniform(-1e2, 1e2), rng.uniform(-1e2, 1e2),
                      rng.uniform(-1e2, 1e2), rng.uniform(-1e5, 1e5)};
    const State5 x = lu_solve(lu_factor(d[v]), b);
    EXPECT_LT(relative_residual(d[v], x, b), 1e-13) << "vertex " << v;
  }
}

TEST(SgsDiagonal, BlocksAreTheSumOfTheSplitJacobians) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.7, 3.0, 2.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::slip_wall, 3);
  const FlowGeometry& g = box->geometry;
  const auto n = static_cast<std::size_t>(g.vertex_count());
  const std::vector<State5> w = perturbed(*box, inf);
  std::vector<double> time_term(n);
  for (std::size_t v = 0; v < n; ++v) time_term[v] = 10.0 + static_cast<double>(v);
  const double omega = 1.5;
  std::vector<Matrix5> d(n);
  sgs_diagonal_blocks(gas, g, {w, time_term, omega}, d);

  // Reference: (V_i/dt_i) I + sum_j flux_jacobian_split(+) per edge + (1/2) rho_b I per face,
  // and the sum of the terms' magnitudes (interior entries cancel to round-off of that).
  std::vector<Matrix5> ref(n, Matrix5{}), size(n, Matrix5{});
  for (std::size_t v = 0; v < n; ++v) {
    const Prim wv = prim_from_array(w[v]);
    for (std::size_t q = 0; q < 5; ++q) ref[v][6 * q] = time_term[v];
    for (auto k = g.graph.begin(static_cast<mesh::Index>(v));
         k < g.graph.end(static_cast<mesh::Index>(v)); ++k) {
      const auto s = static_cast<std::size_t>(k);
      const Vec3 area = static_cast<double>(g.graph.sign[s]) *
                        g.dual->edge_area[static_cast<std::size_t>(g.graph.edge[s])];
      const Matrix5 a = flux_jacobian_split(gas, wv, area, 0.0, +1.0, omega);
      for (std::size_t e = 0; e < 25; ++e) {
        ref[v][e] += a[e];
        size[v][e] += std::abs(a[e]);
      }
    }
  }
  for (const mesh::BoundaryMetrics& b : g.dual->boundary)
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      const auto v = static_cast<std::size_t>(b.vertices[k]);
      const double rho = spectral_radius(gas, prim_from_array(w[v]), b.area[k], 0.0);
      for (std::size_t q = 0; q < 5; ++q) ref[v][6 * q] += 0.5 * rho;
    }
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t e = 0; e < 25; ++e)
      EXPECT_NEAR(d[v][e], ref[v][e], 1e-13 * (size[v][e] + std::abs(ref[v][e])))
          << "vertex " << v << " entry " << e / 5 << "," << e % 5;
}

TEST(SgsSweeps, SingleVertexIsSolvedInOneSweep) {
  // A vertex with no edge (one colour): the sweep is the exact block solve D dU = -R.
  const Gas gas;
  std::vector<Vec3> points{{0.0, 0.0, 0.0}};
  mesh::MedianDual dual;
  dual.edges.first = {0, 0};
  dual.volume = {1e-3};
  dual.boundary.push_back({"far", {0}, {Vec3{0.01, 0.0, 0.0}}, {Vec3{}}});
  const FlowGeometry g =
      make_flow_geometry(points, dual, [](const std::string&) { return BoundaryKind::farfield; });
  ASSERT_EQ(g.vertex_colours.colour_count(), 1);
  const std::vector<State5> w = {to_array(freestream_state(gas, {0.5, 0.0, 0.0, 5e4, 250.0}))};
  const std::vector<double> time_term = {7.0};
  std::vector<Matrix5> d(1);
  sgs_diagonal_blocks(gas, g, {w, time_term, 1.5}, d);
  std::vector<LuFactors5> f(1);
  sgs_factor_diagonal(gas, g, {w, time_term, 1.5}, f);
  const std::vector<State5> r = {State5{0.3, -20.0, 4.0, 7.0, 3e4}};
  std::vector<State5> du(1);
  std::vector<SgsVertexTerms> terms(1);
  sgs_vertex_terms(gas, w, terms);
  sgs_solve(gas, g, {w, r, f, terms, 1.5}, du, 1);
  const State5 b = {-0.3, 20.0, -4.0, -7.0, -3e4};
  EXPECT_LT(relative_residual(d[0], du[0], b), 1e-14);
}

}  // namespace
}  // namespace mtsflow::flow
