// Element quality measures and the inverted-element check.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/quality.hpp"

namespace mtsflow::mesh {
namespace {

TEST(Quality, RegularTetrahedronHasZeroSkewness) {
  Mesh m;
  m.add_point({1, 1, 1});
  m.add_point({1, -1, -1});
  m.add_point({-1, 1, -1});
  m.add_point({-1, -1, 1});
  m.add_cell(CellType::tet, std::array<Index, 4>{0, 2, 1, 3});  // right-handed order
  const CellQuality q = compute_cell_quality(m);
  EXPECT_NEAR(q.skewness[0], 0.0, 1e-12);
  EXPECT_NEAR(q.aspect_ratio[0], 1.0, 1e-12);
  EXPECT_NEAR(q.volume[0], 8.0 / 3.0, 1e-12);
}

TEST(Quality, UnitCubeAndKuhnTets) {
  BoxSpec s;
  s.cells = {1, 1, 1};
  s.pattern = BoxPattern::hex;
  const QualityReport hex =
      summarize_quality(make_box_mesh(s), compute_cell_quality(make_box_mesh(s)));
  EXPECT_NEAR(hex.max_skewness, 0.0, 1e-12);
  EXPECT_NEAR(hex.max_aspect_ratio, 1.0, 1e-12);
  s.pattern = BoxPattern::tet;
  const Mesh tets = make_box_mesh(s);
  const QualityReport t = summarize_quality(tets, compute_cell_quality(tets));
  // Kuhn tetrahedra: edges 1, sqrt 2, sqrt 3; the face (1, sqrt 2, sqrt 3) has its smallest
  // angle asin(1 / sqrt 3) = 35.26 deg -> skewness 1 - 35.26 / 60.
  EXPECT_NEAR(t.max_aspect_ratio, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(t.max_skewness, 1.0 - std::asin(1.0 / std::sqrt(3.0)) / (std::acos(-1.0) / 3), 1e-12);
  EXPECT_NEAR(t.min_volume, 1.0 / 6.0, 1e-15);
}

TEST(Quality, InvertedElementsAreRejectedWithTheirIds) {
  BoxSpec s;
  s.cells = {3, 1, 1};
  s.pattern = BoxPattern::hex;
  Mesh m = make_box_mesh(s);
  // Push the vertices of x = 1 beyond x = 2: cell 1 turns inside out.
  for (Index v = 0; v < m.point_count(); ++v)
    if (std::abs(m.point(v).x - 1.0 / 3.0) < 1e-12) m.point(v).x = 0.9;
  const QualityReport r = summarize_quality(m, compute_cell_quality(m));
  ASSERT_FALSE(r.inverted.empty());
  EXPECT_EQ(r.inverted.front(), 1);
  try {
    require_no_inverted(r, "wing.msh");
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("wing.msh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("inverted"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace mtsflow::mesh
