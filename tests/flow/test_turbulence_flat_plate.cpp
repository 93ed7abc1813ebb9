// A turbulent flat plate with the Spalart-Allmaras and SST-2003 models: a quasi-2D hexahedral box
// whose floor is a no-slip plate from the inflow (x = 0) to the outflow (x = L = 1 m), at Re_L =
// 1e6 and Mach 0.5, wall-normal spacing graded geometrically from y+ ~ 2. The residual must drop
// and the skin friction must be turbulent: near the correlation cf = 0.027 Re_x^(-1/7) (loosely,
// see the tolerance below) and several times Blasius' laminar 0.664 Re_x^(-1/2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "engine/flow/flow_solver.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/flow/viscous_residual.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::flow {
namespace {

struct Plate {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  FlowGeometry geometry;
};

constexpr double plate_length_m = 1.0;
constexpr double height_m = 0.1;          // 4 boundary-layer thicknesses at x = L
constexpr double first_spacing_m = 5e-5;  // y+ ~ 2 at Re_x = 1e6

/// z_k = H (r^k - 1) / (r^N - 1), the ratio r (bisection) giving the first spacing z_1.
double graded(double k, int cells) {
  double lo = 1.0 + 1e-9, hi = 2.0;
  for (int it = 0; it < 200; ++it) {
    const double r = 0.5 * (lo + hi);
    const double first = height_m * (r - 1.0) / (std::pow(r, cells) - 1.0);
    (first > first_spacing_m ? lo : hi) = r;
  }
  const double r = 0.5 * (lo + hi);
  return height_m * (std::pow(r, k) - 1.0) / (std::pow(r, cells) - 1.0);
}

std::unique_ptr<Plate> make_plate(int nx, int nz, bool cell_pieces) {
  auto p = std::make_unique<Plate>();
  mesh::BoxSpec s;
  s.max_m = {1.0, 1.0, 1.0};
  s.cells = {nx, 1, nz};
  s.pattern = mesh::BoxPattern::hex;
  p->mesh = mesh::make_box_mesh(s);
  for (Vec3& x : p->mesh.points()) {
    // Streamwise spacing finer at the leading edge: x = L xi^1.5.
    x = {plate_length_m * std::pow(x.x, 1.5), 0.02 * x.y, graded(x.z * nz, nz)};
  }
  mesh::prepare_boundary(p->mesh, "plate");
  p->dual = mesh::build_median_dual(p->mesh, cell_pieces);
  p->geometry = make_flow_geometry(p->mesh.points(), p->dual, [](const std::string& m) {
    if (m == "ymin" || m == "ymax") return BoundaryKind::symmetry;
    if (m == "zmin") return BoundaryKind::no_slip_wall;
    return BoundaryKind::farfield;
  });
  return p;
}

// Tolerances. The residual: 2 orders below its largest value (the point-implicit SGS sweeps on
// cells of aspect ratio ~ 1000 converge slowly, ~0.1 % per iteration; 2 orders take ~2500
// iterations, 2 s). The skin friction, at every wall vertex with 0.2 <= x <= 0.9 m: within 20 %
// of the 1/7-power correlation 0.027 Re_x^(-1/7) (itself ~10 % from measurements at these Re_x)
// on a coarse grid (16 x 24 cells, y+ ~ 2, first-order convection of nu~ or k and omega) not
// converged to round-off; measured -3 % to -7 % with SA, -9 % to -12 % with SST. And more than
// 3 times Blasius' laminar value (SA 3.2 to 4.9, SST 3.03 to 4.6 times it there; the SST margin
// at x = 0.23 m is small, the start of the range where the plate's turbulent boundary layer
// dominates), the effect of the eddy viscosity this test is about.
void expect_turbulent_plate(FlowModel model) {
  const Gas gas;
  const double reynolds = 1e6, mach = 0.5, temperature = 288.15;
  SolverOptions o;
  o.model = model;
  o.second_order = true;
  o.limiter.kind = LimiterKind::none;
  o.implicit = ImplicitScheme::sgs;
  o.sgs_sweeps = 2;
  const double pressure =
      reynolds_pressure(gas, o.transport, mach, temperature, reynolds, plate_length_m);
  const Prim inf = freestream_state(gas, {mach, 0.0, 0.0, pressure, temperature});
  const auto plate = make_plate(16, 24, model == FlowModel::sst);
  FlowSolver solver(gas, plate->geometry, inf, o);
  std::vector<double> d;
  for (const Vec3& x : plate->mesh.points()) d.push_back(x.z);  // the floor spans the box
  solver.set_wall_distance(d);

  // The residual starts at round-off (the walls at rest are the only disturbance) and first
  // rises: the drop is measured from its largest value.
  double largest = 0.0, last = 0.0, first_turbulence = 0.0;
  int k = 0;
  for (; k < 3000; ++k) {
    solver.set_cfl(std::min(1000.0, 5.0 * std::pow(1.02, k)));
    last = solver.iterate();
    if (k == 0) first_turbulence = solver.turbulence_residual_norm();
    largest = std::max(largest, last);
    if (last <= 1e-2 * largest) break;
  }
  std::cout << flow_model_name(model) << " flat plate: density residual " << largest
            << " (largest) -> " << last << " in " << k + 1 << " iterations; turbulence residual "
            << first_turbulence << " -> " << solver.turbulence_residual_norm() << "\n";
  EXPECT_LE(last, 1e-2 * largest);

  solver.refresh_viscous();
  std::size_t wall = 0;
  for (std::size_t m = 0; m < plate->dual.boundary.size(); ++m)
    if (plate->dual.boundary[m].marker == "zmin") wall = m;
  const std::vector<Vec3> ts =
      wall_stress_areas(gas, plate->geometry, wall, solver.viscous_input());
  const mesh::BoundaryMetrics& b = plate->dual.boundary[wall];
  const double q = dynamic_pressure(inf);
  const double nu = viscosity(o.transport, temperature) / inf.rho;
  int stations = 0;
  for (std::size_t j = 0; j < b.vertices.size(); ++j) {
    const Vec3& x = plate->mesh.points()[static_cast<std::size_t>(b.vertices[j])];
    if (x.x < 0.2 || x.x > 0.9) continue;
    const double cf = std::abs(ts[j].x) / (q * norm(b.area[j]));
    const double re_x = norm(inf.u) * x.x / nu;
    const double turbulent = 0.027 * std::pow(re_x, -1.0 / 7.0);
    const double laminar = 0.664 / std::sqrt(re_x);
    if (x.y == 0.0)
      std::cout << "x = " << x.x << " m, Re_x = " << re_x << ": cf = " << cf << ", "
                << cf / turbulent << " x 0.027 Re_x^(-1/7), " << cf / laminar << " x Blasius\n";
    EXPECT_NEAR(cf / turbulent, 1.0, 0.2) << "x = " << x.x;
    EXPECT_GT(cf, 3.0 * laminar) << "x = " << x.x;
    ++stations;
  }
  EXPECT_GE(stations, 10);
  double ratio = 0.0;
  for (std::size_t v = 0; v < d.size(); ++v)
    ratio = std::max(ratio, solver.eddy_viscosity()[v] / solver.viscous_input().viscosity[v]);
  std::cout << "largest mu_t / mu = " << ratio << "\n";
  EXPECT_GT(ratio, 20.0);
}

TEST(SaSolver, FlatPlateConvergesToTurbulentSkinFriction) {
  expect_turbulent_plate(FlowModel::sa);
}

TEST(SstSolver, FlatPlateConvergesToTurbulentSkinFriction) {
  expect_turbulent_plate(FlowModel::sst);
}

}  // namespace
}  // namespace mtsflow::flow
