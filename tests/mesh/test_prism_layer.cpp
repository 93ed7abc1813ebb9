// Prism boundary layers extruded from triangulated walls: a sphere (outside and inside), a sharp
// wedge like a closed trailing edge, a concave corner, a flat plate, a symmetry-plane constraint,
// the layer heights and the flat-plate wall-spacing estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/mesh/prism_layer.hpp"
#include "engine/mesh/prism_layer_checks.hpp"
#include "engine/mesh/quality.hpp"

namespace mtsflow::mesh {
namespace {

using Triangles = std::vector<std::array<Index, 3>>;

struct Surface {
  std::vector<Vec3> points;
  Triangles triangles;
};

// Icosahedron subdivided `levels` times, projected on the sphere of radius r, outward.
Surface icosphere(int levels, double r) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Surface s;
  for (const Vec3& p : {Vec3{-1, t, 0}, Vec3{1, t, 0}, Vec3{-1, -t, 0}, Vec3{1, -t, 0},
                        Vec3{0, -1, t}, Vec3{0, 1, t}, Vec3{0, -1, -t}, Vec3{0, 1, -t},
                        Vec3{t, 0, -1}, Vec3{t, 0, 1}, Vec3{-t, 0, -1}, Vec3{-t, 0, 1}})
    s.points.push_back((r / norm(p)) * p);
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto [it, fresh] = mid.emplace(key, 0);
      if (fresh) {
        const Vec3 m = 0.5 * (s.points[a] + s.points[b]);
        s.points.push_back((r / norm(m)) * m);
        it->second = static_cast<Index>(s.points.size() - 1);
      }
      return it->second;
    };
    Triangles next;
    for (const auto& [a, b, c] : s.triangles) {
      const Index ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    s.triangles = std::move(next);
  }
  return s;
}

// Structured (nx x ny) grid of f(i, j) split into triangles; normals along +d(u) x d(v).
template <class F>
void add_grid(Surface& s, int nx, int ny, F&& f, bool flip, bool merge = false) {
  std::vector<Index> id(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Vec3 p = f(i, j);
      Index k = -1;
      if (merge) {  // reuse an existing point at the same place (the shared edge of two grids)
        for (Index q = 0; q < static_cast<Index>(s.points.size()); ++q)
          if (norm(s.points[q] - p) < 1e-14) k = q;
      }
      if (k < 0) {
        s.points.push_back(p);
        k = static_cast<Index>(s.points.size() - 1);
      }
      id[j * (nx + 1) + i] = k;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Index a = id[j * (nx + 1) + i], b = id[j * (nx + 1) + i + 1];
      const Index c = id[(j + 1) * (nx + 1) + i + 1], d = id[(j + 1) * (nx + 1) + i];
      if (flip) {
        s.triangles.insert(s.triangles.end(), {{a, c, b}, {a, d, c}});
      } else {
        s.triangles.insert(s.triangles.end(), {{a, b, c}, {a, c, d}});
      }
    }
}

Mesh layer_mesh(const Surface& s, const PrismLayers& layers) {
  Mesh m;
  append_prism_layers(m, s.points, layers);
  return m;
}

Vec3 lifted(const Surface& s, const PrismLayers& layers, Index v, int k) {
  return layers.position(s.points, v, k);
}

// Every cell positive by the quality check (and every prism by its corners), one cell per wall
// triangle and layer (prisms, or pyramids and tetrahedra where points are pinned), every point
// of the layers in a cell; the top surface crosses nothing.
void expect_valid(const Surface& s, const PrismLayers& layers) {
  ASSERT_EQ(layers.prisms.size() + layers.pyramids.size() + layers.tets.size(),
            s.triangles.size() * static_cast<std::size_t>(layers.layers));
  const Mesh m = layer_mesh(s, layers);
  const CellQuality q = compute_cell_quality(m);
  EXPECT_TRUE(q.inverted.empty()) << q.inverted.size() << " inverted cells";
  for (double v : q.volume) ASSERT_GT(v, 0.0);
  std::vector<char> used(static_cast<std::size_t>(m.point_count()), 0);
  for (Index c = 0; c < m.cell_count(); ++c)
    for (Index v : m.cell(c)) used[static_cast<std::size_t>(v)] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "points in no cell";
  if (!layers.prisms.empty()) {
    EXPECT_GT(layers.min_scaled_jacobian, 0.0);
  }
  EXPECT_GT(layers.min_volume, 0.0);
  std::vector<Vec3> top;
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v)
    top.push_back(layers.position(s.points, v, layers.layers));
  EXPECT_TRUE(detail::crossing_vertices(s.points, top, s.triangles).empty());
}

TEST(PrismLayer, SphereHeightsExactAlongTheSphereNormals) {
  const Surface s = icosphere(3, 1.0);
  PrismLayerSpec spec;
  spec.first_height_m = 0.01;
  spec.growth = 1.2;
  spec.layers = 8;
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, layers);
  EXPECT_EQ(layers.reduced_points, 0);
  EXPECT_EQ(layers.repair_passes, 0);
  const double full = stack_thickness(0.01, 1.2, 8);
  EXPECT_NEAR(layers.full_thickness, full, 1e-15);
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    const Vec3 radial = s.points[v];  // unit sphere: the exact normal
    EXPECT_GT(dot(layers.direction[v], radial), 1.0 - 1e-4) << v;
    double height = 0.0, h = 0.01;
    for (int k = 1; k <= spec.layers; ++k, h *= 1.2) {
      height += h;
      const Vec3 x = lifted(s, layers, v, k);
      EXPECT_NEAR(norm(x - s.points[v]), height, 1e-14) << v << " layer " << k;
      EXPECT_NEAR(norm(lifted(s, layers, v, k) - lifted(s, layers, v, k - 1)), h, 1e-14);
      // Off the normal by < 1e-2 rad: the radius is right to 1e-4 of the height.
      EXPECT_NEAR(norm(x) - 1.0, height, 1e-4 * height);
    }
  }
}

TEST(PrismLayer, InsideASphereTheConvergingLayersAreThinnedAndStayPositive) {
  Surface s = icosphere(3, 1.0);
  for (auto& t : s.triangles) std::swap(t[1], t[2]);  // fluid inside
  PrismLayerSpec spec;
  spec.first_height_m = 0.02;
  spec.layers = 12;  // full stack 0.79: beyond half the radius, the concave limit binds
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, layers);
  EXPECT_EQ(layers.reduced_points, static_cast<Index>(s.points.size()));
  for (double t : layers.thickness) EXPECT_LT(t, 0.6);
}

// Two plates meeting at a sharp edge x = 1 with the included angle `angle_deg` (a closed
// trailing edge), y in [0, 1], fluid outside.
Surface wedge(double angle_deg, int nx, int ny) {
  const double slope = std::tan(0.5 * angle_deg * std::numbers::pi / 180.0);
  Surface s;
  auto upper = [&](int i, int j) {
    const double x = static_cast<double>(i) / nx;
    return Vec3{x, static_cast<double>(j) / ny, slope * (1.0 - x)};
  };
  auto lower = [&](int i, int j) {
    const double x = static_cast<double>(i) / nx;
    return Vec3{x, static_cast<double>(j) / ny, -slope * (1.0 - x)};
  };
  add_grid(s, nx, ny, upper, false);
  add_grid(s, nx, ny, lower, true, true);
  return s;
}

TEST(PrismLayer, SharpWedgeWithoutPinningGivesNoInvertedPrism) {
  for (double angle : {5.72, 2.0, 0.5}) {  // 5.72 deg: the NACA 65A004's closed trailing edge
    for (int passes : {10, 0}) {
      const Surface s = wedge(angle, 10, 6);
      PrismLayerSpec spec;
      spec.first_height_m = 1e-4;  // a stack of 0.118 over edges of 0.1 to 0.17
      spec.layers = 30;
      spec.smoothing_passes = passes;
      spec.pin_edge_angle_deg = 180.0;  // one marching direction at the edge too
      const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
      SCOPED_TRACE(std::to_string(angle) + " deg, " + std::to_string(passes) + " passes");
      expect_valid(s, layers);
      // The edge's direction is the bisector, seen from its triangles at half the wedge angle:
      // the corner Jacobian there is about sin(angle / 2).
      const double half = 0.5 * angle * std::numbers::pi / 180.0;
      EXPECT_GT(layers.min_scaled_jacobian, 0.5 * std::sin(half));
      for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
        if (std::abs(s.points[v].x - 1.0) > 1e-12) continue;
        EXPECT_GT(layers.direction[v].x, 0.999);
        EXPECT_EQ(layers.first_height[v], 1e-4) << "the first height is kept";
        // Unsmoothed, the directions turn by ~90 deg over the edge's cells: the turning limit
        // thins the stack there (to 0.1 / sqrt 2 at most).
        if (passes == 0) {
          EXPECT_LT(layers.thickness[v], 0.075);
        }
      }
    }
  }
}

// Pinned (the default): the edge's points stay on the wall, the cells over the triangles at the
// edge collapse into pyramids (one pinned point) and tetrahedra (two), the other prisms march
// along their own faces' normals and are nearly right: the smallest corner Jacobian is far above
// the sin(angle / 2) of one shared direction (0.05 at 5.72 deg). The wedge's side edges (y = 0
// and y = 1, open) are not sharp.
TEST(PrismLayer, SharpWedgeEdgeIsPinnedAndItsPrismsAreNotFlat) {
  for (double angle : {5.72, 2.0, 0.5}) {
    const Surface s = wedge(angle, 10, 6);
    PrismLayerSpec spec;
    spec.first_height_m = 1e-4;
    spec.layers = 30;
    const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
    SCOPED_TRACE(std::to_string(angle) + " deg");
    expect_valid(s, layers);
    EXPECT_EQ(layers.pinned_points, 7);  // the edge x = 1: 7 points (6 cells in y)
    // 24 triangles at the edge (12 upper, 12 lower) carry 2 pinned points (tetrahedra) or 1
    // (pyramids), 30 layers each.
    EXPECT_EQ(layers.pyramids.size(), 12u * 30u);
    EXPECT_EQ(layers.tets.size(), 12u * 30u);
    EXPECT_GT(layers.min_scaled_jacobian, 0.5);
    for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
      if (std::abs(s.points[v].x - 1.0) < 1e-12) {
        EXPECT_LT(layers.slot[v], 0);
        EXPECT_EQ(layers.point_index(v, spec.layers), v);
      } else {
        EXPECT_GE(layers.slot[v], 0);
        EXPECT_EQ(layers.first_height[v], 1e-4) << "the first height is kept";
      }
    }
  }
}

TEST(PrismLayer, ConcaveRightAngleCornerIsThinnedAndStaysPositive) {
  // Floor z = 0 (x in [0, 1]) and wall x = 0 (z in [0, 1]), fluid in the quadrant x, z > 0.
  Surface s;
  add_grid(
      s, 8, 5,
      [](int i, int j) {
        return Vec3{i / 8.0, j / 5.0, 0.0};
      },
      false);
  add_grid(
      s, 8, 5,
      [](int i, int j) {
        return Vec3{0.0, j / 5.0, i / 8.0};
      },
      true, true);
  PrismLayerSpec spec;
  spec.first_height_m = 0.005;
  spec.layers = 16;  // 0.437 thick: 3.5 corner cells (0.125)
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, layers);
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    const Vec3& p = s.points[v];
    if (p.x == 0.0 && p.z == 0.0) {
      EXPECT_NEAR(layers.direction[v].x, std::sqrt(0.5), 1e-12);
      EXPECT_NEAR(layers.direction[v].z, std::sqrt(0.5), 1e-12);
      EXPECT_LT(layers.thickness[v], 0.9 * layers.full_thickness);
    }
    for (int k = 1; k <= spec.layers; ++k) {
      EXPECT_GE(lifted(s, layers, v, k).x, 0.0);
      EXPECT_GE(lifted(s, layers, v, k).z, 0.0);
    }
  }
}

TEST(PrismLayer, FacingPlatesAreThinnedUntilTheirLayersDoNotCross) {
  // Plates z = 0 (fluid above) and z = 0.1 (fluid below): a 0.118 stack on each would cross the
  // other plate and the other stack; the repair halves both until the stacks part.
  Surface s;
  add_grid(
      s, 6, 6,
      [](int i, int j) {
        return Vec3{i / 6.0, j / 6.0, 0.0};
      },
      false);
  add_grid(
      s, 6, 6,
      [](int i, int j) {
        return Vec3{i / 6.0, j / 6.0, 0.1};
      },
      true);
  PrismLayerSpec spec;
  spec.first_height_m = 1e-4;
  spec.layers = 30;
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, layers);
  EXPECT_GE(layers.repair_passes, 2);
  const auto n = static_cast<Index>(s.points.size());
  for (Index v = 0; v < n; ++v) {
    EXPECT_LT(layers.thickness[v], 0.05);
    EXPECT_EQ(layers.first_height[v], 1e-4);
  }
  // Without repair passes the crossing is an error naming the place.
  spec.max_repair_passes = 0;
  try {
    extrude_prism_layers(s.points, s.triangles, spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crossing after 0 repair passes, first at ("),
              std::string::npos)
        << e.what();
  }
}

TEST(PrismLayer, FlatPlateHeightsAreExactlyGeometric) {
  Surface s;
  add_grid(
      s, 7, 5,
      [](int i, int j) {
        return Vec3{0.1 * i, 0.13 * j + 0.01 * i, 0.0};
      },
      false);
  PrismLayerSpec spec;
  spec.first_height_m = 1e-5;
  spec.growth = 1.25;
  spec.layers = 20;
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, layers);
  EXPECT_EQ(layers.reduced_points, 0);
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    EXPECT_EQ(layers.direction[v].z, 1.0);
    EXPECT_EQ(layers.first_height[v], 1e-5);
    double h = 1e-5;
    for (int k = 1; k <= spec.layers; ++k, h *= 1.25) {
      const Vec3 below = lifted(s, layers, v, k - 1), above = lifted(s, layers, v, k);
      EXPECT_EQ(above.x, s.points[v].x);
      EXPECT_EQ(above.y, s.points[v].y);
      EXPECT_NEAR(above.z - below.z, h, 1e-12 * h) << "layer " << k;
    }
  }
}

TEST(PrismLayer, SymmetryPlaneKeepsTheDirectionsInThePlane) {
  // Hemisphere y >= 0 of the icosphere, its equator snapped into y = 0.
  Surface full = icosphere(3, 1.0);
  Surface s;
  std::vector<Index> map(full.points.size(), -1);
  for (const auto& t : full.triangles) {
    if (full.points[t[0]].y < -1e-9 || full.points[t[1]].y < -1e-9 || full.points[t[2]].y < -1e-9)
      continue;
    std::array<Index, 3> u{};
    for (int k = 0; k < 3; ++k) {
      if (map[t[k]] < 0) {
        map[t[k]] = static_cast<Index>(s.points.size());
        s.points.push_back(full.points[t[k]]);
      }
      u[k] = map[t[k]];
    }
    s.triangles.push_back(u);
  }
  std::vector<Vec3> planes(s.points.size());
  Index on_plane = 0;
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    if (std::abs(s.points[v].y) < 1e-9) {
      s.points[v].y = 0.0;
      planes[v] = {0, 1, 0};
      ++on_plane;
    }
  }
  ASSERT_GT(on_plane, 10);
  PrismLayerSpec spec;
  spec.first_height_m = 0.01;
  spec.layers = 6;
  const PrismLayers layers = extrude_prism_layers(s.points, s.triangles, spec, planes);
  expect_valid(s, layers);
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    if (planes[v].y != 1.0) continue;
    EXPECT_EQ(layers.direction[v].y, 0.0);
    for (int k = 1; k <= spec.layers; ++k) EXPECT_EQ(lifted(s, layers, v, k).y, 0.0);
  }
}

// A thin cylinder (radius 1 cm, 60 wall edges of 1 mm round it, 5 cm along it), like a leading
// edge resolved by short chordwise edges: the plain turning limit keeps the stack near the
// radius (top edges at most twice the wall edges); fan_length_m lets the directions fan out to
// the full stack, with the prisms still positive and the rays radial.
TEST(PrismLayer, FanLengthLetsTheLayersOpenRoundASmallRadius) {
  const double r = 0.01;
  const int around = 60;
  Surface s;
  add_grid(
      s, around, 4,
      [&](int i, int j) {
        const double a = 2.0 * std::numbers::pi * i / around;
        return Vec3{r * std::cos(a), 0.05 * j, r * std::sin(a)};
      },
      true, true);
  PrismLayerSpec spec;
  spec.first_height_m = 1e-3;
  spec.growth = 1.2;
  spec.layers = 10;
  const double full = stack_thickness(1e-3, 1.2, 10);  // 26 mm, 2.6 radii
  const PrismLayers plain = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, plain);
  // Wall edge 2 r sin(3 deg), direction change 2 sin(3 deg): T <= r.
  for (double t : plain.thickness) EXPECT_LE(t, r * (1.0 + 1e-12));
  spec.fan_length_m = 0.02;  // T <= 0.02 / 0.105 = 0.19 m: the full stack
  const PrismLayers fanned = extrude_prism_layers(s.points, s.triangles, spec);
  expect_valid(s, fanned);
  for (Index v = 0; v < static_cast<Index>(s.points.size()); ++v) {
    EXPECT_NEAR(fanned.thickness[v], full, 1e-12 * full) << v;
    const Vec3 radial{s.points[v].x / r, 0.0, s.points[v].z / r};
    EXPECT_GT(dot(fanned.direction[v], radial), 1.0 - 1e-6) << v;
  }
  spec.fan_length_m = -1.0;
  EXPECT_THROW(extrude_prism_layers(s.points, s.triangles, spec), InputError);
}

TEST(PrismLayer, LayerHeightsBelowTheFullStack) {
  const double full = stack_thickness(1e-3, 1.2, 10);
  const auto h = layer_heights(full, 1e-3, 1.2, 10);
  EXPECT_NEAR(h.back(), full, 1e-15);
  const auto lowered = layer_heights(0.5 * full, 1e-3, 1.2, 10);  // growth lowered, h1 kept
  EXPECT_NEAR(lowered[0], 1e-3, 1e-18);
  EXPECT_NEAR(lowered.back(), 0.5 * full, 1e-12);
  const auto uniform = layer_heights(5e-3, 1e-3, 1.2, 10);  // below 10 h1: uniform
  EXPECT_NEAR(uniform[0], 5e-4, 1e-18);
  EXPECT_NEAR(uniform.back(), 5e-3, 1e-15);
}

TEST(PrismLayer, WallSpacingAtTheReferenceReynoldsNumber) {
  // Re = 1.58e6 on the root chord 0.5587 m: Cf = 0.027 Re^(-1/7) = 3.514e-3,
  // u_tau / U = 0.04192, y1(y+ = 1) = 8.436e-6 m, delta = 0.16 c Re^(-1/7) = 11.64 mm.
  const WallSpacingEstimate e = estimate_wall_spacing(1.0, 1.58e6, 0.5587);
  EXPECT_NEAR(e.skin_friction, 3.5143e-3, 1e-7);
  EXPECT_NEAR(e.friction_velocity_ratio, 0.041918, 1e-6);
  EXPECT_NEAR(e.first_height_m, 8.4356e-6, 1e-9);
  EXPECT_NEAR(e.thickness_m, 0.011635, 1e-6);
  // 31 layers of growth 1.2 from 8.4 um hold the 11.6 mm boundary layer...
  EXPECT_EQ(layers_to_cover(e.first_height_m, 1.2, e.thickness_m, 1.0), 31);
  // ... unless the layers reach the local tetrahedron size first (h1 1.2^(n-1) <= 1 mm).
  EXPECT_EQ(layers_to_cover(e.first_height_m, 1.2, e.thickness_m, 1e-3), 27);
}

TEST(PrismLayer, ErrorsNameTheProblem) {
  Surface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  s.triangles = {{0, 1, 2}, {1, 0, 2}};  // folded onto itself: no visible direction
  auto message = [&](const PrismLayerSpec& spec) {
    try {
      extrude_prism_layers(s.points, s.triangles, spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({}).find("no marching direction"), std::string::npos) << message({});
  PrismLayerSpec bad;
  bad.growth = 0.9;
  EXPECT_NE(message(bad).find("growth"), std::string::npos);
  bad = {};
  bad.first_height_m = 0.0;
  EXPECT_NE(message(bad).find("first_height_m"), std::string::npos);
  s.triangles = {{0, 1, 1}};
  EXPECT_NE(message({}).find("degenerate"), std::string::npos);
}

}  // namespace
}  // namespace mtsflow::mesh
