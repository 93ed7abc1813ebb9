// Our meshes written as .msh through the Gmsh API read back to the same mesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/topology.hpp"
#include "io/gmsh/gmsh_read.hpp"
#include "io/gmsh/gmsh_write.hpp"

namespace mtsflow::io {
namespace {

mesh::Mesh mixed_box() {
  mesh::BoxSpec s;
  s.cells = {6, 3, 2};
  s.pattern = mesh::BoxPattern::mixed;
  s.perturbation = 0.15;
  mesh::Mesh m = mesh::make_box_mesh(s);
  mesh::prepare_boundary(m, "box");
  return m;
}

std::vector<std::vector<mesh::Index>> faces_of(const mesh::Mesh& mesh, mesh::Index marker) {
  std::vector<std::vector<mesh::Index>> faces;
  for (mesh::Index f = 0; f < mesh.boundary_face_count(); ++f)
    if (mesh.boundary_face_marker(f) == marker)
      faces.emplace_back(mesh.boundary_face(f).begin(), mesh.boundary_face(f).end());
  return faces;
}

void expect_same(const mesh::Mesh& a, const mesh::Mesh& b, bool exact) {
  ASSERT_EQ(a.point_count(), b.point_count());
  ASSERT_EQ(a.cell_count(), b.cell_count());
  ASSERT_EQ(a.marker_count(), b.marker_count());
  ASSERT_EQ(a.boundary_face_count(), b.boundary_face_count());
  for (mesh::Index v = 0; v < a.point_count(); ++v) {
    if (exact) {
      ASSERT_EQ(a.point(v), b.point(v));
    } else {
      ASSERT_LT(norm(a.point(v) - b.point(v)), 1e-15);
    }
  }
  for (mesh::Index c = 0; c < a.cell_count(); ++c) {
    ASSERT_EQ(a.cell_type(c), b.cell_type(c));
    ASSERT_TRUE(std::equal(a.cell(c).begin(), a.cell(c).end(), b.cell(c).begin()));
  }
  for (mesh::Index m = 0; m < a.marker_count(); ++m) EXPECT_EQ(a.marker_name(m), b.marker_name(m));
  // Faces come back grouped by marker, each marker's faces in their original order.
  for (mesh::Index m = 0; m < a.marker_count(); ++m)
    EXPECT_EQ(faces_of(a, m), faces_of(b, m)) << a.marker_name(m);
}

TEST(GmshWrite, MixedMeshRoundTripsBitForBitInBinary) {
  const mesh::Mesh m = mixed_box();
  const auto file = std::filesystem::path(MTSFLOW_TEST_TMP) / "write" / "mixed.msh";
  std::filesystem::create_directories(file.parent_path());
  write_mesh_msh(file, m, MshEncoding::binary);
  expect_same(m, read_msh(file), true);
}

TEST(GmshWrite, AsciiRoundTripsToSixteenDigits) {
  const mesh::Mesh m = mixed_box();
  const auto file = std::filesystem::path(MTSFLOW_TEST_TMP) / "write" / "mixed_ascii.msh";
  std::filesystem::create_directories(file.parent_path());
  write_mesh_msh(file, m);
  expect_same(m, read_msh(file), false);
}

TEST(GmshWrite, UnwritableFileIsARunErrorNamingIt) {
  const auto blocker = std::filesystem::path(MTSFLOW_TEST_TMP) / "write" / "blocker";
  std::filesystem::create_directories(blocker.parent_path());
  { std::ofstream(blocker) << "x"; }
  try {
    write_mesh_msh(blocker / "m.msh", mixed_box());
    FAIL();
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("blocker"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mtsflow::io
