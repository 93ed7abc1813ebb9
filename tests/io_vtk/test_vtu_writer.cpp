// write_vtu: read back with vtkXMLUnstructuredGridReader and compare bit for bit; cell volumes as
// VTK computes them must be positive for cells given in Gmsh's node order.
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellSizeFilter.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

#include "io/vtk/vtu_writer.hpp"
#include "vtk_test_support.hpp"

namespace mtsflow::io {
namespace {

using mesh::CellType;
using test::bits;

constexpr std::array all_types = {CellType::tet, CellType::pyramid, CellType::prism, CellType::hex};

std::vector<double> vtk_volumes(vtkUnstructuredGrid* grid) {
  vtkNew<vtkCellSizeFilter> sizes;
  sizes->SetInputData(grid);
  sizes->Update();
  vtkDataArray* volume =
      vtkDataSet::SafeDownCast(sizes->GetOutput())->GetCellData()->GetArray("Volume");
  std::vector<double> out;
  for (vtkIdType c = 0; c < volume->GetNumberOfTuples(); ++c) out.push_back(volume->GetTuple1(c));
  return out;
}

TEST(VtkWriterVtu, ReferenceCellsInGmshOrderHavePositiveVtkVolume) {
  const auto folder = test::scratch_folder();
  const std::array<double, 4> expected = {1.0 / 6.0, 1.0 / 3.0, 0.5, 1.0};
  for (std::size_t t = 0; t < all_types.size(); ++t) {
    mesh::Mesh m;
    test::add_reference_cell(m, all_types[t]);
    const auto path = folder / (std::string(mesh::topology(all_types[t]).name) + ".vtu");
    write_vtu(path, m, {});
    const auto volumes = vtk_volumes(test::read_vtu(path));
    ASSERT_EQ(volumes.size(), 1u);
    EXPECT_NEAR(volumes[0], expected[t], 1e-14) << mesh::topology(all_types[t]).name;
  }
}

TEST(VtkWriterVtu, VolumeCheckSeesAnInvertedPrism) {
  // The positive-volume check above can fail: a mirrored prism comes out negative.
  mesh::Mesh m;
  const std::array<Vec3, 6> corners = {Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 0, 0},
                                       Vec3{0, 0, 1}, Vec3{0, 1, 1}, Vec3{1, 0, 1}};
  std::vector<mesh::Index> ids;
  for (const Vec3& c : corners) ids.push_back(m.add_point(c));
  m.add_cell(CellType::prism, ids);
  const auto path = test::scratch_folder() / "inverted.vtu";
  write_vtu(path, m, {});
  EXPECT_NEAR(vtk_volumes(test::read_vtu(path))[0], -0.5, 1e-14);
}

TEST(VtkWriterVtu, MixedMeshRoundTripsBitForBit) {
  mesh::Mesh m;
  for (std::size_t t = 0; t < all_types.size(); ++t)
    test::add_reference_cell(m, all_types[t], {2.0 * static_cast<double>(t) + 0.1, -1.0 / 3.0, 0});
  // A hex sharing its bottom face with the top of the first hex shows shared points survive.
  const auto hex0 = m.cell(3);
  std::vector<mesh::Index> top(hex0.begin() + 4, hex0.end());
  for (mesh::Index k = 0; k < 4; ++k) top.push_back(m.add_point(m.point(top[k]) + Vec3{0, 0, 1}));
  m.add_cell(CellType::hex, top);

  std::vector<double> velocity, pressure, rank;
  for (mesh::Index i = 0; i < m.point_count(); ++i) {
    const Vec3& p = m.point(i);
    velocity.insert(velocity.end(), {p.x / 7.0, -p.y, std::sqrt(2.0) * p.z + 1e-310});
    pressure.push_back(i == 0 ? -0.0 : 1e5 / (i + 3.0));
  }
  for (mesh::Index c = 0; c < m.cell_count(); ++c) rank.push_back(std::exp(-c / 3.0));
  const Field point_fields[] = {{"velocity", 3, velocity}, {"pressure", 1, pressure}};
  const Field cell_fields[] = {{"rank", 1, rank}};

  const auto path = test::scratch_folder() / "mixed.vtu";
  write_vtu(path, m, point_fields, cell_fields);
  const auto grid = test::read_vtu(path);

  ASSERT_EQ(grid->GetNumberOfPoints(), m.point_count());
  for (mesh::Index i = 0; i < m.point_count(); ++i) {
    double x[3];
    grid->GetPoint(i, x);
    EXPECT_EQ(bits(x[0]), bits(m.point(i).x));
    EXPECT_EQ(bits(x[1]), bits(m.point(i).y));
    EXPECT_EQ(bits(x[2]), bits(m.point(i).z));
  }
  ASSERT_EQ(grid->GetNumberOfCells(), m.cell_count());
  const std::array<int, 4> vtk_types = {VTK_TETRA, VTK_PYRAMID, VTK_WEDGE, VTK_HEXAHEDRON};
  for (mesh::Index c = 0; c < m.cell_count(); ++c) {
    EXPECT_EQ(grid->GetCellType(c), vtk_types[static_cast<int>(m.cell_type(c))]);
    std::vector<mesh::Index> expected(m.cell(c).begin(), m.cell(c).end());
    if (m.cell_type(c) == CellType::prism) {
      std::swap(expected[1], expected[2]);
      std::swap(expected[4], expected[5]);
    }
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), static_cast<vtkIdType>(expected.size()));
    for (std::size_t k = 0; k < expected.size(); ++k)
      EXPECT_EQ(ids->GetId(static_cast<vtkIdType>(k)), expected[k]) << "cell " << c;
  }
  for (const double v : vtk_volumes(grid)) EXPECT_GT(v, 0.0);

  auto expect_array = [](vtkDataArray* array, const Field& f) {
    ASSERT_NE(array, nullptr) << f.name;
    EXPECT_EQ(array->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(array->GetNumberOfComponents(), f.components);
    ASSERT_EQ(array->GetNumberOfValues(), static_cast<vtkIdType>(f.values.size()));
    for (std::size_t k = 0; k < f.values.size(); ++k)
      EXPECT_EQ(bits(array->GetComponent(static_cast<vtkIdType>(k) / f.components,
                                         static_cast<int>(k % f.components))),
                bits(f.values[k]))
          << f.name << "[" << k << "]";
  };
  EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), 2);
  for (const Field& f : point_fields)
    expect_array(grid->GetPointData()->GetArray(f.name.c_str()), f);
  EXPECT_EQ(grid->GetCellData()->GetNumberOfArrays(), 1);
  for (const Field& f : cell_fields) expect_array(grid->GetCellData()->GetArray(f.name.c_str()), f);
}

TEST(VtkWriterVtu, IsAppendedRawBinaryZlibCompressed) {
  mesh::Mesh m;
  test::add_reference_cell(m, CellType::hex);
  const auto folder = test::scratch_folder();
  write_vtu(folder / "hex.vtu", m, {});
  const std::string text = test::read_text(folder / "hex.vtu");
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(text.find("format=\"binary\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(folder / "hex.vtu.tmp"));
}

TEST(VtkWriterVtu, CreatesMissingFoldersAndOverwrites) {
  mesh::Mesh m;
  test::add_reference_cell(m, CellType::tet);
  const auto path = test::scratch_folder() / "a" / "b" / "tet.vtu";
  write_vtu(path, m, {});
  test::add_reference_cell(m, CellType::hex, {3, 0, 0});
  write_vtu(path, m, {});
  EXPECT_EQ(test::read_vtu(path)->GetNumberOfCells(), 2);
}

TEST(VtkWriterVtu, EmptyMeshWritesAnEmptyGrid) {
  const auto path = test::scratch_folder() / "empty.vtu";
  write_vtu(path, mesh::Mesh{}, {});
  const auto grid = test::read_vtu(path);
  EXPECT_EQ(grid->GetNumberOfPoints(), 0);
  EXPECT_EQ(grid->GetNumberOfCells(), 0);
}

}  // namespace
}  // namespace mtsflow::io
