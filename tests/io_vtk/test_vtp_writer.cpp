// write_vtp and marker_vertices: one marker's faces, compactly renumbered, read back with
// vtkXMLPolyDataReader.
#include <vector>

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "io/vtk/vtp_writer.hpp"
#include "vtk_test_support.hpp"

namespace mtsflow::io {
namespace {

using test::bits;

/// Two hexes side by side (x in [0,2]) with points numbered so that marker vertex ids are not a
/// contiguous range: "floor" is the z = 0 face as two quads, "end" the x = 2 face as two
/// triangles, "unused" has no faces.
mesh::Mesh two_hex_box() {
  mesh::Mesh m;
  // Points: for z in {0,1}, y in {0,1}, x in {0,1,2}; z outermost.
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) m.add_point({x * 1.0, y * 1.0 + 0.25, z / 3.0});
  auto id = [](int x, int y, int z) { return static_cast<mesh::Index>(x + 3 * y + 6 * z); };
  for (int x = 0; x < 2; ++x) {
    const mesh::Index hex[] = {id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0),
                               id(x, 0, 1), id(x + 1, 0, 1), id(x + 1, 1, 1), id(x, 1, 1)};
    m.add_cell(mesh::CellType::hex, hex);
  }
  m.add_marker("unused");
  for (int x = 0; x < 2; ++x) {
    const mesh::Index quad[] = {id(x, 0, 0), id(x, 1, 0), id(x + 1, 1, 0), id(x + 1, 0, 0)};
    m.add_boundary_face("floor", quad);
  }
  const mesh::Index tri0[] = {id(2, 0, 0), id(2, 1, 0), id(2, 1, 1)};
  const mesh::Index tri1[] = {id(2, 0, 0), id(2, 1, 1), id(2, 0, 1)};
  m.add_boundary_face("end", tri0);
  m.add_boundary_face("end", tri1);
  return m;
}

TEST(VtkWriterVtp, MarkerVerticesAreSortedAndUnique) {
  const mesh::Mesh m = two_hex_box();
  EXPECT_EQ(marker_vertices(m, m.find_marker("floor")),
            (std::vector<mesh::Index>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(marker_vertices(m, m.find_marker("end")), (std::vector<mesh::Index>{2, 5, 8, 11}));
  EXPECT_TRUE(marker_vertices(m, m.find_marker("unused")).empty());
  EXPECT_THROW(marker_vertices(m, m.marker_count()), std::invalid_argument);
  EXPECT_THROW(marker_vertices(m, -1), std::invalid_argument);
}

void expect_marker_surface(const mesh::Mesh& m, const char* marker_name) {
  const mesh::Index marker = m.find_marker(marker_name);
  const std::vector<mesh::Index> vertices = marker_vertices(m, marker);
  std::vector<double> displacement, cp;
  for (const mesh::Index v : vertices) {
    displacement.insert(displacement.end(), {v * 0.1, -v / 3.0, 1e-300 * v});
    cp.push_back(1.0 / (v + 1.0));
  }
  const Field fields[] = {{"displacement", 3, displacement}, {"cp", 1, cp}};
  const auto path = test::scratch_folder() / (std::string(marker_name) + ".vtp");
  write_vtp(path, m, marker, fields);
  const auto surface = test::read_vtp(path);

  ASSERT_EQ(surface->GetNumberOfPoints(), static_cast<vtkIdType>(vertices.size()));
  vtkDataArray* mesh_vertex = surface->GetPointData()->GetArray("mesh_vertex");
  ASSERT_NE(mesh_vertex, nullptr);
  EXPECT_EQ(mesh_vertex->GetDataType(), VTK_TYPE_INT32);
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
    const mesh::Index v = vertices[static_cast<std::size_t>(i)];
    EXPECT_EQ(mesh_vertex->GetTuple1(i), v);
    double x[3];
    surface->GetPoint(i, x);
    EXPECT_EQ(bits(x[0]), bits(m.point(v).x));
    EXPECT_EQ(bits(x[1]), bits(m.point(v).y));
    EXPECT_EQ(bits(x[2]), bits(m.point(v).z));
    vtkDataArray* d = surface->GetPointData()->GetArray("displacement");
    ASSERT_NE(d, nullptr);
    ASSERT_EQ(d->GetNumberOfComponents(), 3);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(bits(d->GetComponent(i, k)),
                bits(displacement[3 * static_cast<std::size_t>(i) + k]));
    EXPECT_EQ(bits(surface->GetPointData()->GetArray("cp")->GetTuple1(i)),
              bits(cp[static_cast<std::size_t>(i)]));
  }

  std::vector<mesh::Index> faces;
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f)
    if (m.boundary_face_marker(f) == marker) faces.push_back(f);
  ASSERT_EQ(surface->GetNumberOfPolys(), static_cast<vtkIdType>(faces.size()));
  ASSERT_EQ(surface->GetNumberOfCells(), static_cast<vtkIdType>(faces.size()));
  vtkDataArray* mesh_face = surface->GetCellData()->GetArray("mesh_face");
  ASSERT_NE(mesh_face, nullptr);
  for (std::size_t j = 0; j < faces.size(); ++j) {
    const auto cell = static_cast<vtkIdType>(j);
    EXPECT_EQ(mesh_face->GetTuple1(cell), faces[j]);
    const auto face = m.boundary_face(faces[j]);
    EXPECT_EQ(surface->GetCellType(cell), face.size() == 3 ? VTK_TRIANGLE : VTK_QUAD);
    vtkNew<vtkIdList> ids;
    surface->GetCellPoints(cell, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), static_cast<vtkIdType>(face.size()));
    for (std::size_t k = 0; k < face.size(); ++k)
      EXPECT_EQ(mesh_vertex->GetTuple1(ids->GetId(static_cast<vtkIdType>(k))), face[k]);
  }
}

TEST(VtkWriterVtp, QuadMarkerRoundTrips) {
  expect_marker_surface(two_hex_box(), "floor");
}

TEST(VtkWriterVtp, TriangleMarkerRoundTripsWithCompactNumbering) {
  expect_marker_surface(two_hex_box(), "end");
}

TEST(VtkWriterVtp, MarkerWithoutFacesWritesAnEmptySurface) {
  const mesh::Mesh m = two_hex_box();
  const auto path = test::scratch_folder() / "unused.vtp";
  write_vtp(path, m, m.find_marker("unused"), {});
  const auto surface = test::read_vtp(path);
  EXPECT_EQ(surface->GetNumberOfPoints(), 0);
  EXPECT_EQ(surface->GetNumberOfCells(), 0);
}

}  // namespace
}  // namespace mtsflow::io
