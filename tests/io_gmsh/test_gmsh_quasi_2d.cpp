// Quasi-2-D grids: the grading of a direction, the TMR flat plate and the TMR NACA 0012 C-grid
// (every cell a prism or, when asked, a hexahedron; the project's grid checks, markers where they
// belong, the exact first spacing and growth, the airfoil ordinates, the sharp trailing edge, bad
// input).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/topology.hpp"
#include "gmsh_test_support.hpp"
#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_grading.hpp"
#include "io/gmsh/gmsh_read.hpp"

namespace mtsflow::io {
namespace {

using mesh::Index;
using mesh::Mesh;

std::string input_error(auto&& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in:\n" << message;
}

double relative(double value, double reference) {
  return std::abs(value / reference - 1.0);
}

// --- grading ----------------------------------------------------------------------------------

Grading grading(double first, double growth, int cells, double length) {
  return {first,       growth,       cells,       length,      "gen",
          "first_key", "growth_key", "cells_key", "length_key"};
}

std::vector<double> spacings(const std::vector<double>& x) {
  std::vector<double> h;
  for (std::size_t k = 1; k < x.size(); ++k) h.push_back(x[k] - x[k - 1]);
  return h;
}

TEST(Grading, GeometricThenUniformWhenTheGrowthOvershoots) {
  const auto x = graded_positions(grading(5e-3, 1.1, 48, 2.0));
  ASSERT_EQ(x.size(), 49u);
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), 2.0);
  const auto h = spacings(x);
  EXPECT_EQ(h[0], 5e-3);
  EXPECT_LT(relative(h[1] / h[0], 1.1), 1e-12);
  // Ratio 1.1 up to the cap, then uniform: the last 10 cells are equal.
  for (std::size_t k = 1; k < h.size(); ++k) {
    EXPECT_GE(h[k] / h[k - 1], 1.0 - 1e-12) << k;
    EXPECT_LE(h[k] / h[k - 1], 1.1 + 1e-12) << k;
  }
  for (std::size_t k = h.size() - 10; k < h.size(); ++k) EXPECT_LT(relative(h[k], h.back()), 1e-9);
}

TEST(Grading, AcceleratedWhenTheGrowthFallsShort) {
  const auto x = graded_positions(grading(1e-5, 1.15, 80, 100.0));
  EXPECT_EQ(x.back(), 100.0);
  const auto h = spacings(x);
  EXPECT_EQ(h[0], 1e-5);
  EXPECT_LT(relative(h[1] / h[0], 1.15), 1e-12);
  for (std::size_t k = 2; k < h.size(); ++k) {
    EXPECT_GT(h[k] / h[k - 1], h[k - 1] / h[k - 2] - 1e-12) << k;  // the ratio grows
  }
  EXPECT_LE(max_spacing_ratio(x), max_growth_ratio);
}

TEST(Grading, UniformWhenTheFirstSpacingFillsTheLength) {
  const auto x = graded_positions(grading(0.25, 1.0, 4, 1.0));
  for (std::size_t k = 0; k < x.size(); ++k)
    EXPECT_NEAR(x[k], 0.25 * static_cast<double>(k), 1e-15);
}

TEST(Grading, BadInputNamesTheKey) {
  expect_contains(input_error([] { graded_positions(grading(1e-3, 0.9, 10, 1.0)); }),
                  "gen: growth_key = 0.9 must be in [1, 1.5]");
  expect_contains(input_error([] { graded_positions(grading(0.2, 1.1, 10, 1.0)); }),
                  "first_key = 0.2 is too large");
  expect_contains(input_error([] { graded_positions(grading(1e-4, 1.1, 8, 1.0)); }),
                  "cells_key = 8 is too few");
  expect_contains(input_error([] { graded_positions(grading(1e-4, 1.1, 2, 1.0)); }),
                  "cells_key = 2 is too few");
}

TEST(Grading, ClusteredMatchesBothEndSpacings) {
  const auto x = clustered_positions(64, 2e-3, 4e-3, 1.02);
  ASSERT_EQ(x.size(), 65u);
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), 1.02);
  EXPECT_LT(relative(x[1] - x[0], 2e-3), 1e-12);
  EXPECT_LT(relative(x[64] - x[63], 4e-3), 1e-12);
  for (std::size_t k = 1; k < x.size(); ++k) EXPECT_GT(x[k], x[k - 1]);
  EXPECT_LT(max_spacing_ratio(x), 1.2);
}

// --- shared checks ----------------------------------------------------------------------------

/// The checks app/grids.cpp runs on every grid: boundary faces are exterior faces, outward, and
/// cover the boundary; no inverted cell (engine/mesh/quality.hpp).
void expect_valid_grid(Mesh m, const std::string& name) {
  const auto report = mesh::prepare_boundary(m, name);
  EXPECT_EQ(report.untagged_faces, 0);
  EXPECT_EQ(report.reoriented_faces, 0);
  const auto quality = mesh::summarize_quality(m, mesh::compute_cell_quality(m));
  EXPECT_TRUE(quality.inverted.empty());
  EXPECT_NO_THROW(mesh::require_no_inverted(quality, name));
  EXPECT_GT(test::min_cell_volume(m), 0.0);
}

std::vector<std::string> marker_names(const Mesh& m) {
  std::vector<std::string> names;
  for (Index k = 0; k < m.marker_count(); ++k) names.push_back(m.marker_name(k));
  return names;
}

/// The vertices of the faces of `marker` (each once) and the faces' total area.
struct MarkerFaces {
  std::vector<Index> vertices;
  double area = 0.0;
  int faces = 0;
};

MarkerFaces marker_faces(const Mesh& m, const std::string& marker) {
  MarkerFaces out;
  const Index id = m.find_marker(marker);
  EXPECT_GE(id, 0) << marker;
  std::set<Index> seen;
  for (Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != id) continue;
    const auto v = m.boundary_face(f);
    ++out.faces;
    seen.insert(v.begin(), v.end());
    const Vec3 a = m.point(v[0]);
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      out.area += 0.5 * norm(cross(m.point(v[k]) - a, m.point(v[k + 1]) - a));
    }
  }
  out.vertices.assign(seen.begin(), seen.end());
  return out;
}

/// Sorted distinct values of one coordinate.
std::vector<double> distinct(const Mesh& m, double Vec3::*axis) {
  std::vector<double> values;
  for (const Vec3& p : m.points()) values.push_back(p.*axis);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

void expect_all_prisms(const Mesh& m) {
  EXPECT_EQ(m.cell_type_counts()[static_cast<int>(mesh::CellType::prism)], m.cell_count());
}

void expect_same_mesh(const Mesh& a, const Mesh& b, double tolerance) {
  ASSERT_EQ(a.point_count(), b.point_count());
  ASSERT_EQ(a.cell_count(), b.cell_count());
  ASSERT_EQ(a.boundary_face_count(), b.boundary_face_count());
  EXPECT_EQ(marker_names(a), marker_names(b));
  for (Index p = 0; p < a.point_count(); ++p) {
    ASSERT_LE(norm(a.point(p) - b.point(p)), tolerance * std::max(1.0, norm(a.point(p)))) << p;
  }
  EXPECT_TRUE(std::ranges::equal(a.cell_nodes(), b.cell_nodes()));
}

// --- flat plate -------------------------------------------------------------------------------

const Mesh& default_plate() {
  static const Mesh m = generate_gmsh_flat_plate({});
  return m;
}

TEST(GmshFlatPlate, DefaultGridIsAllPrismsAndPassesTheGridChecks) {
  const GmshFlatPlateSpec s;
  const Mesh& m = default_plate();
  const int nx = s.cells_x_plate + s.cells_x_upstream, ny = s.cells_y;
  EXPECT_EQ(m.point_count(), 2 * (nx + 1) * (ny + 1));
  EXPECT_EQ(m.cell_count(), 2 * nx * ny);
  expect_all_prisms(m);
  expect_valid_grid(m, "flat plate");
  const double volume = (s.plate_length_m + s.upstream_m) * s.height_m * s.span_m;
  EXPECT_LT(relative(test::total_volume(m), volume), 1e-12);
}

// The hexahedral grid has the prism grid's points, half its cells and the same markers with the
// same areas; every face of every hexahedron is planar here, so the volume is exact.
TEST(GmshFlatPlate, HexahedralGridHasThePrismGridsPointsAndPassesTheGridChecks) {
  GmshFlatPlateSpec s;
  s.hexahedra = true;
  const Mesh m = generate_gmsh_flat_plate(s);
  const Mesh& prisms = default_plate();
  const int nx = s.cells_x_plate + s.cells_x_upstream, ny = s.cells_y;
  EXPECT_EQ(m.cell_count(), nx * ny);
  EXPECT_EQ(m.cell_type_counts()[static_cast<int>(mesh::CellType::hex)], m.cell_count());
  expect_valid_grid(m, "hexahedral flat plate");
  ASSERT_EQ(m.point_count(), prisms.point_count());
  for (Index p = 0; p < m.point_count(); ++p) ASSERT_EQ(m.point(p), prisms.point(p)) << p;
  EXPECT_EQ(marker_names(m), marker_names(prisms));
  for (const std::string& name : marker_names(m)) {
    EXPECT_LT(relative(marker_faces(m, name).area, marker_faces(prisms, name).area), 1e-12) << name;
  }
  EXPECT_EQ(marker_faces(m, "sides").faces, 2 * nx * ny);
  EXPECT_LT(relative(test::total_volume(m), test::total_volume(prisms)), 1e-12);
}

TEST(GmshFlatPlate, MarkersLieWhereTheyShould) {
  const GmshFlatPlateSpec s;
  const Mesh& m = default_plate();
  EXPECT_EQ(marker_names(m), (std::vector<std::string>{"plate", "plate_upstream", "inflow",
                                                       "outflow", "top", "sides"}));
  struct Expected {
    std::string marker;
    bool (*on)(const Vec3&, const GmshFlatPlateSpec&);
    double area;
  };
  const Expected expected[] = {
      {"plate", [](const Vec3& p, const GmshFlatPlateSpec&) { return p.y == 0.0 && p.x >= 0.0; },
       s.plate_length_m * s.span_m},
      {"plate_upstream",
       [](const Vec3& p, const GmshFlatPlateSpec&) { return p.y == 0.0 && p.x <= 0.0; },
       s.upstream_m * s.span_m},
      {"inflow", [](const Vec3& p, const GmshFlatPlateSpec& t) { return p.x == -t.upstream_m; },
       s.height_m * s.span_m},
      {"outflow", [](const Vec3& p, const GmshFlatPlateSpec& t) { return p.x == t.plate_length_m; },
       s.height_m * s.span_m},
      {"top", [](const Vec3& p, const GmshFlatPlateSpec& t) { return p.y == t.height_m; },
       (s.plate_length_m + s.upstream_m) * s.span_m},
      {"sides",
       [](const Vec3& p, const GmshFlatPlateSpec& t) { return p.z == 0.0 || p.z == t.span_m; },
       2.0 * (s.plate_length_m + s.upstream_m) * s.height_m},
  };
  for (const auto& e : expected) {
    const MarkerFaces faces = marker_faces(m, e.marker);
    EXPECT_GT(faces.faces, 0) << e.marker;
    for (Index v : faces.vertices) EXPECT_TRUE(e.on(m.point(v), s)) << e.marker << " " << v;
    EXPECT_LT(relative(faces.area, e.area), 1e-12) << e.marker;
  }
  EXPECT_EQ(marker_faces(m, "plate").faces, s.cells_x_plate);
  EXPECT_EQ(marker_faces(m, "plate_upstream").faces, s.cells_x_upstream);
}

// First spacings and growth ratios, measured on the grid's distinct coordinates.
void expect_spacings(const Mesh& m, const GmshFlatPlateSpec& s) {
  const std::vector<double> y = distinct(m, &Vec3::y);
  ASSERT_EQ(y.size(), static_cast<std::size_t>(s.cells_y) + 1);
  EXPECT_EQ(y.front(), 0.0);
  EXPECT_EQ(y.back(), s.height_m);
  EXPECT_LT(relative(y[1] - y[0], s.first_cell_height_m), 1e-9);
  EXPECT_LT(relative((y[2] - y[1]) / (y[1] - y[0]), s.growth_y), 1e-9);

  const std::vector<double> x = distinct(m, &Vec3::x);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(s.cells_x_plate + s.cells_x_upstream) + 1);
  EXPECT_EQ(x.front(), -s.upstream_m);
  EXPECT_EQ(x.back(), s.plate_length_m);
  const auto le = static_cast<std::size_t>(s.cells_x_upstream);
  ASSERT_EQ(x[le], 0.0);
  EXPECT_LT(relative(x[le + 1] - x[le], s.first_cell_length_m), 1e-9);
  EXPECT_LT(relative(x[le] - x[le - 1], s.first_cell_length_m), 1e-9);
  EXPECT_LT(relative((x[le + 2] - x[le + 1]) / (x[le + 1] - x[le]), s.growth_x), 1e-9);
  EXPECT_LT(relative((x[le - 1] - x[le - 2]) / (x[le] - x[le - 1]), s.growth_x), 1e-9);
  EXPECT_LE(max_spacing_ratio(x), max_growth_ratio + 1e-9);
  EXPECT_LE(max_spacing_ratio(y), max_growth_ratio + 1e-9);
  EXPECT_EQ(distinct(m, &Vec3::z), (std::vector<double>{0.0, s.span_m}));
}

TEST(GmshFlatPlate, FirstSpacingAndGrowthAreExact) {
  expect_spacings(default_plate(), GmshFlatPlateSpec{});
  GmshFlatPlateSpec fine;  // a wall-resolved turbulent grid: y+ ~ 1 at Re 6e6 per metre
  fine.first_cell_height_m = 4e-6;
  fine.cells_y = 96;
  fine.growth_y = 1.15;
  fine.cells_x_plate = 40;
  fine.cells_x_upstream = 24;
  fine.first_cell_length_m = 1e-3;
  fine.growth_x = 1.2;
  expect_spacings(generate_gmsh_flat_plate(fine), fine);
}

TEST(GmshFlatPlate, DefaultsResolveTheLaminarBoundaryLayer) {
  // Blasius at Re_L = 1e5 on L = 2 m: delta_99 = 5 x / sqrt(Re_x), Re_x = 5e4 x; at least 20
  // cells across it over the middle of the plate.
  const std::vector<double> y = distinct(default_plate(), &Vec3::y);
  for (const double x : {0.5, 1.0, 1.5}) {
    const double delta = 5.0 * x / std::sqrt(5e4 * x);
    const auto cells = std::count_if(y.begin() + 1, y.end(), [&](double v) { return v <= delta; });
    EXPECT_GE(cells, 20) << x;
  }
}

TEST(GmshFlatPlate, DeterministicAndRoundTripsThroughMsh) {
  const auto file = test::scratch("flat_plate.msh");
  const GmshFlatPlateSpec s{.cells_x_plate = 16,
                            .cells_x_upstream = 8,
                            .cells_y = 16,
                            .first_cell_height_m = 0.01,
                            .first_cell_length_m = 0.02,
                            .growth_x = 1.2,
                            .growth_y = 1.2};
  const Mesh a = generate_gmsh_flat_plate(s, file);
  expect_same_mesh(a, generate_gmsh_flat_plate(s), 0.0);
  ASSERT_TRUE(std::filesystem::exists(file));
  expect_same_mesh(a, read_msh(file), 1e-15);
}

TEST(GmshFlatPlate, BadInputNamesTheKey) {
  const auto error = [](auto edit) {
    GmshFlatPlateSpec s;
    edit(s);
    return input_error([&] { generate_gmsh_flat_plate(s); });
  };
  expect_contains(error([](auto& s) { s.height_m = -1.0; }), "height_m = -1 must be a positive");
  expect_contains(error([](auto& s) { s.first_cell_height_m = -2e-4; }),
                  "first_cell_height_m = -0.0002");
  expect_contains(error([](auto& s) { s.growth_y = 0.9; }), "growth_y = 0.9 must be in [1, 1.5]");
  expect_contains(error([](auto& s) { s.growth_x = 0.5; }), "growth_x = 0.5");
  expect_contains(error([](auto& s) { s.cells_y = 1; }), "cells_y = 1 must be an integer >= 2");
  expect_contains(error([](auto& s) { s.cells_y = 8; }), "cells_y = 8 is too few");
  expect_contains(error([](auto& s) { s.cells_x_upstream = 3; }),
                  "cells_x_upstream = 3 is too few");
  expect_contains(error([](auto& s) { s.first_cell_height_m = 0.1; }),
                  "first_cell_height_m = 0.1 is too large");
  expect_contains(error([](auto& s) { s.cells_y = 200000; }), "prisms, more than the limit");
}

// --- airfoil ----------------------------------------------------------------------------------

// The TMR NACA 0012, written here independently of the generator.
double naca0012(double x) {
  return 0.594689181 * (0.298222773 * std::sqrt(x) - 0.127125232 * x - 0.357907906 * x * x +
                        0.291984971 * x * x * x - 0.105174606 * x * x * x * x);
}
double naca0012_slope(double x) {
  return 0.594689181 * (0.298222773 / (2.0 * std::sqrt(x)) - 0.127125232 - 2 * 0.357907906 * x +
                        3 * 0.291984971 * x * x - 4 * 0.105174606 * x * x * x);
}

const Mesh& default_airfoil() {
  static const Mesh m = generate_gmsh_airfoil({});
  return m;
}

/// The airfoil's vertices in the plane z = 0.
std::vector<Index> airfoil_vertices(const Mesh& m) {
  std::vector<Index> out;
  for (Index v : marker_faces(m, "airfoil").vertices)
    if (m.point(v).z == 0.0) out.push_back(v);
  return out;
}

TEST(GmshAirfoil, DefaultGridIsAllPrismsAndPassesTheGridChecks) {
  const GmshAirfoilSpec s;
  const Mesh& m = default_airfoil();
  const int ni = 2 * (s.cells_wake + s.cells_airfoil / 2) + 1, nj = s.cells_normal + 1;
  EXPECT_EQ(m.point_count(), 2 * (ni * nj - (s.cells_wake + 1)));  // the wake cut is merged
  EXPECT_EQ(m.cell_count(), 2 * (ni - 1) * (nj - 1));
  expect_all_prisms(m);
  expect_valid_grid(m, "airfoil");
  EXPECT_EQ(marker_names(m), (std::vector<std::string>{"airfoil", "farfield", "sides"}));
  EXPECT_EQ(distinct(m, &Vec3::z), (std::vector<double>{0.0, s.span_m}));
}

TEST(GmshAirfoil, HexahedralGridHasThePrismGridsPointsAndPassesTheGridChecks) {
  GmshAirfoilSpec s;
  s.hexahedra = true;
  const Mesh m = generate_gmsh_airfoil(s);
  const Mesh& prisms = default_airfoil();
  const int ni = 2 * (s.cells_wake + s.cells_airfoil / 2) + 1, nj = s.cells_normal + 1;
  EXPECT_EQ(m.cell_count(), (ni - 1) * (nj - 1));
  EXPECT_EQ(m.cell_type_counts()[static_cast<int>(mesh::CellType::hex)], m.cell_count());
  expect_valid_grid(m, "hexahedral airfoil");
  ASSERT_EQ(m.point_count(), prisms.point_count());
  for (Index p = 0; p < m.point_count(); ++p) ASSERT_EQ(m.point(p), prisms.point(p)) << p;
  for (const std::string& name : marker_names(prisms)) {
    EXPECT_LT(relative(marker_faces(m, name).area, marker_faces(prisms, name).area), 1e-12) << name;
  }
  EXPECT_LT(relative(test::total_volume(m), test::total_volume(prisms)), 1e-12);
}

TEST(GmshAirfoil, SurfacePointsSatisfyTheThicknessFormula) {
  const GmshAirfoilSpec s;
  const Mesh& m = default_airfoil();
  const auto wall = airfoil_vertices(m);
  EXPECT_EQ(wall.size(), static_cast<std::size_t>(s.cells_airfoil));  // the TE is one vertex
  int upper = 0, lower = 0;
  for (Index v : wall) {
    const Vec3& p = m.point(v);
    ASSERT_GE(p.x, 0.0);
    ASSERT_LE(p.x, 1.0);
    EXPECT_NEAR(std::abs(p.y), naca0012(p.x), 1e-13) << p.x;
    upper += p.y > 0.0;
    lower += p.y < 0.0;
  }
  EXPECT_EQ(upper, s.cells_airfoil / 2 - 1);
  EXPECT_EQ(lower, s.cells_airfoil / 2 - 1);
  // Surface spacings at the leading and trailing edges (chords of the arcs: within 0.1 %).
  std::vector<Vec3> top;
  for (Index v : wall)
    if (m.point(v).y >= 0.0) top.push_back(m.point(v));
  std::sort(top.begin(), top.end(), [](const Vec3& a, const Vec3& b) { return a.x < b.x; });
  EXPECT_LT(relative(norm(top[1] - top[0]), s.le_spacing_m), 1e-3);
  EXPECT_LT(relative(norm(top.back() - top[top.size() - 2]), s.te_spacing_m), 1e-4);
}

TEST(GmshAirfoil, FirstSpacingIsExactAndAlongTheNormal) {
  const GmshAirfoilSpec s;
  const Mesh& m = default_airfoil();
  const auto wall = airfoil_vertices(m);
  const std::set<Index> on_wall(wall.begin(), wall.end());
  for (Index v : wall) {
    const Vec3& p = m.point(v);
    double nearest = std::numeric_limits<double>::infinity();
    Vec3 off{};
    for (Index w = 0; w < m.point_count(); ++w) {
      const Vec3& q = m.point(w);
      if (q.z != 0.0 || on_wall.count(w)) continue;
      if (const double d = norm(q - p); d < nearest) {
        nearest = d;
        off = q - p;
      }
    }
    EXPECT_LT(relative(nearest, s.first_cell_height_m), 1e-9) << p.x << " " << p.y;
    if (p.x == 1.0) continue;  // the trailing edge has one normal per side
    // Outward: (-y'(x), 1) on the upper surface, its mirror image (-y'(x), -1) on the lower.
    const Vec3 normal =
        p.x == 0.0 ? Vec3{-1.0, 0.0, 0.0} : Vec3{-naca0012_slope(p.x), p.y > 0 ? 1.0 : -1.0, 0.0};
    EXPECT_LT(norm(cross(off, normal)) / norm(normal), 1e-9 * nearest) << p.x << " " << p.y;
    EXPECT_GT(dot(off, normal), 0.0);
  }
}

/// Distances from the leading edge of the points on the grid line ahead of it (y = 0, x <= 0).
std::vector<double> leading_edge_line(const Mesh& m) {
  std::vector<double> d;
  for (const Vec3& p : m.points())
    if (p.z == 0.0 && p.y == 0.0 && p.x <= 0.0) d.push_back(-p.x);
  std::sort(d.begin(), d.end());
  return d;
}

TEST(GmshAirfoil, NormalGrowthAlongTheLeadingEdgeLine) {
  const GmshAirfoilSpec s;
  const std::vector<double> d = leading_edge_line(default_airfoil());
  ASSERT_EQ(d.size(), static_cast<std::size_t>(s.cells_normal) + 1);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_LT(relative(d[1], s.first_cell_height_m), 1e-12);
  EXPECT_LT(relative((d[2] - d[1]) / d[1], s.growth), 1e-9);
  EXPECT_EQ(d.back(), s.farfield_chords - 1.0);  // the far field's circle is about the TE
  EXPECT_LE(max_spacing_ratio(d), max_growth_ratio + 1e-9);
}

TEST(GmshAirfoil, FarFieldIsAHalfCircleAboutTheTrailingEdgeAndTheOutflowPlane) {
  const GmshAirfoilSpec s;
  const double R = s.farfield_chords;
  const Mesh& m = default_airfoil();
  const auto wall = airfoil_vertices(m);
  double closest = std::numeric_limits<double>::infinity();
  int circle = 0, lines = 0, outflow = 0;
  for (Index v : marker_faces(m, "farfield").vertices) {
    const Vec3& p = m.point(v);
    if (p.x == 1.0 + R) {
      ++outflow;
      EXPECT_LE(std::abs(p.y), R);
    } else if (p.x >= 1.0) {
      ++lines;
      EXPECT_EQ(std::abs(p.y), R) << p.x;
    } else {
      ++circle;
      EXPECT_LT(relative(std::hypot(p.x - 1.0, p.y), R), 1e-12) << p.x << " " << p.y;
    }
    for (Index w : wall) {
      const Vec3 q = m.point(w);
      closest = std::min(closest, std::hypot(p.x - q.x, p.y - q.y));
    }
  }
  // Per z plane: the ends of the surface's grid lines but the trailing edge's two (x = 1) on the
  // circle, those and the wake's (but the outflow's) on the lines y = +-R.
  EXPECT_EQ(circle, 2 * (s.cells_airfoil - 1));
  EXPECT_EQ(lines, 2 * 2 * s.cells_wake);
  EXPECT_EQ(outflow, 2 * (2 * s.cells_normal + 1));
  EXPECT_EQ(closest, R - 1.0);  // ahead of the leading edge
}

TEST(GmshAirfoil, SharpTrailingEdgeIsSurroundedOnce) {
  // The trailing edge is an interior vertex of the planar grid: the triangles around it fill
  // 2 pi less the angle between the last surface segments, once (no overlap, no gap).
  const Mesh& m = default_airfoil();
  Index te = -1;
  for (Index v = 0; v < m.point_count(); ++v)
    if (m.point(v) == Vec3{1.0, 0.0, 0.0}) te = v;
  ASSERT_GE(te, 0);
  Vec3 upper{}, lower{};  // the surface points next to the trailing edge
  for (Index v : airfoil_vertices(m)) {
    const Vec3& p = m.point(v);
    if (p.x == 1.0) continue;
    Vec3& side = p.y > 0.0 ? upper : lower;
    if (p.x > side.x) side = p;
  }
  const Vec3 to_upper = upper - m.point(te), to_lower = lower - m.point(te);
  const double wedge = std::acos(dot(to_upper, to_lower) / (norm(to_upper) * norm(to_lower)));
  double angle = 0.0;
  int cells = 0;
  for (Index c = 0; c < m.cell_count(); ++c) {
    const auto v = m.cell(c);
    const auto at = std::find(v.begin(), v.begin() + 3, te);  // the bottom triangle
    if (at == v.begin() + 3) continue;
    ++cells;
    EXPECT_GT(test::cell_volume(m, c), 0.0);
    const auto k = at - v.begin();
    const Vec3 a = m.point(v[(k + 1) % 3]) - m.point(te), b = m.point(v[(k + 2) % 3]) - m.point(te);
    angle += std::acos(dot(a, b) / (norm(a) * norm(b)));
  }
  EXPECT_GE(cells, 4);
  EXPECT_NEAR(angle, 2.0 * std::numbers::pi - wedge, 1e-12);
  // The wedge is close to the included angle of the tangents, 2 atan(-y'(1)) = 16.15 deg.
  const double included = 2.0 * std::atan(-naca0012_slope(1.0));
  EXPECT_NEAR(included * 180.0 / std::numbers::pi, 16.15, 0.005);
  EXPECT_NEAR(wedge, included, 1e-3);
}

TEST(GmshAirfoil, MirrorSymmetric) {
  std::set<std::tuple<double, double, double>> points;
  for (const Vec3& p : default_airfoil().points()) points.insert({p.x, p.y, p.z});
  for (const auto& [x, y, z] : points) EXPECT_TRUE(points.count({x, 0.0 - y, z})) << x << " " << y;
}

TEST(GmshAirfoil, TmrFarFieldAndFinerWall) {
  GmshAirfoilSpec s;
  s.farfield_chords = 500.0;
  s.first_cell_height_m = 1e-6;
  s.cells_airfoil = 64;
  s.cells_wake = 40;
  s.cells_normal = 96;
  const Mesh m = generate_gmsh_airfoil(s);
  expect_all_prisms(m);
  expect_valid_grid(m, "airfoil 500 chords");
  const std::vector<double> d = leading_edge_line(m);
  EXPECT_LT(relative(d[1], s.first_cell_height_m), 1e-12);
  EXPECT_LT(relative((d[2] - d[1]) / d[1], s.growth), 1e-9);
  EXPECT_EQ(d.back(), 499.0);
}

TEST(GmshAirfoil, BadInputNamesTheKey) {
  const auto error = [](auto edit) {
    GmshAirfoilSpec s;
    edit(s);
    return input_error([&] { generate_gmsh_airfoil(s); });
  };
  expect_contains(error([](auto& s) { s.first_cell_height_m = -1e-5; }),
                  "first_cell_height_m = -1e-05 must be a positive");
  expect_contains(error([](auto& s) { s.growth = 0.95; }), "growth = 0.95 must be in [1, 1.5]");
  expect_contains(error([](auto& s) { s.cells_airfoil = 127; }),
                  "cells_airfoil = 127 must be an even integer >= 8");
  expect_contains(error([](auto& s) { s.cells_normal = 2; }), "cells_normal = 2 must be");
  expect_contains(error([](auto& s) { s.cells_normal = 20; }), "cells_normal = 20 is too few");
  expect_contains(error([](auto& s) { s.cells_wake = 8; }), "cells_wake = 8 is too few");
  expect_contains(error([](auto& s) { s.farfield_chords = 1.0; }), "farfield_chords = 1 must be");
  expect_contains(error([](auto& s) { s.le_spacing_m = 0.05; }),
                  "le_spacing_m = 0.05 exceeds the uniform surface spacing");
  expect_contains(error([](auto& s) { s.cells_airfoil = 16; }), "cells_airfoil = 16 is too few");
  expect_contains(error([](auto& s) { s.span_m = 0.0; }), "span_m = 0 must be a positive");
}

}  // namespace
}  // namespace mtsflow::io
