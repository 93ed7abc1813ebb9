// Wrong field sizes name the field (std::invalid_argument); I/O failures name the file (RunError).
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtp_writer.hpp"
#include "io/vtk/vtu_writer.hpp"
#include "vtk_test_support.hpp"

namespace mtsflow::io {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

mesh::Mesh one_hex() {
  mesh::Mesh m;
  test::add_reference_cell(m, mesh::CellType::hex);
  const mesh::Index bottom[] = {0, 3, 2, 1};
  m.add_boundary_face("wall", bottom);
  return m;
}

template <class F>
std::string message_of(F&& call) {
  try {
    call();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

/// A regular file, so that any path below it cannot be created.
std::filesystem::path blocking_file() {
  const auto path = test::scratch_folder() / "blocker";
  std::ofstream(path) << "not a folder\n";
  return path;
}

TEST(VtkWriterErrors, WrongFieldSizeNamesTheField) {
  const mesh::Mesh m = one_hex();
  const auto folder = test::scratch_folder();
  const std::vector<double> short_values(7), ok(8 * 3), cell_values(2);
  const Field too_short[] = {{"temperature", 1, short_values}};
  EXPECT_PRED2(contains, message_of([&] { write_vtu(folder / "a.vtu", m, too_short); }),
               "'temperature' has 7 values, expected 8");
  EXPECT_THROW(write_vtu(folder / "a.vtu", m, too_short), std::invalid_argument);
  const Field cells[] = {{"rank", 1, cell_values}};
  EXPECT_THROW(write_vtu(folder / "a.vtu", m, {}, cells), std::invalid_argument);
  const Field twice[] = {{"v", 3, ok}, {"v", 3, ok}};
  EXPECT_PRED2(contains, message_of([&] { write_vtu(folder / "a.vtu", m, twice); }), "twice");
  const Field no_components[] = {{"v", 0, {}}};
  EXPECT_THROW(write_vtu(folder / "a.vtu", m, no_components), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(folder / "a.vtu"));

  const std::vector<double> marker_values(3);
  const Field on_marker[] = {{"cp", 1, marker_values}};
  EXPECT_PRED2(contains, message_of([&] { write_vtp(folder / "w.vtp", m, 0, on_marker); }),
               "marker 'wall': field 'cp' has 3 values, expected 4");
  const std::vector<double> four(4);
  const Field reserved[] = {{"mesh_vertex", 1, four}};
  EXPECT_THROW(write_vtp(folder / "w.vtp", m, 0, reserved), std::invalid_argument);
  EXPECT_THROW(write_vtp(folder / "w.vtp", m, 1, {}), std::invalid_argument);
}

TEST(VtkWriterErrors, UnwritableFolderNamesTheFile) {
  const mesh::Mesh m = one_hex();
  const auto below = blocking_file() / "sub" / "flow.vtu";
  EXPECT_THROW(write_vtu(below, m, {}), RunError);
  EXPECT_PRED2(contains, message_of([&] { write_vtu(below, m, {}); }), below.string());
  const auto surface = below.parent_path() / "wall.vtp";
  EXPECT_PRED2(contains, message_of([&] { write_vtp(surface, m, 0, {}); }), surface.string());
  PvdSeries series(below.parent_path() / "flow.pvd");
  EXPECT_THROW(series.write(), RunError);
  EXPECT_PRED2(contains, message_of([&] { series.write(); }), series.path().string());
}

TEST(VtkWriterErrors, VtkWriterFailureIsARunErrorNamingTheFile) {
  // The temporary file's name is taken by a folder: VTK itself cannot open its output.
  const mesh::Mesh m = one_hex();
  const auto path = test::scratch_folder() / "flow.vtu";
  std::filesystem::create_directories(path.string() + ".tmp");
  EXPECT_THROW(write_vtu(path, m, {}), RunError);
  EXPECT_PRED2(contains, message_of([&] { write_vtu(path, m, {}); }), path.string());
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VtkWriterErrors, TargetThatIsAFolderIsARunError) {
  const mesh::Mesh m = one_hex();
  const auto path = test::scratch_folder() / "taken.vtu";
  std::filesystem::create_directories(path / "inside");
  EXPECT_PRED2(contains, message_of([&] { write_vtu(path, m, {}); }), path.string());
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

}  // namespace
}  // namespace mtsflow::io
