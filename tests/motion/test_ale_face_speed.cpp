// ALE face speeds of rigidly moving grids: around every dual cell the face speeds sum to zero to
// round-off (the geometric conservation law with constant volumes), a translation gives v . S,
// and the area moment of a flat dual face is its centroid cross its area vector. Deforming grids:
// with the face speeds from swept volumes, the face speeds around every dual cell add up to the
// BDF1 / BDF2 volume terms (c0 V^(n+1) + c1 V^n + c2 V^(n-1)) / dt.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/swept_volume.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/ale_face_speed.hpp"
#include "engine/motion/deformation.hpp"

namespace mtsflow::motion {
namespace {

struct Grid {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
};

Grid mixed_grid() {
  Grid g;
  mesh::BoxSpec s;
  s.cells = {5, 4, 3};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.2;
  g.mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(g.mesh, "box");
  g.dual = mesh::build_median_dual(g.mesh);
  return g;
}

TEST(AleFaceSpeed, RigidMotionSatisfiesTheGclAtEveryDualCell) {
  const Grid g = mixed_grid();
  const RigidVelocity m{{3.0, -1.0, 2.0}, {0.7, -1.3, 2.1}, {0.4, 0.6, -0.2}};
  std::vector<double> edge;
  std::vector<std::vector<double>> boundary;
  std::vector<Vec3> velocity;
  rigid_face_speeds(g.dual, g.mesh.points(), m, edge, boundary, velocity);
  const auto n = static_cast<std::size_t>(g.mesh.point_count());
  std::vector<double> sum(n, 0.0), scale(n, 0.0);
  for (std::size_t e = 0; e < edge.size(); ++e) {
    sum[g.dual.edges.i[e]] += edge[e];
    sum[g.dual.edges.j[e]] -= edge[e];
    scale[g.dual.edges.i[e]] += std::abs(edge[e]);
    scale[g.dual.edges.j[e]] += std::abs(edge[e]);
  }
  for (std::size_t b = 0; b < boundary.size(); ++b)
    for (std::size_t k = 0; k < boundary[b].size(); ++k) {
      sum[g.dual.boundary[b].vertices[k]] += boundary[b][k];
      scale[g.dual.boundary[b].vertices[k]] += std::abs(boundary[b][k]);
    }
  double worst = 0.0;
  for (std::size_t v = 0; v < n; ++v) worst = std::max(worst, std::abs(sum[v]) / scale[v]);
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(velocity.size(), n);
  EXPECT_NEAR(velocity[7].x, m.at(g.mesh.point(7)).x, 0.0);
}

TEST(AleFaceSpeed, TranslationIsVelocityDotArea) {
  const Grid g = mixed_grid();
  const RigidVelocity m{{3.0, -1.0, 2.0}, {}, {5.0, 5.0, 5.0}};
  std::vector<double> edge;
  std::vector<std::vector<double>> boundary;
  std::vector<Vec3> velocity;
  rigid_face_speeds(g.dual, g.mesh.points(), m, edge, boundary, velocity);
  for (std::size_t e = 0; e < edge.size(); ++e)
    EXPECT_DOUBLE_EQ(edge[e], dot(m.velocity_m_per_s, g.dual.edge_area[e]));
}

TEST(AleFaceSpeed, MomentOfAFlatDualFaceIsCentroidCrossArea) {
  // On an unperturbed hex box the dual face of an interior edge is the flat square through the
  // edge midpoint, so its moment must be midpoint x S exactly (an independent reference).
  mesh::BoxSpec s;
  s.cells = {4, 4, 4};
  s.pattern = mesh::BoxPattern::hex;
  mesh::Mesh m = mesh::make_box_mesh(s);
  mesh::prepare_boundary(m, "hex");
  const mesh::MedianDual d = mesh::build_median_dual(m);
  int checked = 0;
  for (std::size_t e = 0; e < d.edge_area.size(); ++e) {
    const Vec3 mid = 0.5 * (m.point(d.edges.i[e]) + m.point(d.edges.j[e]));
    const bool interior =
        std::min({mid.x, mid.y, mid.z}) > 0.2 && std::max({mid.x, mid.y, mid.z}) < 0.8;
    if (!interior) continue;
    const Vec3 expected = cross(mid, d.edge_area[e]);
    EXPECT_NEAR(norm(d.edge_moment[e] - expected), 0.0, 1e-15) << e;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

/// Sum of the outward face speeds around every vertex.
std::vector<double> speed_sum(const mesh::MedianDual& d, const std::vector<double>& edge,
                              const std::vector<std::vector<double>>& boundary) {
  std::vector<double> sum(d.volume.size(), 0.0);
  for (std::size_t e = 0; e < edge.size(); ++e) {
    sum[d.edges.i[e]] += edge[e];
    sum[d.edges.j[e]] -= edge[e];
  }
  for (std::size_t b = 0; b < boundary.size(); ++b)
    for (std::size_t k = 0; k < boundary[b].size(); ++k)
      sum[d.boundary[b].vertices[k]] += boundary[b][k];
  return sum;
}

/// Three levels t^(n-1), t^n, t^(n+1) of a perturbed mixed box deformed with the box deformation.
struct DeformingLevels {
  mesh::Mesh mesh;
  std::array<std::vector<Vec3>, 3> x;  ///< n-1, n, n+1
  std::array<mesh::MedianDual, 3> dual;
  double dt = 0.05;
};

DeformingLevels deforming_levels() {
  DeformingLevels g;
  g.mesh = mixed_grid().mesh;
  BoxDeformation d;  // the unit box of mixed_grid
  d.amplitude_m = 0.08;
  d.angular_frequency_rad_per_s = 7.0;
  const std::vector<Vec3> x0(g.mesh.points().begin(), g.mesh.points().end());
  for (int l = 0; l < 3; ++l) {
    g.x[l].resize(x0.size());
    apply_deformation(d, x0, 0.2 + l * g.dt, g.x[l]);
    std::copy(g.x[l].begin(), g.x[l].end(), g.mesh.points().begin());
    g.dual[l] = mesh::build_median_dual(g.mesh);
  }
  return g;
}

TEST(AleFaceSpeed, DeformingGridFaceSpeedsMatchTheBdfVolumeTerms) {
  const DeformingLevels g = deforming_levels();
  const mesh::SweptVolumes previous =
      mesh::compute_swept_volumes(g.mesh, g.dual[0], g.x[0], g.x[1]);
  const mesh::SweptVolumes now = mesh::compute_swept_volumes(g.mesh, g.dual[1], g.x[1], g.x[2]);
  struct Scheme {
    GclScheme scheme;
    const mesh::SweptVolumes* previous;
    std::array<double, 3> c;  // c0, c1, c2 of V^(n+1), V^n, V^(n-1)
  };
  const std::array<Scheme, 3> schemes = {{{GclScheme::bdf1, &previous, {1.0, -1.0, 0.0}},
                                          {GclScheme::bdf2, &previous, {1.5, -2.0, 0.5}},
                                          {GclScheme::bdf2, nullptr, {1.0, -1.0, 0.0}}}};
  for (const Scheme& s : schemes) {
    std::vector<double> edge;
    std::vector<std::vector<double>> boundary;
    std::vector<Vec3> velocity;
    deforming_face_speeds(now, s.previous, g.dt, s.scheme, g.x[1], g.x[2], edge, boundary,
                          velocity);
    const std::vector<double> sum = speed_sum(g.dual[1], edge, boundary);
    double worst = 0.0, rate = 0.0;
    for (std::size_t v = 0; v < sum.size(); ++v) {
      const double expected = (s.c[0] * g.dual[2].volume[v] + s.c[1] * g.dual[1].volume[v] +
                               s.c[2] * g.dual[0].volume[v]) /
                              g.dt;
      worst = std::max(worst, std::abs(sum[v] - expected) * g.dt / g.dual[1].volume[v]);
      rate = std::max(rate, std::abs(expected) * g.dt / g.dual[1].volume[v]);
    }
    EXPECT_LT(worst, 1e-13) << static_cast<int>(s.scheme);
    EXPECT_GT(rate, 0.01);  // the volumes really change
    ASSERT_EQ(velocity.size(), g.x[1].size());
    for (std::size_t v = 0; v < velocity.size(); ++v)
      EXPECT_LT(norm(velocity[v] - (1.0 / g.dt) * (g.x[2][v] - g.x[1][v])), 1e-15) << v;
  }
}

TEST(AleFaceSpeed, DeformingGridBdf2SpeedsCombineBothSteps) {
  const DeformingLevels g = deforming_levels();
  const mesh::SweptVolumes previous =
      mesh::compute_swept_volumes(g.mesh, g.dual[0], g.x[0], g.x[1]);
  const mesh::SweptVolumes now = mesh::compute_swept_volumes(g.mesh, g.dual[1], g.x[1], g.x[2]);
  std::vector<double> e1, e2, e0;
  std::vector<std::vector<double>> b1, b2, b0;
  std::vector<Vec3> v;
  deforming_face_speeds(now, &previous, g.dt, GclScheme::bdf1, g.x[1], g.x[2], e1, b1, v);
  deforming_face_speeds(now, &previous, g.dt, GclScheme::bdf2, g.x[1], g.x[2], e2, b2, v);
  deforming_face_speeds(now, nullptr, g.dt, GclScheme::bdf2, g.x[1], g.x[2], e0, b0, v);
  for (std::size_t e = 0; e < e1.size(); ++e) {
    EXPECT_DOUBLE_EQ(e1[e], now.edge[e] / g.dt);
    EXPECT_NEAR(e2[e], (1.5 * now.edge[e] - 0.5 * previous.edge[e]) / g.dt,
                1e-15 * (std::abs(now.edge[e]) + std::abs(previous.edge[e])) / g.dt);
  }
  // BDF2's first step is BDF1: the same bits.
  EXPECT_EQ(0, std::memcmp(e0.data(), e1.data(), e1.size() * sizeof(double)));
  EXPECT_THROW(
      deforming_face_speeds(now, &previous, 0.0, GclScheme::bdf2, g.x[1], g.x[2], e2, b2, v),
      std::invalid_argument);
}

}  // namespace
}  // namespace mtsflow::motion
