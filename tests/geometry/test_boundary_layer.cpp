// Reference grids with prism boundary layers (coarse level, y+ ~ 1 at the reference Reynolds
// number): the wing-alone grid and the store's near-body grid. Prism counts, positivity, the first
// height on the wall, the symmetry plane, markers, watertightness (the median dual closes) and
// the cache key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/prism_layer.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/topology.hpp"
#include "geometry_test_support.hpp"
#include "io/geometry/grid_detail.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {
namespace {

using mesh::Index;

ReferenceGeometry layered_geometry() {
  ReferenceGeometry g;
  g.boundary_layer = reference_boundary_layer(g, MeshLevel::coarse);
  return g;
}

// The layered coarse grid of that kind (generated once into the test cache), boundary prepared.
const mesh::Mesh& layered_grid(GridKind kind) {
  static std::map<GridKind, mesh::Mesh> grids;
  auto it = grids.find(kind);
  if (it == grids.end()) {
    const auto cache = std::filesystem::path(MTSFLOW_TEST_TMP) / "cache";
    CachedGrid g = cached_grid(kind, layered_geometry(), MeshLevel::coarse, cache);
    const mesh::BoundaryReport b = mesh::prepare_boundary(g.mesh, std::string(grid_name(kind)));
    EXPECT_EQ(b.untagged_faces, 0);
    it = grids.emplace(kind, std::move(g.mesh)).first;
  }
  return it->second;
}

Index faces_on(const mesh::Mesh& m, std::string_view marker, std::size_t size) {
  const Index id = m.find_marker(marker);
  Index n = 0;
  for (Index f = 0; f < m.boundary_face_count(); ++f)
    if (m.boundary_face_marker(f) == id && m.boundary_face(f).size() == size) ++n;
  return n;
}

// Every prism by its bottom triangle (sorted point ids).
std::map<std::array<Index, 3>, Index> prisms_by_bottom(const mesh::Mesh& m) {
  std::map<std::array<Index, 3>, Index> bottom;
  for (Index c = 0; c < m.cell_count(); ++c) {
    if (m.cell_type(c) != mesh::CellType::prism) continue;
    const auto v = m.cell(c);
    std::array<Index, 3> key{v[0], v[1], v[2]};
    std::sort(key.begin(), key.end());
    bottom[key] = c;
  }
  return bottom;
}

// Prisms whose bottom triangle is a face of `marker`: the first layer. Returns the heights of
// its vertical edges; `collapsed` counts the wall triangles without a prism (a point pinned on a
// sharp edge: pyramids and tetrahedra over them).
std::vector<double> first_layer_heights(const mesh::Mesh& m, std::string_view marker,
                                        Index& collapsed) {
  collapsed = 0;
  const auto bottom = prisms_by_bottom(m);
  std::vector<double> heights;
  const Index id = m.find_marker(marker);
  for (Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != id) continue;
    const auto fv = m.boundary_face(f);
    std::array<Index, 3> key{fv[0], fv[1], fv[2]};
    std::sort(key.begin(), key.end());
    const auto it = bottom.find(key);
    if (it == bottom.end()) {
      ++collapsed;
      continue;
    }
    const auto v = m.cell(it->second);
    for (int k = 0; k < 3; ++k) heights.push_back(norm(m.point(v[k + 3]) - m.point(v[k])));
  }
  return heights;
}

// The sine of the angle between a prism's base triangle and its three marching edges, smallest of
// the three: 1 for a right prism, 0 for a flat one. Unlike the corner scaled Jacobian it does not
// fall with the base triangle's own anisotropy (the structured wing surface has 0.2 mm x 35 mm
// triangles round the leading edge, whose corner Jacobians are sin 0.3 deg).
double ray_incidence(const std::array<Vec3, 6>& x) {
  const Vec3 n = cross(x[1] - x[0], x[2] - x[0]);
  double s = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const Vec3 r = x[k + 3] - x[k];
    s = std::min(s, dot(n, r) / (norm(n) * norm(r)));  // Gmsh order: n points to the top
  }
  return s;
}

// min_incidence: the bound on the smallest ray_incidence of the prisms.
void expect_layered_grid(const mesh::Mesh& m, std::string_view wall,
                         const std::vector<std::string>& markers, double min_incidence) {
  const BoundaryLayerSpec bl = *layered_geometry().boundary_layer;
  ASSERT_EQ(m.marker_count(), static_cast<Index>(markers.size()));
  for (const auto& name : markers) EXPECT_GE(m.find_marker(name), 0) << name;
  const auto counts = m.cell_type_counts();
  const Index wall_triangles = faces_on(m, wall, 3);
  Index collapsed = 0;
  const auto h = first_layer_heights(m, wall, collapsed);
  // A prism stack on every wall triangle but those at a sharp edge (the wing's closed trailing
  // edge), where pyramids (one pinned point) and tetrahedra (two) stand instead.
  EXPECT_EQ(counts[static_cast<int>(mesh::CellType::prism)],
            bl.layers * (wall_triangles - collapsed));
  EXPECT_LT(collapsed, wall_triangles / 4);
  EXPECT_EQ(counts[static_cast<int>(mesh::CellType::pyramid)] % bl.layers, 0);
  EXPECT_LE(counts[static_cast<int>(mesh::CellType::pyramid)], bl.layers * collapsed);
  EXPECT_GT(counts[static_cast<int>(mesh::CellType::tet)], 0);
  EXPECT_EQ(counts[static_cast<int>(mesh::CellType::hex)], 0);

  const mesh::QualityReport q = mesh::summarize_quality(m, mesh::compute_cell_quality(m));
  EXPECT_NO_THROW(mesh::require_no_inverted(q, std::string(wall)));
  EXPECT_GT(q.min_volume, 0.0);
  double min_jacobian = INFINITY, min_ray = INFINITY;
  std::array<Vec3, 6> x;
  for (Index c = 0; c < m.cell_count(); ++c) {
    if (m.cell_type(c) != mesh::CellType::prism) continue;
    const auto v = m.cell(c);
    for (int k = 0; k < 6; ++k) x[k] = m.point(v[k]);
    min_jacobian = std::min(min_jacobian, mesh::prism_min_scaled_jacobian(x));
    min_ray = std::min(min_ray, ray_incidence(x));
  }
  EXPECT_GT(min_jacobian, 0.0);
  EXPECT_GT(min_ray, min_incidence);

  // The first layer is first_cell_height_m high wherever the stack was not thinned below
  // layers * first_cell_height_m (h1 is kept while the growth rate is lowered), nowhere higher.
  const auto exact = std::count_if(h.begin(), h.end(), [&](double v) {
    return std::abs(v - bl.first_cell_height_m) < 1e-9 * bl.first_cell_height_m;
  });
  EXPECT_GT(static_cast<double>(exact), 0.95 * static_cast<double>(h.size()));
  for (double v : h) EXPECT_LE(v, bl.first_cell_height_m * (1.0 + 1e-9));

  // Watertight: every control volume closes, and the dual volumes add up to the mesh volume.
  const mesh::MedianDual dual = mesh::build_median_dual(m);
  EXPECT_LT(mesh::max_closure_error(m, dual), 1e-10);
  double sum = 0.0;
  for (double v : dual.volume) sum += v;
  EXPECT_NEAR(sum, q.total_volume, 1e-10 * q.total_volume);

  std::cout << "[ layers   ] " << wall << ": " << m.point_count() << " points, "
            << counts[static_cast<int>(mesh::CellType::prism)] << " prisms (" << wall_triangles
            << " wall triangles x " << bl.layers << ", " << collapsed << " collapsed), "
            << counts[static_cast<int>(mesh::CellType::pyramid)] << " pyramids, "
            << counts[static_cast<int>(mesh::CellType::tet)] << " tets, h1 "
            << bl.first_cell_height_m << " m, g " << bl.growth << ", " << exact << "/" << h.size()
            << " first heights exact, min scaled Jacobian " << min_jacobian
            << ", min ray incidence " << min_ray << ", max skewness " << q.max_skewness
            << ", max aspect ratio " << q.max_aspect_ratio << ", min volume " << q.min_volume
            << " m^3\n";
}

TEST(BoundaryLayerGrid, ReferenceLayersForYPlusOne) {
  const BoundaryLayerSpec b = *layered_geometry().boundary_layer;
  EXPECT_NEAR(b.first_cell_height_m, 8.4356e-6, 1e-9);
  EXPECT_EQ(b.growth, 1.2);
  EXPECT_EQ(b.layers, 31);  // the 11.6 mm boundary layer; the last layer (2 mm) < 11 mm
  // Even the fine level's wing edges (2.6 mm) stay above the last layer's 2 mm.
  EXPECT_EQ(reference_boundary_layer(ReferenceGeometry{}, MeshLevel::fine).layers, 31);
  // y+ = 5: 5 times the height, fewer layers.
  const BoundaryLayerSpec five =
      reference_boundary_layer(ReferenceGeometry{}, MeshLevel::coarse, 5.0);
  EXPECT_NEAR(five.first_cell_height_m, 5.0 * b.first_cell_height_m, 1e-15);
  EXPECT_EQ(five.layers, 23);
}

TEST(BoundaryLayerGrid, WingAlonePrismsOnTheWingTetrahedraOutside) {
  const mesh::Mesh& m = layered_grid(GridKind::wing_alone);
  // No prism is flat: one marching direction at the closed trailing edge saw its triangles at
  // the half wedge angle (sin 2.9 deg = 0.05); with the sharp edges pinned (the trailing edge,
  // the tip's edges) and the leading edge resolved by the structured surface, every ray sees
  // its triangles at 42 deg or more (0.675, near the tip's leading-edge corner).
  expect_layered_grid(m, "wing", {"wing", "symmetry", "farfield"}, 0.6);
  // The prisms' side faces at the root lie in the symmetry plane, with the triangles there.
  const BoundaryLayerSpec bl = *layered_geometry().boundary_layer;
  const Index quads = faces_on(m, "symmetry", 4);
  EXPECT_GT(quads, 0);
  EXPECT_EQ(quads % bl.layers, 0);
  const Index symmetry = m.find_marker("symmetry");
  for (Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != symmetry) continue;
    for (Index v : m.boundary_face(f)) ASSERT_LT(std::abs(m.point(v).y), 1e-12);
  }
  for (const Vec3& p : m.points()) ASSERT_GE(p.y, 0.0) << "a layer point beyond the symmetry plane";
  EXPECT_EQ(faces_on(m, "wing", 4), 0);
  EXPECT_EQ(faces_on(m, "farfield", 4), 0);
}

// The structured surface under the layers: the chordwise progression from the leading edge
// resolves the nose (no wall point pinned there), pinned points only at the trailing edge and the
// tip's edges.
TEST(BoundaryLayerGrid, WingSurfaceIsStructuredWithTheLeadingEdgeResolved) {
  const mesh::Mesh& m = layered_grid(GridKind::wing_alone);
  const WingSpec wing{};
  const detail::WingSurfaceSpacing spacing = detail::wing_surface_spacing(MeshLevel::coarse);
  // Root section: the wall points in y = 0 in chordwise order on the upper side.
  std::vector<double> upper;
  Index collapsed_elsewhere = 0;
  const auto has_prism = prisms_by_bottom(m);
  const Index id = m.find_marker("wing");
  std::set<Index> root_upper;
  for (Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != id) continue;
    const auto fv = m.boundary_face(f);
    Vec3 centre{};
    for (Index v : fv) {
      centre = centre + (1.0 / 3.0) * m.point(v);
      if (std::abs(m.point(v).y) < 1e-12 && m.point(v).z >= 0.0) root_upper.insert(v);
    }
    std::array<Index, 3> key{fv[0], fv[1], fv[2]};
    std::sort(key.begin(), key.end());
    const double x_over_c =
        (centre.x - wing_leading_edge_x_m(wing, centre.y)) / wing_chord_m(wing, centre.y);
    const bool tip = centre.y > wing.semi_span_m - 0.05;
    if (!has_prism.count(key) && x_over_c < 0.9 && !tip) ++collapsed_elsewhere;
  }
  EXPECT_EQ(collapsed_elsewhere, 0) << "wall triangles pinned away from the trailing edge and tip";
  for (Index v : root_upper) upper.push_back(m.point(v).x);
  std::sort(upper.begin(), upper.end());
  ASSERT_GT(upper.size(), 20u);
  // The first spacing is an arc length; the chord-wise x step at the nose is shorter.
  const double first = spacing.leading_edge_over_c * wing.root_chord_m;
  EXPECT_GT(upper[1] - upper[0], 0.1 * first);
  EXPECT_LT(upper[1] - upper[0], first);
  EXPECT_LT(upper.back() - upper[upper.size() - 2],
            2.0 * spacing.trailing_edge_over_c * wing.root_chord_m);
}

// progression(): the count and ratio of a geometric progression filling a curve.
TEST(BoundaryLayerGrid, ProgressionFillsTheCurveFromTheFirstSpacing) {
  for (const auto& [length, h0, h1] :
       {std::array<double, 3>{0.2235, 2.2e-4, 0.022}, {0.335, 3.2e-3, 0.022}, {1.0, 0.1, 0.1}}) {
    const detail::Progression p = detail::progression(length, h0, h1);
    double sum = 0.0, h = h0;
    for (int k = 0; k < p.intervals; ++k, h *= p.ratio) sum += h;
    EXPECT_NEAR(sum, length, 1e-12 * length);
    const double last = h0 * std::pow(p.ratio, p.intervals - 1);
    EXPECT_GT(last, h1 / p.ratio / 1.2);
    EXPECT_LT(last, h1 * p.ratio * 1.2);
  }
  EXPECT_EQ(detail::progression(1.0, 0.1, 0.1).intervals, 10);
  EXPECT_THROW(detail::progression(0.01, 0.02, 0.005), RunError);
}

TEST(BoundaryLayerGrid, GenerationIsDeterministicAndTheCacheRoundTrips) {
  const mesh::Mesh& cached = layered_grid(GridKind::wing_alone);  // read back from the .msh
  mesh::Mesh fresh = generate_grid(GridKind::wing_alone, layered_geometry(), MeshLevel::coarse);
  mesh::prepare_boundary(fresh, "wing_alone");
  ASSERT_EQ(fresh.point_count(), cached.point_count());
  ASSERT_EQ(fresh.cell_count(), cached.cell_count());
  ASSERT_EQ(fresh.boundary_face_count(), cached.boundary_face_count());
  for (Index i = 0; i < fresh.point_count(); ++i) ASSERT_EQ(fresh.point(i), cached.point(i));
  const auto a = fresh.cell_nodes(), b = cached.cell_nodes();
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
}

TEST(BoundaryLayerGrid, StorePrismsOnTheStore) {
  // Its flattest prisms (ray incidence 0.155, corner Jacobian 0.0081) are at the ogive's tip,
  // a point (only edges are pinned).
  expect_layered_grid(layered_grid(GridKind::store), "store", {"store", "overset"}, 0.1);
}

TEST(BoundaryLayerGrid, LayersAreInTheCacheKeyAndOffByDefault) {
  const ReferenceGeometry plain{};
  EXPECT_FALSE(plain.boundary_layer.has_value());
  ReferenceGeometry a = layered_geometry(), b = a;
  b.boundary_layer->layers -= 1;
  const auto h0 = grid_input_hash(GridKind::wing_alone, plain, MeshLevel::coarse);
  const auto ha = grid_input_hash(GridKind::wing_alone, a, MeshLevel::coarse);
  const auto hb = grid_input_hash(GridKind::wing_alone, b, MeshLevel::coarse);
  EXPECT_NE(h0, ha);
  EXPECT_NE(ha, hb);
}

}  // namespace
}  // namespace mtsflow::geometry
