#pragma once
// Shared helpers of the io/vtk tests: reference cells in Gmsh order, scratch folders, VTK readers.
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "engine/mesh/mesh.hpp"

namespace mtsflow::io::test {

/// Adds the reference element of that type in Gmsh's node order, shifted by `offset`, and returns
/// its cell id. Tet 0..3 = (0,0,0),(1,0,0),(0,1,0),(0,0,1); pyramid base as the hex bottom with
/// apex (0.5,0.5,1); prism (0,0,0),(1,0,0),(0,1,0) and the same at z = 1; unit hex.
inline mesh::Index add_reference_cell(mesh::Mesh& m, mesh::CellType type, Vec3 offset = {}) {
  std::vector<Vec3> corners;
  switch (type) {
    case mesh::CellType::tet:
      corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      break;
    case mesh::CellType::pyramid:
      corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
      break;
    case mesh::CellType::prism:
      corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
      break;
    case mesh::CellType::hex:
      corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
      break;
  }
  std::vector<mesh::Index> ids;
  for (const Vec3& c : corners) ids.push_back(m.add_point(c + offset));
  return m.add_cell(type, ids);
}

/// A fresh, empty scratch folder under MTSFLOW_TEST_TMP named after the running test.
inline std::filesystem::path scratch_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder =
      std::filesystem::path(MTSFLOW_TEST_TMP) / info->test_suite_name() / info->name();
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class Reader>
auto read_xml(const std::filesystem::path& path) {
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0UL) << path;
  return vtkSmartPointer(reader->GetOutput());
}

inline vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::filesystem::path& path) {
  return read_xml<vtkXMLUnstructuredGridReader>(path);
}

inline vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& path) {
  return read_xml<vtkXMLPolyDataReader>(path);
}

}  // namespace mtsflow::io::test
