// Menter's SST-2003 model coupled into the flow solver (engine/flow/turbulence_sst_residual.hpp,
// turbulence_sst_equations.hpp): the convection of uniform k and omega on a uniform stream
// vanishes and the edge loop is conservative; on a uniform stream k and omega decay along the
// stream as the exact solution of their sources (the free-stream decay), at first order in the
// grid spacing, and in dual time as the exact solution of their ODEs, at second order in the
// step with BDF2; on a box with a no-slip floor k and omega stay positive, k = 0 and omega =
// 60 nu / (beta1 d1^2) on the wall; the bits do not depend on the thread count; bad free-stream
// turbulence gives clear errors.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "box_case.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/flow/turbulence_sst_residual.hpp"
#include "engine/mesh/cell_pieces.hpp"

namespace mtsflow::flow {
namespace {

using test::floor_distance;
using test::make_box;
using test::max_deviation;
using test::perturbed;
constexpr mesh::BoxPattern mixed = mesh::BoxPattern::mixed;

/// Uniform vertex fields: the free stream, mu = 1.7e-5 Pa s, d = 0.3 m, F1 = 0.4, mu_t.
struct Fields {
  std::vector<State5> w;
  std::vector<Gradient5> grad;
  std::vector<double> mu, d, f1, eddy;
  Fields(std::size_t n, const Prim& inf)
      : w(n, to_array(inf)),
        grad(n, Gradient5{}),
        mu(n, 1.7e-5),
        d(n, 0.3),
        f1(n, 0.4),
        eddy(n, 3e-4) {}
};

struct Outputs {
  std::vector<double> mass, dk, dw, rk, rw, ok, ow, jk, jw;
  Outputs(std::size_t n, std::size_t edges)
      : mass(edges), dk(edges), dw(edges), rk(n), rw(n), ok(n), ow(n), jk(n), jw(n) {}
};

// Both diffusion discretisations: edge-based (a dual without cell pieces) and element-based.
class SstResidualBoth : public ::testing::TestWithParam<bool> {};

TEST_P(SstResidualBoth, UniformFieldOnAUniformStreamHasNoFluxAndTheEdgeLoopIsConservative) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.7, 8.0, -5.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield, 6, mixed, GetParam());
  const std::size_t n = box->dual.volume.size(), edges = box->dual.edges.size();
  const SstFreestream far{2.0, 300.0};
  const Fields f(n, inf);
  const std::vector<State5>& w = f.w;
  const std::vector<Gradient5>& grad = f.grad;
  const std::vector<double>&mu = f.mu, &d = f.d, &f1 = f.f1, &eddy = f.eddy;
  std::vector<double> k(n, far.k), omega(n, far.omega);
  std::vector<Vec3> grad_k(n), grad_omega(n);
  const auto cells = static_cast<std::size_t>(box->mesh.cell_count());
  std::vector<Vec3> cell_grad_k(GetParam() ? cells : 0), cell_grad_omega(cell_grad_k.size());
  Outputs o(n, edges);
  std::vector<double>&mass = o.mass, &dk = o.dk, &dw = o.dw, &rk = o.rk, &rw = o.rw, &ok = o.ok,
  &ow = o.ow, &jk = o.jk, &jw = o.jw;
  const SstResidualOutput out{mass, {rk, dk, ok, jk}, {rw, dw, ow, jw}};
  const auto input = [&](std::span<const State5> state) {
    if (GetParam()) {
      mesh::cell_gradients(box->dual.cell_pieces, k, cell_grad_k);
      mesh::cell_gradients(box->dual.cell_pieces, omega, cell_grad_omega);
    }
    return SstResidualInput{state, grad, mu,   k,   omega,       grad_k,         grad_omega,
                            d,     f1,   eddy, far, cell_grad_k, cell_grad_omega};
  };
  const SstConstants c;
  add_sst_edge_fluxes(c, box->geometry, input(w), out);
  add_sst_boundary_fluxes(box->geometry, input(w), out);
  const double scale = *std::max_element(ok.begin(), ok.end());
  double worst_k = 0.0, worst_w = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    worst_k = std::max(worst_k, std::abs(rk[v]) / (scale * far.k));
    worst_w = std::max(worst_w, std::abs(rw[v]) / (scale * far.omega));
  }
  std::cout << "uniform k, omega: max |R_i| / (outflow phi) = " << worst_k << ", " << worst_w
            << "\n";
  EXPECT_LT(worst_k, 1e-13);
  EXPECT_LT(worst_w, 1e-13);

  // Non-uniform fields and flow: the edge fluxes cancel in the sum over vertices.
  const std::vector<State5> wp = perturbed(*box, inf);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& x = box->mesh.points()[v];
    k[v] = far.k * (1.0 + 0.5 * x.x * x.y + 0.3 * std::sin(3.0 * x.z));
    omega[v] = far.omega * (1.0 + 0.2 * x.y + 0.4 * std::cos(2.0 * x.x));
  }
  GradientOperator op(box->geometry.graph, box->dual, box->mesh.points(),
                      GradientKind::least_squares);
  op.compute(std::span<const double>(k), std::span<Vec3>(grad_k));
  op.compute(std::span<const double>(omega), std::span<Vec3>(grad_omega));
  add_sst_edge_fluxes(c, box->geometry, input(wp), out);
  const auto expect_conservative = [](const std::vector<double>& r) {
    double sum = 0.0, magnitude = 0.0;
    for (double x : r) {
      sum += x;
      magnitude += std::abs(x);
    }
    EXPECT_LT(std::abs(sum), 1e-14 * magnitude);
  };
  expect_conservative(rk);
  expect_conservative(rw);
  for (double x : ok) EXPECT_GT(x, 0.0);
  for (double x : dw) EXPECT_GT(x, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Diffusion, SstResidualBoth, ::testing::Values(false, true),
                         [](const auto& param_info) {
                           return std::string(param_info.param ? "element_based" : "edge_based");
                         });

// On quadrilaterals split into prisms 1000 times longer than high, the element-based diffusion
// of k = 1e6 y^2 (at rest, mu_t = 0) is its exact Laplacian, R_i = -mu 2e6 V_i at every interior
// vertex; the edge-based flux with its limited correction keeps two thirds of it, what the
// diagonal and streamwise faces' wall-normal areas carry being lost (the cause of SST's 20 %
// excess friction on the TMR plate, docs/validation/tmr-flat-plate.md).
TEST(SstResidual, ElementBasedDiffusionIsTheLaplacianOnStretchedSplitQuadrilaterals) {
  const auto run = [](bool pieces) {
    mesh::BoxSpec s;
    s.max_m = {5.0, 0.005, 0.6};
    s.cells = {5, 5, 2};
    s.pattern = mesh::BoxPattern::prism;
    mesh::Mesh m = mesh::make_box_mesh(s);
    mesh::prepare_boundary(m, "stretched prisms");
    const mesh::MedianDual dual = mesh::build_median_dual(m, pieces);
    const FlowGeometry g = make_flow_geometry(
        m.points(), dual, [](const std::string&) { return BoundaryKind::symmetry; });
    const std::size_t n = dual.volume.size(), edges = dual.edges.size();
    const Prim rest{1.2, Vec3{}, 1e5};
    Fields f(n, rest);
    std::fill(f.eddy.begin(), f.eddy.end(), 0.0);
    std::fill(f.f1.begin(), f.f1.end(), 1.0);
    std::vector<double> k, omega(n, 50.0);
    for (const Vec3& x : m.points()) k.push_back(1e6 * x.y * x.y);
    std::vector<Vec3> grad_k(n), grad_omega(n);
    GradientOperator op(g.graph, dual, m.points(), GradientKind::least_squares);
    op.compute(std::span<const double>(k), std::span<Vec3>(grad_k));
    std::vector<Vec3> cell_grad_k(pieces ? static_cast<std::size_t>(m.cell_count()) : 0),
        cell_grad_omega(cell_grad_k.size());
    if (pieces) {
      mesh::cell_gradients(dual.cell_pieces, k, cell_grad_k);
      mesh::cell_gradients(dual.cell_pieces, omega, cell_grad_omega);
    }
    Outputs o(n, edges);
    const SstResidualOutput out{o.mass, {o.rk, o.dk, o.ok, o.jk}, {o.rw, o.dw, o.ow, o.jw}};
    const SstFreestream far{1.0, 50.0};
    add_sst_edge_fluxes(SstConstants{}, g,
                        {f.w, f.grad, f.mu, k, omega, grad_k, grad_omega, f.d, f.f1, f.eddy, far,
                         cell_grad_k, cell_grad_omega},
                        out);
    // the interior vertices' R_i / (-mu 2e6 V_i)
    std::vector<std::uint8_t> boundary(n, 0);
    for (const mesh::BoundaryMetrics& b : dual.boundary)
      for (mesh::Index v : b.vertices) boundary[static_cast<std::size_t>(v)] = 1;
    std::vector<double> ratio;
    for (std::size_t v = 0; v < n; ++v)
      if (!boundary[v]) ratio.push_back(o.rk[v] / (-f.mu[v] * 2e6 * dual.volume[v]));
    return ratio;
  };
  const std::vector<double> element = run(true), edge = run(false);
  ASSERT_FALSE(element.empty());
  for (double r : element) EXPECT_NEAR(r, 1.0, 1e-9);
  for (double r : edge) EXPECT_NEAR(r, 2.0 / 3.0, 0.01);
  std::cout << "Laplacian of y^2 at aspect ratio 1000: element-based " << element.front()
            << ", edge-based " << edge.front() << " of the exact value\n";
}

TEST(SstResidual, ElementBasedDiffusionLetsNoLocalMinimumLoseOmega) {
  // A perturbed hexahedral box at rest (no convection). Around each chosen interior vertex v,
  // omega is C on v's edge neighbours and C - 1 at v, a strict local minimum, while the other
  // corners of v's cells (not its neighbours) carry C +- 1e4: the cells' gradients, and with
  // them the tangential corrections of v's faces, are swamped by values the edge differences
  // do not see, as the cells at a sharp trailing edge are by the wall value of omega. Each
  // edge's diffusion keeps the sign of its own difference, so v only receives (R_v <= 0).
  // Without that clamp 22 of these 45 minima lose omega (R_v > 0).
  const auto box =
      make_box(BoundaryKind::symmetry, BoundaryKind::symmetry, 8, mesh::BoxPattern::hex, true);
  const mesh::MedianDual& dual = box->dual;
  const mesh::Mesh& m = box->mesh;
  const std::size_t n = dual.volume.size(), edges = dual.edges.size();
  Fields f(n, Prim{1.2, Vec3{}, 1e5});
  std::fill(f.eddy.begin(), f.eddy.end(), 0.0);
  constexpr double c0 = 1e6;
  std::vector<double> k(n, 1.0), omega(n, c0);
  std::vector<std::uint8_t> boundary(n, 0), used(n, 0);
  for (const mesh::BoundaryMetrics& b : dual.boundary)
    for (mesh::Index v : b.vertices) boundary[static_cast<std::size_t>(v)] = 1;
  const mesh::VertexGraph& graph = box->geometry.graph;
  std::vector<std::size_t> minima;
  std::uint32_t seed = 7;
  for (std::size_t v = 0; v < n; ++v) {
    if (boundary[v] || used[v]) continue;
    // v, its neighbours and its cells' other corners must all be unclaimed.
    std::vector<std::size_t> ring, far;
    for (auto s = graph.begin(static_cast<mesh::Index>(v));
         s < graph.end(static_cast<mesh::Index>(v)); ++s)
      ring.push_back(static_cast<std::size_t>(graph.neighbour[static_cast<std::size_t>(s)]));
    for (mesh::Index c = 0; c < m.cell_count(); ++c) {
      const auto cv = m.cell(c);
      if (std::find(cv.begin(), cv.end(), static_cast<mesh::Index>(v)) == cv.end()) continue;
      for (mesh::Index u : cv) {
        const auto uu = static_cast<std::size_t>(u);
        if (uu != v && std::find(ring.begin(), ring.end(), uu) == ring.end()) far.push_back(uu);
      }
    }
    bool free = true;
    for (std::size_t u : ring) free = free && !used[u];
    for (std::size_t u : far) free = free && !used[u];
    if (!free) continue;
    used[v] = 1;
    for (std::size_t u : ring) used[u] = 1;
    omega[v] = c0 - 1.0;
    for (std::size_t u : far) {
      used[u] = 1;
      seed = seed * 1664525u + 1013904223u;
      omega[u] = c0 + ((seed >> 16) % 2 == 0 ? 1e4 : -1e4);
    }
    minima.push_back(v);
  }
  std::vector<Vec3> grad(n);
  std::vector<Vec3> cell_grad_k(static_cast<std::size_t>(m.cell_count())),
      cell_grad_omega(cell_grad_k.size());
  mesh::cell_gradients(dual.cell_pieces, k, cell_grad_k);
  mesh::cell_gradients(dual.cell_pieces, omega, cell_grad_omega);
  Outputs o(n, edges);
  const SstResidualOutput out{o.mass, {o.rk, o.dk, o.ok, o.jk}, {o.rw, o.dw, o.ow, o.jw}};
  add_sst_edge_fluxes(SstConstants{}, box->geometry,
                      {f.w, f.grad, f.mu, k, omega, grad, grad, f.d, f.f1, f.eddy,
                       SstFreestream{1.0, c0}, cell_grad_k, cell_grad_omega},
                      out);
  ASSERT_GE(minima.size(), 3u);
  int losing = 0;
  for (std::size_t v : minima) {
    EXPECT_LE(o.rw[v], 0.0) << "minimum at vertex " << v;
    if (o.rw[v] > 0.0) ++losing;
  }
  std::cout << minima.size() << " minima, " << losing << " losing omega\n";
}

/// The largest relative error of k and omega against the free-stream decay on the box with n
/// cells across, after the steady iterations.
std::pair<double, double> decay_error(int cells) {
  const Gas gas;
  const double temperature = 250.0;
  const Prim inf = freestream_state(gas, {0.3, 0.0, 0.0, 5e4, temperature});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield, cells, mixed, true);
  SolverOptions o;
  o.model = FlowModel::sst;
  o.cfl = 1e3;
  o.turbulence_sweeps = 4;
  o.turbulence_intensity = 0.01;
  o.eddy_viscosity_ratio = 100.0;  // omega_inf ~ 600 1/s: beta2 omega L / u ~ 1 on the 2 m box
  FlowSolver solver(gas, box->geometry, inf, o);
  solver.set_wall_distance(std::vector<double>(box->dual.volume.size(), 1e8));  // F1 = F2 = 0
  const SstFreestream far = solver.sst()->farfield();
  for (int it = 0; it < 10 * cells; ++it) solver.iterate();
  EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-12);
  const SstConstants c;
  const double u = norm(inf.u);
  double ek = 0.0, ew = 0.0;
  for (std::size_t v = 0; v < box->dual.volume.size(); ++v) {
    // u dk/dx = -beta* k omega, u domega/dx = -beta2 omega^2 from k_inf, omega_inf at x = 0.
    const double s = 1.0 + c.beta2 * far.omega * box->mesh.points()[v].x / u;
    const double omega = far.omega / s;
    const double k = far.k * std::pow(s, -c.beta_star / c.beta2);
    ek = std::max(ek, std::abs(solver.sst()->k()[v] / k - 1.0));
    ew = std::max(ew, std::abs(solver.sst()->omega()[v] / omega - 1.0));
  }
  std::cout << "free-stream decay, " << 2 * cells << " cells along the stream: omega_inf "
            << far.omega << " 1/s, decay to " << 1.0 / (1.0 + c.beta2 * far.omega * 2.0 / u)
            << "; max relative error k " << ek << ", omega " << ew << "; turbulence residual "
            << solver.turbulence_residual_norm() << "\n";
  return {ek, ew};
}

// Tolerances: first-order upwind convection gives errors proportional to the spacing, largest at
// the outflow; measured k 5.1 %, omega 4.7 % on 12 cells along the stream and 3.0 %, 2.6 % on 24
// (observed orders 0.78 and 0.83, still short of the asymptotic 1 on these grids). The test asks
// for at most 6 % on the coarse grid and an observed order above 0.7, which an inconsistent
// source or a missing convection term (order ~0, or errors of tens of per cent) cannot meet.
TEST(SstSolver, FreeStreamDecayFollowsTheExactSolutionAtFirstOrder) {
  const auto [k6, w6] = decay_error(6);
  const auto [k12, w12] = decay_error(12);
  std::cout << "observed orders: k " << std::log2(k6 / k12) << ", omega " << std::log2(w6 / w12)
            << "\n";
  EXPECT_LT(k6, 0.06);
  EXPECT_LT(w6, 0.06);
  EXPECT_GT(std::log2(k6 / k12), 0.7);
  EXPECT_GT(std::log2(w6 / w12), 0.7);
}

// Dual time: the same uniform stream from k = k_inf, omega = omega_inf at t = 0. Fluid that has
// not yet met the inflow front x = u t decays in time as the ODEs dk/dt = -beta* k omega,
// domega/dt = -beta2 omega^2 (F1 = 0). With converged inner iterations the error there after
// 6 ms is the time-discretisation error: halving the step must divide it by about 4 for BDF2
// (whose first step is BDF1, a local error O(dt^2) that keeps the global error second order) and
// by about 2 for BDF1. Measured (6 and 12 steps, 407 vertices at least 0.8 m ahead of the front):
// BDF2 2.8e-3 -> 6.8e-4 (order 2.03), BDF1 1.3e-2 -> 6.5e-3 (order 0.96). Tolerances: orders
// within 0.25 of 2 and 1.
double dual_time_decay_error(TimeScheme scheme, int steps) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.1, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::farfield, BoundaryKind::farfield, 6, mixed, true);
  SolverOptions o;
  o.model = FlowModel::sst;
  o.cfl = 1e3;
  o.turbulence_sweeps = 4;
  o.turbulence_intensity = 0.01;
  o.eddy_viscosity_ratio = 10.0;  // omega_inf ~ 640 1/s: decays by a quarter in 6 ms
  o.time = scheme;
  o.physical_step_s = 6e-3 / steps;
  FlowSolver solver(gas, box->geometry, inf, o);
  solver.set_wall_distance(std::vector<double>(box->dual.volume.size(), 1e8));
  const SstFreestream far = solver.sst()->farfield();
  for (int n = 0; n < steps; ++n) {
    solver.begin_physical_step();
    for (int k = 0; k < 30; ++k) solver.iterate();
  }
  const double t = steps * o.physical_step_s, u = norm(inf.u);
  const SstConstants c;
  const double s = 1.0 + c.beta2 * far.omega * t;
  const double omega = far.omega / s, k = far.k * std::pow(s, -c.beta_star / c.beta2);
  double worst = 0.0;
  int points = 0;
  for (std::size_t v = 0; v < box->dual.volume.size(); ++v) {
    // Well ahead of the inflow front, which the first-order convection smears over
    // sqrt(u h t) ~ 0.2 m.
    if (box->mesh.points()[v].x < u * t + 0.8) continue;
    worst = std::max({worst, std::abs(solver.sst()->k()[v] / k - 1.0),
                      std::abs(solver.sst()->omega()[v] / omega - 1.0)});
    ++points;
  }
  EXPECT_GT(points, 50);
  EXPECT_LT(max_deviation(solver.primitive(), inf), 1e-12);
  std::cout << (scheme == TimeScheme::bdf2 ? "BDF2" : "BDF1") << ": omega decayed to "
            << omega / far.omega << " of omega_inf in " << steps << " steps; max relative error "
            << worst << " at " << points << " vertices ahead of the inflow front\n";
  return worst;
}

TEST(SstSolver, DualTimeDecayFollowsTheExactSolution) {
  const double bdf2 = std::log2(dual_time_decay_error(TimeScheme::bdf2, 6) /
                                dual_time_decay_error(TimeScheme::bdf2, 12));
  const double bdf1 = std::log2(dual_time_decay_error(TimeScheme::bdf1, 6) /
                                dual_time_decay_error(TimeScheme::bdf1, 12));
  std::cout << "observed orders in time: BDF2 " << bdf2 << ", BDF1 " << bdf1 << "\n";
  EXPECT_NEAR(bdf2, 2.0, 0.25);
  EXPECT_NEAR(bdf1, 1.0, 0.25);
}

SolverOptions wall_options() {
  SolverOptions o;
  o.model = FlowModel::sst;
  o.transport.law = ViscosityLaw::constant;
  o.transport.viscosity_ref_pa_s = 2e-4;
  o.second_order = true;
  o.cfl = 20.0;
  o.turbulence_intensity = 0.05;
  o.eddy_viscosity_ratio = 10.0;
  return o;
}

TEST(SstSolver, NoSlipBoxKeepsKAndOmegaPositiveWithTheWallValues) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 2.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::no_slip_wall, 6, mixed, true);
  const std::size_t n = box->dual.volume.size();
  const SolverOptions o = wall_options();
  FlowSolver solver(gas, box->geometry, inf, o);
  const std::vector<double> d = floor_distance(*box);
  solver.set_wall_distance(d);
  solver.set_primitive(perturbed(*box, inf));
  double first = 0.0;
  for (int k = 0; k < 60; ++k) {
    solver.iterate();
    if (k == 0) first = solver.turbulence_residual_norm();
    const SstEquations& sst = *solver.sst();
    for (std::size_t v = 0; v < n; ++v) {
      ASSERT_TRUE(std::isfinite(sst.k()[v]) && std::isfinite(sst.omega()[v])) << "iteration " << k;
      ASSERT_GT(sst.omega()[v], 0.0) << "iteration " << k;
      if (box->geometry.no_slip[v]) {
        ASSERT_EQ(sst.k()[v], 0.0);
      } else {
        ASSERT_GT(sst.k()[v], 0.0) << "iteration " << k;
      }
      ASSERT_GE(solver.eddy_viscosity()[v], 0.0);
    }
  }
  std::cout << "sst: k residual " << first << " -> " << solver.turbulence_residual_norm()
            << " in 60 iterations\n";
  EXPECT_LT(solver.turbulence_residual_norm(), first);
  // omega on the wall: 60 nu_w / (beta1 d1^2), d1 the floor distance of the first vertex above
  // (the box's vertical lines are the floor's normals: d1 = the nearest neighbour's height).
  const SstEquations& sst = *solver.sst();
  const mesh::VertexGraph& graph = box->geometry.graph;
  std::size_t n_wall = 0;
  for (mesh::Index v : solver.no_slip_vertices()) {
    const auto i = static_cast<std::size_t>(v);
    double d1 = 1e300;
    for (std::int64_t s = graph.begin(v); s < graph.end(v); ++s) {
      const auto j = static_cast<std::size_t>(graph.neighbour[static_cast<std::size_t>(s)]);
      if (!box->geometry.no_slip[j]) d1 = std::min(d1, d[j]);
    }
    const double rho = solver.primitive()[i][0];
    const double expected = 60.0 * o.transport.viscosity_ref_pa_s / (rho * o.sst.beta1 * d1 * d1);
    EXPECT_NEAR(sst.omega()[i] / expected, 1.0, 1e-14);
    EXPECT_EQ(solver.eddy_viscosity()[i], 0.0);
    ++n_wall;
  }
  EXPECT_GT(n_wall, 10u);
}

TEST(SstSolver, BitsDoNotDependOnTheThreadCount) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 2.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::no_slip_wall, 8, mixed, true);
  for (ImplicitScheme implicit : all_implicit_schemes) {
    std::vector<State5> w[2];
    std::vector<double> k[2], omega[2];
    for (int t = 1; t <= 2; ++t) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(t));
      SolverOptions o = wall_options();
      o.implicit = implicit;
      o.turbulence_sweeps = 2;
      FlowSolver solver(gas, box->geometry, inf, o);
      solver.set_wall_distance(floor_distance(*box));
      solver.set_primitive(perturbed(*box, inf));
      for (int it = 0; it < 10; ++it) solver.iterate();
      w[t - 1].assign(solver.primitive().begin(), solver.primitive().end());
      k[t - 1].assign(solver.sst()->k().begin(), solver.sst()->k().end());
      omega[t - 1].assign(solver.sst()->omega().begin(), solver.sst()->omega().end());
    }
    EXPECT_EQ(std::memcmp(w[0].data(), w[1].data(), w[0].size() * sizeof(State5)), 0)
        << implicit_scheme_name(implicit);
    EXPECT_EQ(std::memcmp(k[0].data(), k[1].data(), k[0].size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(omega[0].data(), omega[1].data(), omega[0].size() * sizeof(double)), 0);
  }
}

/// The message of the InputError of constructing the solver with `o`, or "" if none.
std::string construction_error(const SolverOptions& o, double mach) {
  const Gas gas;
  const Prim inf = freestream_state(gas, {mach, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::no_slip_wall, 2, mixed, true);
  try {
    FlowSolver solver(gas, box->geometry, inf, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SstSolver, BadFreeStreamTurbulenceIsAnInputErrorNamingTheKey) {
  SolverOptions o = wall_options();
  EXPECT_EQ(construction_error(o, 0.5), "");
  o.turbulence_intensity = -0.01;
  EXPECT_NE(construction_error(o, 0.5).find("flow.turbulence_intensity"), std::string::npos)
      << construction_error(o, 0.5);
  EXPECT_NE(construction_error(o, 0.5).find("-0.01"), std::string::npos);
  o = wall_options();
  o.eddy_viscosity_ratio = 0.0;
  EXPECT_NE(construction_error(o, 0.5).find("flow.eddy_viscosity_ratio"), std::string::npos);
  EXPECT_NE(construction_error(wall_options(), 0.0).find("at rest"), std::string::npos);
  EXPECT_EQ(parse_flow_model("sst"), FlowModel::sst);
  EXPECT_TRUE(is_turbulent(FlowModel::sst));
  EXPECT_FALSE(is_spalart_allmaras(FlowModel::sst));
  // The free stream: k = 1.5 (I U)^2, mu_t / mu = rho k / (omega mu) = the ratio.
  const Gas gas;
  const Prim inf = freestream_state(gas, {0.5, 0.0, 0.0, 5e4, 250.0});
  const auto box = make_box(BoundaryKind::symmetry, BoundaryKind::no_slip_wall, 2, mixed, true);
  o = wall_options();
  FlowSolver solver(gas, box->geometry, inf, o);
  const SstFreestream far = solver.sst()->farfield();
  const double iu = o.turbulence_intensity * norm(inf.u);
  EXPECT_NEAR(far.k, 1.5 * iu * iu, 1e-15 * far.k);
  EXPECT_NEAR(inf.rho * far.k / (far.omega * o.transport.viscosity_ref_pa_s),
              o.eddy_viscosity_ratio, 1e-12);
  EXPECT_THROW(solver.iterate(), std::logic_error);  // no wall distance yet
}

}  // namespace
}  // namespace mtsflow::flow
