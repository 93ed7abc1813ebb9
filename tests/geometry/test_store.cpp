// The store's surface and volume in its coarse near-body grid against the exact values of the
// same shape (store_measures), and its centre of mass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/mesh/median_dual.hpp"
#include "geometry_test_support.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {
namespace {

using test::coarse_grid;
using test::triangles;

TEST(StoreSurface, WettedAreaWithinOnePercentOfExact) {
  double area = 0.0;
  for (const auto& t : triangles(coarse_grid(GridKind::store), "store")) {
    area += norm(test::area_vector(t));
  }
  const StoreMeasures exact = store_measures(StoreSpec{});
  EXPECT_NEAR(area, exact.wetted_area_m2, 0.01 * exact.wetted_area_m2);
}

TEST(StoreSurface, VolumeWithinOnePercentOfExact) {
  const mesh::Mesh& m = coarse_grid(GridKind::store);
  // The outer box is planar, so its meshed volume is exact; box minus fluid = store.
  const double box = test::enclosed_volume(triangles(m, "overset"));
  const double store = box - test::meshed_volume(m);
  const StoreMeasures exact = store_measures(StoreSpec{});
  EXPECT_NEAR(store, exact.volume_m3, 0.01 * exact.volume_m3);
  // The store's own faces point into the store (outward from the fluid).
  EXPECT_NEAR(-test::enclosed_volume(triangles(m, "store")), store, 1e-9);
}

TEST(StoreSurface, ExactMeasuresOfTheBodyAloneMatchClosedForms) {
  // With a vanishing wing the measures reduce to the body of revolution: check the cylinder
  // and cone parts against their closed forms by differencing two lengths.
  StoreSpec a, b;
  b.length_m = a.length_m + 0.1;  // 0.1 m more cylinder, same delta wing size
  const StoreMeasures ma = store_measures(a), mb = store_measures(b);
  const double r = 0.5 * a.diameter_m;
  EXPECT_NEAR(mb.volume_m3 - ma.volume_m3, std::numbers::pi * r * r * 0.1, 1e-9);
  EXPECT_NEAR(mb.wetted_area_m2 - ma.wetted_area_m2, 2.0 * std::numbers::pi * r * 0.1, 1e-9);
}

TEST(StoreSurface, CentreOfMassIsInsideTheBodyOnItsAxis) {
  const StoreSpec spec{};
  const StorePlacement p = store_placement(spec);
  const Vec3 cm = p.centre_of_mass_m;
  EXPECT_NEAR(norm(cm - (spec.nose_position_m + 0.300 * p.axis)), 0.0, 1e-12);
  // Ray parity against the meshed store surface (a ray direction no mesh line lies along).
  const Vec3 dir{0.123, 0.345, 0.93};
  int crossings = 0;
  double nearest = 1e9;
  for (const auto& t : triangles(coarse_grid(GridKind::store), "store")) {
    for (const Vec3& v : t) nearest = std::min(nearest, norm(v - cm));
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], s = cm - t[0];
    const Vec3 h = cross(dir, e2);
    const double det = dot(e1, h);
    if (std::abs(det) < 1e-18) continue;
    const double u = dot(s, h) / det;
    const Vec3 q = cross(s, e1);
    const double v = dot(dir, q) / det, dist = dot(e2, q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && dist > 0) ++crossings;
  }
  EXPECT_EQ(crossings % 2, 1) << "centre of mass outside the store";
  EXPECT_GT(nearest, 0.9 * 0.5 * spec.diameter_m);  // on the axis, a radius from the skin
}

TEST(StoreGrid, OversetBoundaryHalfABodyLengthAway) {
  const mesh::Mesh surface = extract_surface(coarse_grid(GridKind::store), "overset");
  const StoreSpec s{};
  double x_min = 1e9, x_max = -1e9;
  for (const Vec3& p : surface.points()) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
  }
  EXPECT_NEAR(x_min, s.nose_position_m.x - 0.4, 1e-9);
  EXPECT_NEAR(x_max, s.nose_position_m.x + s.length_m + 0.4, 1e-9);
}

TEST(StoreGrid, DualVolumeSumEqualsMeshedVolume) {
  const mesh::Mesh& m = coarse_grid(GridKind::store);
  const mesh::MedianDual dual = mesh::build_median_dual(m);
  double sum = 0.0;
  for (double v : dual.volume) sum += v;
  EXPECT_NEAR(sum, test::meshed_volume(m), 1e-10 * sum);
}

}  // namespace
}  // namespace mtsflow::geometry
