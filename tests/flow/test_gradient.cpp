// Gradients on the median dual: linear exactness (least squares everywhere on every element
// type, Green-Gauss at interior all-tetrahedron vertices), the Green-Gauss closure identity,
// uniform fields, observed order on three refined tetrahedral boxes, the same bits on one and two
// threads, and the set-up errors.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <utility>

#include "dual_test_util.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/gradient.hpp"

namespace mtsflow::flow {
namespace {

using mesh::Index;
using test::Grid;
using test::MeshCase;

struct Variant {
  GradientKind kind;
  LsqWeighting weighting;
  const char* name;
};
constexpr std::array<Variant, 3> variants = {
    {{GradientKind::green_gauss, LsqWeighting::inverse_distance_squared, "green_gauss"},
     {GradientKind::least_squares, LsqWeighting::inverse_distance_squared, "wlsq"},
     {GradientKind::least_squares, LsqWeighting::unweighted, "lsq"}}};

std::vector<Gradient5> gradients(const Grid& g, const Variant& v, std::span<const State5> w) {
  const GradientOperator op(g.graph, g.dual, g.points(), v.kind, v.weighting);
  std::vector<Gradient5> grad(w.size());
  op.compute(w, grad);
  return grad;
}

class GradientOnMesh : public ::testing::TestWithParam<MeshCase> {
 protected:
  void SetUp() override { test::build_grid(grid, test::box_spec(GetParam()), GetParam().name); }
  Grid grid;
};

TEST_P(GradientOnMesh, LeastSquaresIsExactForLinearFieldsAtEveryVertex) {
  const test::LinearField f;
  const auto w = test::sample(grid, f);
  for (const Variant& v : {variants[1], variants[2]}) {
    const auto grad = gradients(grid, v, w);
    double worst = 0.0;
    for (const Gradient5& g : grad) worst = std::max(worst, test::relative_error(g, f.slope));
    EXPECT_LT(worst, 1e-12) << v.name;
  }
}

TEST_P(GradientOnMesh, GreenGaussIsExactForLinearFieldsAtInteriorAllTetVertices) {
  const test::LinearField f;
  const auto grad = gradients(grid, variants[0], test::sample(grid, f));
  double interior_tet = 0.0, interior_other = 0.0;
  std::array<double, 4> boundary{};  // by the number of markers at the vertex: face, edge, corner
  Index count = 0;
  for (Index i = 0; i < grid.size(); ++i) {
    const double e = test::relative_error(grad[static_cast<std::size_t>(i)], f.slope);
    if (grid.interior_tet(i)) {
      interior_tet = std::max(interior_tet, e);
      ++count;
    } else if (const int m = grid.on_boundary[static_cast<std::size_t>(i)]; m > 0) {
      boundary[static_cast<std::size_t>(m)] = std::max(boundary[static_cast<std::size_t>(m)], e);
    } else {
      interior_other = std::max(interior_other, e);
    }
  }
  EXPECT_LT(interior_tet, 1e-12);
  if (GetParam().pattern == mesh::BoxPattern::tet) {
    EXPECT_GT(count, 0);
  }
  std::cout << "[ measured ] Green-Gauss linear field, " << GetParam().name
            << ": max relative error interior all-tet " << interior_tet << " (" << count
            << " vertices), other interior " << interior_other << ", boundary face " << boundary[1]
            << ", edge " << boundary[2] << ", corner " << boundary[3] << "\n";
}

// The evaluated difference form equals the textbook form with the closure w_b = w_i.
TEST_P(GradientOnMesh, GreenGaussEqualsTheFormWithTheBoundaryClosure) {
  const auto w = test::sample(grid, test::SmoothField{});
  const auto grad = gradients(grid, variants[0], w);
  std::vector<Gradient5> sum(w.size());
  for (Index e = 0; e < grid.dual.edges.size(); ++e) {
    const auto i = static_cast<std::size_t>(grid.dual.edges.i[e]);
    const auto j = static_cast<std::size_t>(grid.dual.edges.j[e]);
    const Vec3& s = grid.dual.edge_area[static_cast<std::size_t>(e)];
    for (std::size_t v = 0; v < 5; ++v) {
      sum[i][v] += (0.5 * (w[i][v] + w[j][v])) * s;
      sum[j][v] -= (0.5 * (w[i][v] + w[j][v])) * s;
    }
  }
  for (const mesh::BoundaryMetrics& b : grid.dual.boundary)
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      const auto i = static_cast<std::size_t>(b.vertices[k]);
      for (std::size_t v = 0; v < 5; ++v) sum[i][v] += w[i][v] * b.area[k];
    }
  double worst = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t v = 0; v < 5; ++v)
      worst = std::max(worst, norm((1.0 / grid.dual.volume[i]) * sum[i][v] - grad[i][v]));
  EXPECT_LT(worst, 1e-11);  // the field and its gradients are O(1)
}

TEST_P(GradientOnMesh, UniformFieldHasExactlyZeroGradient) {
  const std::vector<State5> w(static_cast<std::size_t>(grid.size()),
                              State5{1.225, 250.0, -3.0, 0.1, 101325.0});
  for (const Variant& v : variants)
    for (const Gradient5& g : gradients(grid, v, w))
      for (const Vec3& c : g) EXPECT_EQ(c, Vec3{}) << v.name;
}

INSTANTIATE_TEST_SUITE_P(Meshes, GradientOnMesh, ::testing::ValuesIn(test::mesh_cases),
                         [](const auto& p) { return std::string(p.param.name); });

/// Gradient errors max_v |grad_v - exact_v| of a smooth field on a unit tetrahedral box.
struct Errors {
  double interior_max = 0.0, interior_rms = 0.0, boundary_max = 0.0;
};
Errors smooth_field_errors(int cells, double perturbation, const Variant& v) {
  mesh::BoxSpec s;
  s.cells = {cells, cells, cells};
  s.perturbation = perturbation;
  Grid g;
  test::build_grid(g, s, "unit_tet_box");
  const test::SmoothField f;
  const auto grad = gradients(g, v, test::sample(g, f));
  Errors e;
  double interior = 0.0;
  for (Index i = 0; i < g.size(); ++i) {
    const Gradient5 exact = f.gradient(g.mesh.point(i));
    double err = 0.0;
    for (std::size_t k = 0; k < 5; ++k)
      err = std::max(err, norm(grad[static_cast<std::size_t>(i)][k] - exact[k]));
    if (g.on_boundary[static_cast<std::size_t>(i)]) {
      e.boundary_max = std::max(e.boundary_max, err);
    } else {
      e.interior_max = std::max(e.interior_max, err);
      e.interior_rms += err * err;
      ++interior;
    }
  }
  e.interior_rms = std::sqrt(e.interior_rms / interior);
  return e;
}

/// Errors on 8^3, 16^3, 32^3 blocks and the observed orders log2(e_h / e_h/2) of each quantity.
struct Study {
  std::array<Errors, 3> e;
  std::array<double, 2> order(double Errors::*q) const {
    return {std::log2(e[0].*q / e[1].*q), std::log2(e[1].*q / e[2].*q)};
  }
};
Study convergence_study(double perturbation, const Variant& v) {
  Study s{{smooth_field_errors(8, perturbation, v), smooth_field_errors(16, perturbation, v),
           smooth_field_errors(32, perturbation, v)}};
  std::cout << "[ measured ] " << v.name << ", perturbation " << perturbation;
  for (const auto& [label, q] : {std::pair{"interior max", &Errors::interior_max},
                                 std::pair{"interior rms", &Errors::interior_rms},
                                 std::pair{"boundary max", &Errors::boundary_max}}) {
    const auto p = s.order(q);
    std::cout << "; " << label << " " << s.e[0].*q << " " << s.e[1].*q << " " << s.e[2].*q
              << " (orders " << p[0] << ", " << p[1] << ")";
  }
  std::cout << "\n";
  return s;
}

// Structured Kuhn boxes: every interior stencil is centrally symmetric, so all three gradients
// are second order in the interior; least squares is first order at the boundary.
TEST(GradientConvergence, SecondOrderInTheInteriorOfStructuredTetBoxes) {
  for (const Variant& v : variants) {
    const Study s = convergence_study(0.0, v);
    for (double p : s.order(&Errors::interior_max)) EXPECT_GE(p, 1.8) << v.name;
    if (v.kind == GradientKind::least_squares) {
      for (double p : s.order(&Errors::boundary_max)) EXPECT_GE(p, 0.9) << v.name;
    }
  }
}

// Randomly perturbed boxes (20% of the block size, the same at every level): first order. The
// maximum over the vertices is noisy (a finer mesh samples worse stencils), the rms is not.
TEST(GradientConvergence, FirstOrderOnPerturbedTetBoxes) {
  for (const Variant& v : variants) {
    const Study s = convergence_study(0.2, v);
    for (double p : s.order(&Errors::interior_rms)) EXPECT_GE(p, 0.9) << v.name;
    const double overall = 0.5 * std::log2(s.e[0].interior_max / s.e[2].interior_max);
    EXPECT_GE(overall, 0.7) << v.name;
  }
}

TEST(GradientThreads, SameBitsOnOneAndTwoThreads) {
  Grid g;
  test::build_grid(g, test::box_spec({mesh::BoxPattern::mixed, 0.2, "mixed"}, {14, 14, 14}),
                   "mixed");
  ASSERT_GT(g.size(), 4 * 1024);  // several tasks
  const auto w = test::sample(g, test::SmoothField{});
  for (const Variant& v : variants) {
    std::vector<Gradient5> one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = gradients(g, v, w);
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = gradients(g, v, w);
    }
    EXPECT_EQ(0, std::memcmp(one.data(), two.data(), one.size() * sizeof(Gradient5))) << v.name;
  }
}

TEST(GradientGeometry, UpdateGeometryFollowsAMovedMesh) {
  Grid g;
  test::build_grid(g, test::box_spec({mesh::BoxPattern::prism, 0.2, "prism"}), "prism");
  const GradientOperator op(g.graph, g.dual, g.points(), GradientKind::least_squares);
  GradientOperator moved = op;
  // An affine map of the points: shear, stretch and shift; the dual is rebuilt in place.
  for (Vec3& x : g.mesh.points()) x = {2.0 * x.x + 0.3 * x.y, 0.5 * x.y, x.z + 0.2 * x.x + 1.0};
  g.dual = mesh::build_median_dual(g.mesh);
  moved.update_geometry();
  const test::LinearField f;
  const auto w = test::sample(g, f);
  std::vector<Gradient5> grad(w.size());
  moved.compute(w, grad);
  double worst = 0.0;
  for (const Gradient5& e : grad) worst = std::max(worst, test::relative_error(e, f.slope));
  EXPECT_LT(worst, 1e-12);
}

TEST(GradientErrors, OpenDualNonSpanningStencilAndWrongSizesAreInputErrors) {
  Grid g;
  test::build_grid(g, test::box_spec({mesh::BoxPattern::tet, 0.0, "tet"}), "tet");
  mesh::MedianDual open = g.dual;
  open.boundary.pop_back();
  EXPECT_THROW(GradientOperator(g.graph, open, g.points(), GradientKind::green_gauss), InputError);
  EXPECT_NO_THROW(GradientOperator(g.graph, open, g.points(), GradientKind::least_squares));

  const GradientOperator op(g.graph, g.dual, g.points(), GradientKind::green_gauss);
  std::vector<State5> w(static_cast<std::size_t>(g.size()));
  std::vector<Gradient5> grad(w.size() - 1);
  EXPECT_THROW(op.compute(w, grad), InputError);

  // Three collinear points: the stencil spans a line only.
  mesh::MedianDual line;
  line.edges.i = {0, 1};
  line.edges.j = {1, 2};
  line.edge_area = {{1, 0, 0}, {1, 0, 0}};
  line.volume = {1, 1, 1};
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const mesh::VertexGraph graph = mesh::vertex_graph(line.edges, 3);
  EXPECT_THROW(GradientOperator(graph, line, points, GradientKind::least_squares), InputError);
}

}  // namespace
}  // namespace mtsflow::flow
