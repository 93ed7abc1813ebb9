// read_msh on bad input: each error is an InputError naming the file and the reason.
#include <gtest/gtest.h>

#include <gmsh.h>

#include <fstream>
#include <sstream>
#include <string>

#include "gmsh_test_support.hpp"
#include "io/gmsh/gmsh_read.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io {
namespace {

// The InputError message of read_msh(file); fails the test if nothing or something else is thrown.
std::string read_error(const std::filesystem::path& file) {
  try {
    read_msh(file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << file;
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

TEST(GmshImportErrors, MissingFile) {
  const auto file = test::scratch("does_not_exist.msh");
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "no such mesh file");
}

TEST(GmshImportErrors, TruncatedFile) {
  const auto whole = test::build_tet_box("whole.msh").file;
  std::ifstream in(whole, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const auto file = test::scratch("truncated.msh");
  write_text(file, text.str().substr(0, text.str().size() / 2));
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "truncated or corrupt");
}

TEST(GmshImportErrors, NotAMeshFile) {
  const auto file = test::scratch("script.msh");
  write_text(file, "Point(1) = {0, 0, 0};\n");
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "not a Gmsh .msh file");
}

TEST(GmshImportErrors, SecondOrderMesh) {
  test::BuildOptions options;
  options.element_order = 2;
  const auto file = test::build_tet_box("second_order.msh", options).file;
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "10-node tetrahedron (Gmsh type 11)");
  expect_contains(message, "re-mesh with Mesh.ElementOrder = 1");
}

TEST(GmshImportErrors, NoPhysicalSurfaces) {
  test::BuildOptions options;
  options.physical_surfaces = false;
  const auto file = test::build_tet_box("no_surfaces.msh", options).file;
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "missing physical groups");
  expect_contains(message, "Physical Surface");
}

TEST(GmshImportErrors, NoVolumeElements) {
  test::BuildOptions options;
  options.mesh_volume = false;
  const auto file = test::build_tet_box("surface_only.msh", options).file;
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "no 3-D elements");
}

TEST(GmshImportErrors, SurfaceInTwoGroups) {
  const auto file = test::scratch("overlap.msh");
  {
    GmshSession session;
    gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
    gmsh::model::occ::synchronize();
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {1, 2, 3, 4, 5, 6}), "all");
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {6}), "top");
    gmsh::model::addPhysicalGroup(3, {1});
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.5);
    gmsh::model::mesh::generate(3);
    gmsh::write(file.string());
  }
  const std::string message = read_error(file);
  expect_contains(message, file.string());
  expect_contains(message, "is in physical groups 'all' and 'top'");
}

}  // namespace
}  // namespace mtsflow::io
