// The median dual's cell pieces and the cells' Green-Gauss gradients (engine/mesh/cell_pieces.hpp):
// the pieces add up to the edge faces, the gradient is exact for linear fields, and on
// quadrilaterals split into two prisms the element-based flux is the 5-point stencil at aspect
// ratio 1000.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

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

Mesh make(const Case& c, Vec3 max_m = {1.5, 1.2, 1.9}) {
  BoxSpec s;
  s.min_m = {-0.5, 0.0, 1.0};
  s.max_m = max_m;
  s.cells = {5, 4, 3};
  s.pattern = c.pattern;
  s.perturbation = c.perturbation;
  Mesh m = make_box_mesh(s);
  prepare_boundary(m, c.name);
  return m;
}

// sum over a face's pieces of grad_c phi . S_ij,c
double face_flux(const EdgeCellPieces& p, Index e, const std::vector<Vec3>& cell_grad) {
  double sum = 0.0;
  for (auto k = p.edge_first[static_cast<std::size_t>(e)];
       k < p.edge_first[static_cast<std::size_t>(e) + 1]; ++k)
    sum += dot(cell_grad[static_cast<std::size_t>(p.cell[static_cast<std::size_t>(k)])],
               p.area[static_cast<std::size_t>(k)]);
  return sum;
}

class CellPiecesTest : public ::testing::TestWithParam<Case> {};

TEST_P(CellPiecesTest, PiecesAddUpToTheEdgeFaces) {
  const Mesh m = make(GetParam());
  const MedianDual d = build_median_dual(m, true);
  const EdgeCellPieces& p = d.cell_pieces;
  ASSERT_EQ(p.edge_first.size(), static_cast<std::size_t>(d.edges.size()) + 1);
  ASSERT_EQ(p.cell_count(), m.cell_count());
  double largest = 0.0;
  for (const Vec3& s : d.edge_area) largest = std::max(largest, norm(s));
  for (Index e = 0; e < d.edges.size(); ++e) {
    Vec3 sum;
    Index previous = -1;
    for (auto k = p.edge_first[static_cast<std::size_t>(e)];
         k < p.edge_first[static_cast<std::size_t>(e) + 1]; ++k) {
      sum += p.area[static_cast<std::size_t>(k)];
      const Index c = p.cell[static_cast<std::size_t>(k)];
      EXPECT_GT(c, previous) << "pieces of edge " << e << " not in ascending cell order";
      previous = c;
      const auto nodes = m.cell(c);
      EXPECT_TRUE(std::ranges::count(nodes, d.edges.i[static_cast<std::size_t>(e)]) == 1 &&
                  std::ranges::count(nodes, d.edges.j[static_cast<std::size_t>(e)]) == 1)
          << "cell " << c << " does not hold edge " << e;
    }
    EXPECT_LE(norm(sum - d.edge_area[static_cast<std::size_t>(e)]), 1e-13 * largest) << e;
  }
  // Without asking: no pieces.
  EXPECT_TRUE(build_median_dual(m).cell_pieces.empty());
}

// Exact on cells with planar faces: every unperturbed box cell, and perturbed tetrahedra.
TEST(CellPieces, CellGradientIsExactForLinearFields) {
  for (const Case c :
       {Case{BoxPattern::tet, 0.0, "tet"}, Case{BoxPattern::pyramid, 0.0, "pyramid"},
        Case{BoxPattern::prism, 0.0, "prism"}, Case{BoxPattern::hex, 0.0, "hex"},
        Case{BoxPattern::mixed, 0.0, "mixed"}, Case{BoxPattern::tet, 0.2, "tet_perturbed"}}) {
    SCOPED_TRACE(c.name);
    const Mesh m = make(c);
    const EdgeCellPieces p = build_median_dual(m, true).cell_pieces;
    const Vec3 a{2.0, -3.0, 0.5};
    std::vector<double> phi;
    for (const Vec3& x : m.points()) phi.push_back(1.0 + dot(a, x));
    std::vector<Vec3> grad(static_cast<std::size_t>(m.cell_count()));
    cell_gradients(p, phi, grad);
    for (const Vec3& g : grad) ASSERT_LE(norm(g - a), 1e-12 * norm(a));
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, CellPiecesTest,
                         ::testing::Values(Case{BoxPattern::tet, 0.0, "tet"},
                                           Case{BoxPattern::pyramid, 0.0, "pyramid"},
                                           Case{BoxPattern::prism, 0.0, "prism"},
                                           Case{BoxPattern::hex, 0.0, "hex"},
                                           Case{BoxPattern::mixed, 0.0, "mixed"},
                                           Case{BoxPattern::tet, 0.2, "tet_perturbed"},
                                           Case{BoxPattern::prism, 0.2, "prism_perturbed"},
                                           Case{BoxPattern::mixed, 0.2, "mixed_perturbed"}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// Quadrilaterals in x-y split into two triangles and extruded in z, 1000 times longer than high
// (the TMR grids' boundary-layer cells): for a field of x and y alone, the element-based fluxes
// out of an interior vertex add up to the 5-point stencil times its volume, to round-off (the
// linear element's stiffness on right triangles: no coupling across the diagonals).
TEST(CellPieces, SplitQuadrilateralsGiveTheFivePointStencil) {
  const Vec3 top{4.5, 0.0042, 1.9};
  const Mesh m = make({BoxPattern::prism, 0.0, "prism"}, top);
  const double dx = (top.x + 0.5) / 5, dy = top.y / 4;
  const MedianDual d = build_median_dual(m, true);
  const auto field = [](double x, double y) { return std::sin(x) + 1e6 * y * y; };
  std::vector<double> phi;
  for (const Vec3& x : m.points()) phi.push_back(field(x.x, x.y));
  std::vector<Vec3> grad(static_cast<std::size_t>(m.cell_count()));
  cell_gradients(d.cell_pieces, phi, grad);
  std::vector<double> out(static_cast<std::size_t>(m.point_count()), 0.0);
  for (Index e = 0; e < d.edges.size(); ++e) {
    const double f = face_flux(d.cell_pieces, e, grad);
    out[static_cast<std::size_t>(d.edges.i[static_cast<std::size_t>(e)])] += f;
    out[static_cast<std::size_t>(d.edges.j[static_cast<std::size_t>(e)])] -= f;
  }
  std::vector<std::uint8_t> on_boundary(static_cast<std::size_t>(m.point_count()), 0);
  for (const BoundaryMetrics& marker : d.boundary)
    for (Index v : marker.vertices) on_boundary[static_cast<std::size_t>(v)] = 1;
  int interior = 0;
  for (std::size_t v = 0; v < out.size(); ++v) {
    if (on_boundary[v]) continue;
    ++interior;
    const Vec3 x = m.point(static_cast<Index>(v));
    const double p = field(x.x, x.y);
    const double five_point = (field(x.x + dx, x.y) - 2.0 * p + field(x.x - dx, x.y)) / (dx * dx) +
                              (field(x.x, x.y + dy) - 2.0 * p + field(x.x, x.y - dy)) / (dy * dy);
    EXPECT_NEAR(out[v] / d.volume[v], five_point, 1e-9 * 2e6)
        << "vertex " << v << " at " << x.x << ", " << x.y << ", " << x.z;
  }
  EXPECT_GT(interior, 0);
}

}  // namespace
}  // namespace mtsflow::mesh
