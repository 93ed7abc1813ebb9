// Order of accuracy in space and time: the isentropic vortex (Shu 1998) convected by a uniform
// stream, exact solution the initial field translated, on three tetrahedral meshes of a slab
// (the vortex is two-dimensional in x, y; symmetry planes bound z; far field around), second-order
// MUSCL (least squares, no limiter) with dual time stepping BDF2, dt proportional to h. Units with
// R = 1 so that T = p / rho: rho_inf = p_inf = 1, u_inf = 0.5, vortex strength 5, radius 1:
//   du = -(e/2pi) exp((1 - r^2)/2) (y - yc),  dv = (e/2pi) exp((1 - r^2)/2) (x - xc),
//   T = 1 - (gamma - 1) e^2 / (8 gamma pi^2) exp(1 - r^2),  rho = T^(1/(gamma-1)),  p = rho T.
// The L2 density error over the vortex (|x - xc| < 2.5) must fall at an observed order >= 1.8
// (first order in space: about 1, on the two finer meshes).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "engine/flow/flow_solver.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::flow {
namespace {

constexpr double strength = 5.0, u_inf = 0.5, half_width = 5.0, end_time = 2.0;

Prim vortex(const Gas& gas, const Vec3& x, double t) {
  const double dx = x.x - u_inf * t, dy = x.y;
  const double r2 = dx * dx + dy * dy;
  const double pi = std::numbers::pi;
  const double f = strength / (2.0 * pi) * std::exp(0.5 * (1.0 - r2));
  const double temp = 1.0 - (gas.gamma - 1.0) * strength * strength / (8.0 * gas.gamma * pi * pi) *
                                std::exp(1.0 - r2);
  const double rho = std::pow(temp, 1.0 / (gas.gamma - 1.0));
  return {rho, Vec3{u_inf - f * dy, f * dx, 0.0}, rho * temp};
}

/// L2 density error at end_time on an n x n x 1 slab, with n / 2.5 physical steps.
double vortex_error(int n, bool second_order) {
  const Gas gas{1.4, 1.0};
  mesh::BoxSpec s;
  const double h = 2.0 * half_width / n;
  s.min_m = {-half_width, -half_width, 0.0};
  s.max_m = {half_width, half_width, h};
  s.cells = {n, n, 1};
  s.pattern = mesh::BoxPattern::tet;
  mesh::Mesh m = mesh::make_box_mesh(s);
  mesh::prepare_boundary(m, "slab");
  const mesh::MedianDual dual = mesh::build_median_dual(m);
  const FlowGeometry g = make_flow_geometry(m.points(), dual, [](const std::string& name) {
    return name == "zmin" || name == "zmax" ? BoundaryKind::symmetry : BoundaryKind::farfield;
  });
  const int steps = static_cast<int>(std::lround(n / 2.5));
  SolverOptions o;
  o.time = TimeScheme::bdf2;
  o.physical_step_s = end_time / steps;
  o.second_order = second_order;
  o.limiter.kind = LimiterKind::none;
  o.cfl = 1e3;
  o.omega = 1.0;
  const Prim inf{1.0, Vec3{u_inf, 0.0, 0.0}, 1.0};
  FlowSolver solver(gas, g, inf, o);
  std::vector<State5> w0;
  for (const Vec3& x : m.points()) w0.push_back(to_array(vortex(gas, x, 0.0)));
  solver.set_primitive(w0);
  for (int k = 1; k <= steps; ++k) {
    solver.begin_physical_step();
    const double first = solver.iterate();
    for (int it = 1; it < 40 && solver.iterate() > 1e-7 * first; ++it) {
    }
  }
  double err = 0.0, vol = 0.0;
  for (std::size_t v = 0; v < m.points().size(); ++v) {
    const Vec3& x = m.points()[v];
    const double dx = x.x - u_inf * end_time;
    if (dx * dx + x.y * x.y > 2.5 * 2.5) continue;
    const double e = solver.primitive()[v][0] - vortex(gas, x, end_time).rho;
    err += dual.volume[v] * e * e;
    vol += dual.volume[v];
  }
  return std::sqrt(err / vol);
}

TEST(IsentropicVortex, SecondOrderInSpaceAndTime) {
  const double e1 = vortex_error(20, true), e2 = vortex_error(40, true),
               e3 = vortex_error(80, true);
  const double p12 = std::log2(e1 / e2), p23 = std::log2(e2 / e3);
  std::cout << "isentropic vortex, second order + BDF2: L2(rho) = " << e1 << ", " << e2 << ", "
            << e3 << "; observed orders " << p12 << ", " << p23 << "\n";
  EXPECT_GE(p23, 1.8);
  EXPECT_GE(p12, 1.5);
}

TEST(IsentropicVortex, FirstOrderInSpaceIsAboutOne) {
  const double e2 = vortex_error(40, false), e3 = vortex_error(80, false);
  const double p = std::log2(e2 / e3);
  std::cout << "isentropic vortex, first order: L2(rho) = " << e2 << ", " << e3
            << "; observed order " << p << "\n";
  EXPECT_GT(p, 0.6);
  EXPECT_LT(p, 1.4);
}

}  // namespace
}  // namespace mtsflow::flow
