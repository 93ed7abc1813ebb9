// read_msh on meshes of each cell type built with the Gmsh API: counts, markers, node ordering.
#include <gtest/gtest.h>

#include <gmsh.h>
#include <sys/resource.h>

#include <algorithm>
#include <clocale>
#include <map>
#include <stdexcept>

#include "gmsh_test_support.hpp"
#include "io/gmsh/gmsh_model.hpp"
#include "io/gmsh/gmsh_read.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io {
namespace {

using mesh::CellType;
using test::BuiltMesh;

// Cells per type and faces per marker as Gmsh reported them; every cell positively oriented.
void expect_matches(const mesh::Mesh& m, const BuiltMesh& built) {
  EXPECT_EQ(m.cell_type_counts(), built.counts.cells);
  ASSERT_EQ(m.marker_count(), static_cast<mesh::Index>(built.counts.faces.size()));
  std::map<std::string, mesh::Index> faces;
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
    ++faces[m.marker_name(m.boundary_face_marker(f))];
  }
  EXPECT_EQ(faces, built.counts.faces);
  EXPECT_GT(test::min_cell_volume(m), 0.0);
}

std::size_t count(const mesh::Mesh& m, CellType t) {
  return static_cast<std::size_t>(m.cell_type_counts()[static_cast<std::size_t>(t)]);
}

TEST(GmshImport, TetBoxCountsMarkersAndVolume) {
  const BuiltMesh built = test::build_tet_box("tet_box.msh");
  const mesh::Mesh m = read_msh(built.file);
  expect_matches(m, built);
  EXPECT_GT(count(m, CellType::tet), 0u);
  EXPECT_EQ(m.cell_count(), static_cast<mesh::Index>(count(m, CellType::tet)));
  EXPECT_GE(m.find_marker("walls"), 0);
  EXPECT_GE(m.find_marker("marker_7"), 0);  // the unnamed group
  EXPECT_NEAR(test::total_volume(m), 1.0, 1e-12);
}

TEST(GmshImport, PointsAreExactlyTheCellNodes) {
  const mesh::Mesh m = read_msh(test::build_tet_box("tet_box_points.msh").file);
  std::vector<int> used(static_cast<std::size_t>(m.point_count()), 0);
  for (mesh::Index v : m.cell_nodes()) used[static_cast<std::size_t>(v)] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), m.point_count());
}

TEST(GmshImport, Format22GivesTheSameMesh) {
  const mesh::Mesh a = read_msh(test::build_tet_box("box41.msh").file);
  test::BuildOptions v22;
  v22.msh_version = 2.2;
  const BuiltMesh built = test::build_tet_box("box22.msh", v22);
  const mesh::Mesh b = read_msh(built.file);
  expect_matches(b, built);
  EXPECT_EQ(a.point_count(), b.point_count());
  EXPECT_EQ(a.cell_type_counts(), b.cell_type_counts());
  EXPECT_EQ(a.boundary_face_count(), b.boundary_face_count());
  EXPECT_NEAR(test::total_volume(b), 1.0, 1e-12);
}

TEST(GmshImport, TransfiniteBoxGivesHexahedra) {
  const BuiltMesh built = test::build_hex_box("hex_box.msh");
  const mesh::Mesh m = read_msh(built.file);
  expect_matches(m, built);
  EXPECT_EQ(count(m, CellType::hex), 27u);
  EXPECT_EQ(m.cell_count(), 27);
  EXPECT_EQ(m.point_count(), 64);
  EXPECT_EQ(m.boundary_face_count(), 54);
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f)
    EXPECT_EQ(m.boundary_face(f).size(), 4u);
  EXPECT_NEAR(test::total_volume(m), 1.0, 1e-12);
}

TEST(GmshImport, ExtrudedLayerGivesPrisms) {
  const BuiltMesh built = test::build_prism_layer("prisms.msh");
  const mesh::Mesh m = read_msh(built.file);
  expect_matches(m, built);
  EXPECT_GT(count(m, CellType::prism), 0u);
  EXPECT_EQ(m.cell_count(), static_cast<mesh::Index>(count(m, CellType::prism)));
  // Two layers of prisms on the bottom triangles.
  EXPECT_EQ(count(m, CellType::prism),
            2u * static_cast<std::size_t>(built.counts.faces.at("bottom")));
  EXPECT_NEAR(test::total_volume(m), 0.5, 1e-12);
}

TEST(GmshImport, MixedMeshHasAllFourCellTypes) {
  const BuiltMesh built = test::build_mixed("mixed.msh");
  const mesh::Mesh m = read_msh(built.file);
  expect_matches(m, built);
  for (CellType t : {CellType::tet, CellType::pyramid, CellType::prism, CellType::hex}) {
    EXPECT_GT(count(m, t), 0u) << mesh::topology(t).name;
  }
  EXPECT_EQ(count(m, CellType::hex), 8u);
  EXPECT_NEAR(test::total_volume(m), 2.25, 1e-12);
}

TEST(GmshImport, BinaryMshRoundTripsExactly) {
  const auto file = test::scratch("binary.msh");
  mesh::Mesh written;
  {
    GmshSession session;
    gmsh::model::occ::addSphere(0.1, 0.2, 0.3, 1.0);
    gmsh::model::occ::synchronize();
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {1}), "sphere");
    gmsh::model::addPhysicalGroup(3, {1});
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.4);
    gmsh::model::mesh::generate(3);
    written = mesh_from_gmsh_model(session, "sphere");
    write_msh(session, file, MshEncoding::binary);
  }
  const mesh::Mesh read = read_msh(file);
  ASSERT_EQ(read.point_count(), written.point_count());
  for (mesh::Index p = 0; p < read.point_count(); ++p) ASSERT_EQ(read.point(p), written.point(p));
  EXPECT_TRUE(std::ranges::equal(read.cell_nodes(), written.cell_nodes()));
  EXPECT_EQ(read.boundary_face_count(), written.boundary_face_count());
  EXPECT_EQ(read.marker_name(0), "sphere");
}

TEST(GmshSession, RestoresLocaleAndStackLimit) {
  const std::string locale = std::setlocale(LC_ALL, nullptr);
  rlimit before{}, after{};
  ASSERT_EQ(getrlimit(RLIMIT_STACK, &before), 0);
  { GmshSession session; }
  ASSERT_EQ(getrlimit(RLIMIT_STACK, &after), 0);
  EXPECT_EQ(std::setlocale(LC_ALL, nullptr), locale);
  EXPECT_EQ(after.rlim_cur, before.rlim_cur);
}

TEST(GmshSession, IsNotReentrant) {
  GmshSession outer;
  EXPECT_THROW(GmshSession inner, std::logic_error);
}

}  // namespace
}  // namespace mtsflow::io
