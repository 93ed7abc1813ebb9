// The carrier wing's surface in the coarse background grid against the AGARD 445.6 planform and
// the NACA 65A004 section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include "geometry_test_support.hpp"
#include "io/geometry/section_table.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {
namespace {

using test::coarse_grid;
using test::triangles;

const WingSpec wing{};

TEST(WingSurface, PlanformAreaMatchesAgard) {
  // Upper and lower surfaces both project onto the planform; the tip face projects to nothing.
  double projected = 0.0;
  for (const auto& t : triangles(coarse_grid(GridKind::background), "wing")) {
    projected += std::abs(test::area_vector(t).z);
  }
  EXPECT_NEAR(0.5 * projected, 0.3531, 0.005 * 0.3531);
  EXPECT_NEAR(0.5 * projected, wing_planform_area_m2(wing), 1e-6);
}

TEST(WingSurface, SpanAndSweepAsSpecified) {
  const mesh::Mesh& m = coarse_grid(GridKind::background);
  const mesh::Mesh surface = extract_surface(m, "wing");
  double y_max = 0.0, root_le = 1e9, root_te = -1e9, tip_le = 1e9, tip_te = -1e9;
  for (const Vec3& p : surface.points()) y_max = std::max(y_max, p.y);
  for (const Vec3& p : surface.points()) {
    if (std::abs(p.y) < 1e-9) {
      root_le = std::min(root_le, p.x);
      root_te = std::max(root_te, p.x);
    }
    if (std::abs(p.y - y_max) < 1e-9) {
      tip_le = std::min(tip_le, p.x);
      tip_te = std::max(tip_te, p.x);
    }
  }
  EXPECT_NEAR(y_max, 0.762, 1e-9);
  EXPECT_NEAR(root_le, 0.0, 1e-9);
  EXPECT_NEAR(root_te, 0.5587, 1e-9);
  EXPECT_NEAR(tip_le, 0.8094, 1e-9);
  EXPECT_NEAR(tip_te - tip_le, 0.3682, 1e-9);
  const double deg = 180.0 / std::numbers::pi;
  const double quarter = std::atan2((tip_le + 0.25 * (tip_te - tip_le)) - 0.25 * root_te, y_max);
  EXPECT_NEAR(quarter * deg, 45.0, 0.05);  // AGARD 445.6: 45 deg quarter-chord sweep
  EXPECT_NEAR(wing_quarter_chord_sweep_deg(wing), quarter * deg, 1e-9);
}

TEST(WingSurface, MaximumThicknessFourPercentAt40To50PercentChord) {
  const mesh::Mesh surface = extract_surface(coarse_grid(GridKind::background), "wing");
  for (const double eta : {0.1, 0.5, 0.85}) {
    double best = 0.0, at = -1.0;
    for (const Vec3& p : surface.points()) {
      if (std::abs(p.y / wing.semi_span_m - eta) > 0.08 || p.z <= 0.0) continue;
      const double c = wing_chord_m(wing, p.y);
      const double ratio = 2.0 * p.z / c;
      if (ratio > best) {
        best = ratio;
        at = (p.x - wing_leading_edge_x_m(wing, p.y)) / c;
      }
    }
    EXPECT_NEAR(best, 0.04, 0.0005) << "span station " << eta;
    EXPECT_GE(at, 0.40 - 1e-6) << "span station " << eta;
    EXPECT_LE(at, 0.50) << "span station " << eta;
  }
}

TEST(WingSurface, FollowsTheSectionTable) {
  const SectionTable section = read_section_table(wing.section_file);
  const mesh::Mesh surface = extract_surface(coarse_grid(GridKind::background), "wing");
  int checked = 0;
  for (const Vec3& p : surface.points()) {
    if (p.y > wing.semi_span_m - 1e-9) continue;  // the flat tip's interior
    const double c = wing_chord_m(wing, p.y);
    const double xi = (p.x - wing_leading_edge_x_m(wing, p.y)) / c;
    if (xi < 0.05) continue;  // the spline and the linear table differ most at the nose
    EXPECT_NEAR(std::abs(p.z) / c, half_thickness(section, xi), 2e-4) << p.x << " " << p.y;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(WingSurface, ClosedAndWatertight) {
  const mesh::Mesh& m = coarse_grid(GridKind::background);
  auto edges_of = [&](std::string_view marker) {
    std::map<std::pair<mesh::Index, mesh::Index>, int> count;
    const mesh::Index id = m.find_marker(marker);
    for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
      if (m.boundary_face_marker(f) != id) continue;
      const auto v = m.boundary_face(f);
      for (std::size_t k = 0; k < v.size(); ++k) {
        const mesh::Index a = v[k], b = v[(k + 1) % v.size()];
        ++count[{std::min(a, b), std::max(a, b)}];
      }
    }
    return count;
  };
  const auto wing_edges = edges_of("wing");
  const auto symmetry_edges = edges_of("symmetry");
  int root_edges = 0;
  for (const auto& [edge, n] : wing_edges) {
    if (n == 2) continue;
    ASSERT_EQ(n, 1) << "edge shared by " << n << " wing triangles";
    ASSERT_TRUE(symmetry_edges.count(edge)) << "open wing edge off the symmetry plane";
    EXPECT_LT(std::abs(m.point(edge.first).y), 1e-9);
    ++root_edges;
  }
  EXPECT_GT(root_edges, 40);  // the root section outline
}

TEST(WingSurface, MidSurfaceCoversTheModalGrid) {
  std::vector<std::array<Vec3, 3>> upper;
  for (const auto& t : triangles(coarse_grid(GridKind::background), "wing")) {
    if (test::area_vector(t).z > 1e-12) upper.push_back(t);
  }
  const auto nodes = test::modal_nodes();
  ASSERT_EQ(nodes.size(), 121u);
  for (const auto& [x, y] : nodes) {
    double d = 1e9;
    for (const auto& t : upper) d = std::min(d, test::planar_distance(x, y, t));
    // The table gives y to the millimetre (0.229 for 9 in = 0.2286 m): 1 mm tolerance.
    EXPECT_LT(d, 1e-3) << "modal node (" << x << ", " << y << ") outside the wing";
  }
}

}  // namespace
}  // namespace mtsflow::geometry
