// The coarse background grid (and its wing-alone and store-alone variants): markers, quality,
// far-field distance, fall-path refinement and the median-dual volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/topology.hpp"
#include "geometry_test_support.hpp"

namespace mtsflow::geometry {
namespace {

using mesh::Index;
using test::coarse_grid;

void expect_markers(const mesh::Mesh& m, std::vector<std::string> names) {
  ASSERT_EQ(m.marker_count(), static_cast<mesh::Index>(names.size()));
  for (const auto& n : names) EXPECT_GE(m.find_marker(n), 0) << n;
}

void expect_valid(const mesh::Mesh& m, const std::string& name) {
  mesh::Mesh copy = m;
  const mesh::BoundaryReport b = mesh::prepare_boundary(copy, name);
  EXPECT_EQ(b.untagged_faces, 0);
  const mesh::QualityReport q = mesh::summarize_quality(m, mesh::compute_cell_quality(m));
  EXPECT_NO_THROW(mesh::require_no_inverted(q, name));
  EXPECT_GT(q.min_volume, 0.0);
  const mesh::MedianDual dual = mesh::build_median_dual(m);
  double sum = 0.0;
  for (double v : dual.volume) sum += v;
  EXPECT_NEAR(sum, q.total_volume, 1e-10 * q.total_volume);
}

TEST(BackgroundGrid, MarkersQualityAndDualVolume) {
  const mesh::Mesh& m = coarse_grid(GridKind::background);
  expect_markers(m, {"wing", "symmetry", "farfield"});
  expect_valid(m, "background");
}

TEST(BackgroundGrid, FarFieldAtLeastTenRootChordsAway) {
  const mesh::Mesh farfield = extract_surface(coarse_grid(GridKind::background), "farfield");
  const double d = 10.0 * 0.5587;
  for (const Vec3& p : farfield.points()) {
    // Distance from the wing's bounding box (x 0..1.18, y 0..0.762, z +-0.012).
    const double dx = std::max({0.0 - p.x, 0.0, p.x - 1.1776});
    const double dy = std::max(0.0, p.y - 0.762);
    const double dz = std::max({-0.012 - p.z, 0.0, p.z - 0.012});
    ASSERT_GE(std::sqrt(dx * dx + dy * dy + dz * dz), d - 1e-9);
  }
}

// Largest cell volume with its centroid inside the box [lo, hi].
double largest_cell_in(const mesh::Mesh& m, const Vec3& lo, const Vec3& hi) {
  const auto q = mesh::compute_cell_quality(m);
  double largest = 0.0;
  for (mesh::Index c = 0; c < m.cell_count(); ++c) {
    const Vec3 x = mesh::centroid(m, m.cell(c));
    if (x.x < lo.x || x.y < lo.y || x.z < lo.z || x.x > hi.x || x.y > hi.y || x.z > hi.z) continue;
    largest = std::max(largest, q.volume[static_cast<std::size_t>(c)]);
  }
  return largest;
}

Index points_in(const mesh::Mesh& m, const Vec3& lo, const Vec3& hi) {
  return static_cast<Index>(std::count_if(m.points().begin(), m.points().end(), [&](const Vec3& p) {
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
  }));
}

TEST(BackgroundGrid, RefinedAlongTheFallPath) {
  // 4-5 m below the store: plateau of 0.1 m tetrahedra (regular volume 1.2e-4 m^3).
  const Vec3 lo{0.3, 0.3, -4.9}, hi{0.9, 0.45, -4.0};
  const double fall = largest_cell_in(coarse_grid(GridKind::background), lo, hi);
  EXPECT_GT(fall, 0.0);
  EXPECT_LT(fall, 8.0 * 1.2e-4);
  // The wing-alone grid is not refined there.
  const Vec3 lo_big{0.0, 0.1, -4.9}, hi_big{1.2, 0.7, -3.5};
  EXPECT_GT(points_in(coarse_grid(GridKind::background), lo_big, hi_big),
            20 * (points_in(coarse_grid(GridKind::wing_alone), lo_big, hi_big) + 1));
}

TEST(BackgroundGrid, WingAloneVariant) {
  const mesh::Mesh& m = coarse_grid(GridKind::wing_alone);
  expect_markers(m, {"wing", "symmetry", "farfield"});
  expect_valid(m, "wing_alone");
  EXPECT_LT(m.point_count(), coarse_grid(GridKind::background).point_count());
}

TEST(StoreGrid, NearBodyMarkersQualityAndDualVolume) {
  const mesh::Mesh& m = coarse_grid(GridKind::store);
  expect_markers(m, {"store", "overset"});
  expect_valid(m, "store");
}

TEST(StoreGrid, StoreAloneVariant) {
  const mesh::Mesh& m = coarse_grid(GridKind::store_alone);
  expect_markers(m, {"store", "farfield"});
  expect_valid(m, "store_alone");
}

}  // namespace
}  // namespace mtsflow::geometry
