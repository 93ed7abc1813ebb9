// Boundary topology: orientation of tagged faces, untagged faces, stray and duplicate faces.
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::mesh {
namespace {

Mesh single_tet() {
  Mesh m;
  m.add_point({0, 0, 0});
  m.add_point({1, 0, 0});
  m.add_point({0, 1, 0});
  m.add_point({0, 0, 1});
  m.add_cell(CellType::tet, std::array<Index, 4>{0, 1, 2, 3});
  return m;
}

TEST(Topology, ReorientsInwardFacesAndTagsTheRest) {
  Mesh m = single_tet();
  m.add_boundary_face("bottom", std::array<Index, 3>{0, 1, 2});  // normal +z: inward
  const BoundaryReport r = prepare_boundary(m, "tet");
  EXPECT_EQ(r.reoriented_faces, 1);
  EXPECT_EQ(r.untagged_faces, 3);
  ASSERT_EQ(m.marker_count(), 2);
  EXPECT_EQ(m.marker_name(1), "untagged");
  const MedianDual d = build_median_dual(m);
  Vec3 bottom;
  for (const Vec3& a : d.boundary[0].area) bottom += a;
  EXPECT_LT(norm(bottom - Vec3{0, 0, -0.5}), 1e-15);
  EXPECT_LT(max_closure_error(m, d), 1e-14);
}

TEST(Topology, StrayBoundaryFaceIsRejectedWithItsMarker) {
  BoxSpec s;
  s.cells = {2, 1, 1};
  s.pattern = BoxPattern::hex;
  Mesh m = make_box_mesh(s);
  // The quad between the two hexes is interior.
  m.add_boundary_face("wall", std::array<Index, 4>{1, 4, 10, 7});
  try {
    prepare_boundary(m, "box.msh");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box.msh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'wall'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an exterior face"), std::string::npos);
  }
}

TEST(Topology, DuplicateBoundaryFaceIsRejected) {
  Mesh m = single_tet();
  m.add_boundary_face("a", std::array<Index, 3>{0, 2, 1});
  m.add_boundary_face("b", std::array<Index, 3>{0, 1, 2});
  EXPECT_THROW(prepare_boundary(m, "tet"), InputError);
}

TEST(Topology, NonManifoldFaceIsRejected) {
  Mesh m = single_tet();
  m.add_point({0.2, 0.2, -1});
  m.add_point({0.3, 0.1, -1});
  m.add_cell(CellType::tet, std::array<Index, 4>{0, 2, 1, 4});
  m.add_cell(CellType::tet, std::array<Index, 4>{0, 2, 1, 5});
  EXPECT_THROW(find_exterior_faces(m), InputError);
}

}  // namespace
}  // namespace mtsflow::mesh
