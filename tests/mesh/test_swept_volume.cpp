// Swept volumes of the median-dual faces of a deforming mesh: around every dual cell they add up
// to the change of its volume (the discrete geometric conservation law) on every cell type and on
// perturbed mixed meshes under smooth nonlinear deformations; a translation sweeps d . S; a single
// triangle sweeps the frustum it traces; the bits do not depend on the thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/quality.hpp"
#include "engine/mesh/swept_volume.hpp"
#include "engine/mesh/topology.hpp"
#include "engine/motion/deformation.hpp"

namespace mtsflow::mesh {
namespace {

struct Case {
  BoxPattern pattern;
  double perturbation;
  const char* name;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

const Vec3 box_min{-0.5, 0.0, 1.0}, box_max{1.5, 1.2, 1.9};

Mesh make(const Case& c) {
  BoxSpec s;
  s.min_m = box_min;
  s.max_m = box_max;
  s.cells = {5, 4, 6};
  s.pattern = c.pattern;
  s.perturbation = c.perturbation;
  Mesh m = make_box_mesh(s);
  prepare_boundary(m, c.name);
  return m;
}

/// A smooth nonlinear map that moves the boundary too (in and out of the box's planes).
Vec3 warp(const Vec3& x, double t) {
  return x + t * Vec3{0.04 * std::sin(3.0 * x.x + 2.0 * x.y) * std::cos(x.z),
                      0.05 * std::cos(2.0 * x.x - x.z) * std::sin(x.y + 1.0),
                      0.03 * std::sin(x.x * x.y + 2.0 * x.z)};
}

std::vector<Vec3> warped(std::span<const Vec3> x0, double t) {
  std::vector<Vec3> x(x0.size());
  for (std::size_t v = 0; v < x.size(); ++v) x[v] = warp(x0[v], t);
  return x;
}

std::vector<Vec3> deformed(std::span<const Vec3> x0, double t) {
  motion::BoxDeformation d;
  d.min_m = box_min;
  d.max_m = box_max;
  d.amplitude_m = 0.06;
  d.angular_frequency_rad_per_s = 2.0;
  std::vector<Vec3> x(x0.size());
  motion::apply_deformation(d, x0, t, x);
  return x;
}

/// The mesh with its points set to x, its dual and whether a cell is inverted there.
MedianDual dual_at(Mesh& m, std::span<const Vec3> x, bool& inverted) {
  std::copy(x.begin(), x.end(), m.points().begin());
  inverted = !compute_cell_quality(m).inverted.empty();
  return build_median_dual(m);
}

struct Errors {
  double by_volume = 0.0;  ///< max |sum dV - (V1 - V0)| / V0
  double by_swept = 0.0;   ///< max |sum dV - (V1 - V0)| / sum |dV|
  double change = 0.0;     ///< max |V1 - V0| / V0: the deformation is not small
};

Errors gcl_errors(Mesh& m, std::span<const Vec3> x0, std::span<const Vec3> x1) {
  bool inv0 = false, inv1 = false;
  const MedianDual d0 = dual_at(m, x0, inv0);
  const MedianDual d1 = dual_at(m, x1, inv1);
  EXPECT_FALSE(inv0);
  EXPECT_FALSE(inv1);
  const SweptVolumes s = compute_swept_volumes(m, d0, x0, x1);
  const std::vector<double> sum = swept_volume_sum(d0, s);
  std::vector<double> scale(sum.size(), 0.0);
  for (std::size_t e = 0; e < s.edge.size(); ++e) {
    scale[d0.edges.i[e]] += std::abs(s.edge[e]);
    scale[d0.edges.j[e]] += std::abs(s.edge[e]);
  }
  for (std::size_t b = 0; b < s.boundary.size(); ++b)
    for (std::size_t k = 0; k < s.boundary[b].size(); ++k)
      scale[d0.boundary[b].vertices[k]] += std::abs(s.boundary[b][k]);
  Errors err;
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double change = d1.volume[v] - d0.volume[v];
    const double e = std::abs(sum[v] - change);
    err.by_volume = std::max(err.by_volume, e / d0.volume[v]);
    err.by_swept = std::max(err.by_swept, e / scale[v]);
    err.change = std::max(err.change, std::abs(change) / d0.volume[v]);
  }
  return err;
}

class SweptVolumeTest : public ::testing::TestWithParam<Case> {};

TEST_P(SweptVolumeTest, SweptVolumesAddUpToTheVolumeChangeOfEveryDualCell) {
  Mesh m = make(GetParam());
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  // A warp that moves the boundary, from its identity to full strength, and the box deformation
  // (boundary fixed) from near one extreme of its cycle to the other.
  const Errors a = gcl_errors(m, warped(x0, 0.0), warped(x0, 1.0));
  const Errors b = gcl_errors(m, deformed(x0, -0.6), deformed(x0, 0.8));
  std::printf(
      "[ swept    ] %s: warp %.2e (of V) %.2e (of sum |dV|), volume change %.2f; "
      "deformation %.2e %.2e, volume change %.2f\n",
      GetParam().name, a.by_volume, a.by_swept, a.change, b.by_volume, b.by_swept, b.change);
  // Relative to the dual volume; for the warp, which moves every face, also relative to the
  // swept volumes themselves (with the boundary fixed the cells at the corners hardly change, and
  // the round-off of V^(n+1) - V^n, ~1e-16 V, is all there is).
  EXPECT_LT(a.by_volume, 1e-13);
  EXPECT_LT(a.by_swept, 1e-13);
  EXPECT_LT(b.by_volume, 1e-13);
  EXPECT_GT(a.change, 0.05);  // the volumes really change
  EXPECT_GT(b.change, 0.05);
}

TEST_P(SweptVolumeTest, ATranslationSweepsDisplacementDotMidpointArea) {
  Mesh m = make(GetParam());
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  const Vec3 d{0.07, -0.04, 0.05};
  std::vector<Vec3> x1(x0), mid(x0);
  for (std::size_t v = 0; v < x0.size(); ++v) {
    x1[v] += d;
    mid[v] += 0.5 * d;
  }
  bool inverted = false;
  const MedianDual dm = dual_at(m, mid, inverted);
  const SweptVolumes s = compute_swept_volumes(m, dm, x0, x1);
  double worst = 0.0;
  for (std::size_t e = 0; e < s.edge.size(); ++e)
    worst = std::max(
        worst, std::abs(s.edge[e] - dot(d, dm.edge_area[e])) / (norm(d) * norm(dm.edge_area[e])));
  for (std::size_t b = 0; b < s.boundary.size(); ++b)
    for (std::size_t k = 0; k < s.boundary[b].size(); ++k)
      worst = std::max(worst, std::abs(s.boundary[b][k] - dot(d, dm.boundary[b].area[k])) /
                                  (norm(d) * norm(dm.boundary[b].area[k])));
  EXPECT_LT(worst, 1e-13);
}

TEST_P(SweptVolumeTest, ReversingTheStepReversesTheSign) {
  Mesh m = make(GetParam());
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  const std::vector<Vec3> x1 = warped(x0, 1.0);
  const MedianDual d = build_median_dual(m);
  const SweptVolumes f = compute_swept_volumes(m, d, x0, x1);
  const SweptVolumes r = compute_swept_volumes(m, d, x1, x0);
  for (std::size_t e = 0; e < f.edge.size(); ++e)
    EXPECT_NEAR(f.edge[e], -r.edge[e], 1e-15 * std::abs(f.edge[e]) + 1e-18) << e;
}

TEST_P(SweptVolumeTest, SameBitsOnOneAndTwoThreads) {
  Mesh m = make(GetParam());
  const std::vector<Vec3> x0(m.points().begin(), m.points().end());
  const std::vector<Vec3> x1 = warped(x0, 1.0);
  const MedianDual d = build_median_dual(m);
  SweptVolumes one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = compute_swept_volumes(m, d, x0, x1);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = compute_swept_volumes(m, d, x0, x1);
  }
  ASSERT_EQ(one.edge.size(), two.edge.size());
  EXPECT_EQ(0, std::memcmp(one.edge.data(), two.edge.data(), one.edge.size() * sizeof(double)));
  ASSERT_EQ(one.boundary.size(), two.boundary.size());
  for (std::size_t b = 0; b < one.boundary.size(); ++b) {
    ASSERT_EQ(one.boundary[b].size(), two.boundary[b].size());
    EXPECT_EQ(0, std::memcmp(one.boundary[b].data(), two.boundary[b].data(),
                             one.boundary[b].size() * sizeof(double)));
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, SweptVolumeTest,
                         ::testing::Values(Case{BoxPattern::tet, 0.0, "tet"},
                                           Case{BoxPattern::pyramid, 0.0, "pyramid"},
                                           Case{BoxPattern::prism, 0.0, "prism"},
                                           Case{BoxPattern::hex, 0.0, "hex"},
                                           Case{BoxPattern::mixed, 0.0, "mixed"},
                                           Case{BoxPattern::tet, 0.25, "tet_perturbed"},
                                           Case{BoxPattern::pyramid, 0.2, "pyramid_perturbed"},
                                           Case{BoxPattern::prism, 0.25, "prism_perturbed"},
                                           Case{BoxPattern::hex, 0.25, "hex_perturbed"},
                                           Case{BoxPattern::mixed, 0.2, "mixed_perturbed"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(TriangleSweptVolume, AGrowingTriangleSweepsAFrustum) {
  // Areas 1/2 and 2 at heights 0 and h: the frustum h/3 (A0 + A1 + sqrt(A0 A1)) = 7h/6.
  const double h = 0.3;
  const double v = triangle_swept_volume({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                                         {Vec3{0, 0, h}, Vec3{2, 0, h}, Vec3{0, 2, h}});
  EXPECT_NEAR(v, 7.0 * h / 6.0, 1e-15);
  // Moving in its own plane it sweeps nothing; reversed in orientation, the sign flips.
  EXPECT_EQ(triangle_swept_volume({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                                  {Vec3{0.5, 0.2, 0}, Vec3{2, 0, 0}, Vec3{0, 3, 0}}),
            0.0);
  EXPECT_NEAR(triangle_swept_volume({Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 0, 0}},
                                    {Vec3{0, 0, h}, Vec3{0, 2, h}, Vec3{2, 0, h}}),
              -7.0 * h / 6.0, 1e-15);
}

TEST(CellSweptVolume, SingleCellsOfEveryTypeCloseExactly) {
  // One block of each type: the one-cell (or few-cell) meshes, every vertex on the boundary.
  for (BoxPattern p : {BoxPattern::tet, BoxPattern::pyramid, BoxPattern::prism, BoxPattern::hex}) {
    BoxSpec s;
    s.cells = {1, 1, 1};
    s.pattern = p;
    Mesh m = make_box_mesh(s);
    prepare_boundary(m, "one");
    const std::vector<Vec3> x0(m.points().begin(), m.points().end());
    const Errors e = gcl_errors(m, warped(x0, 0.0), warped(x0, 1.0));
    EXPECT_LT(e.by_volume, 1e-13) << static_cast<int>(p);
    EXPECT_LT(e.by_swept, 1e-13) << static_cast<int>(p);
  }
}

}  // namespace
}  // namespace mtsflow::mesh
