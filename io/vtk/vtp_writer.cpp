#include "io/vtk/vtp_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/vtk/vtk_xml.hpp"

namespace mtsflow::io {
namespace {

static_assert(sizeof(mesh::Index) == sizeof(vtkTypeInt32), "mesh_vertex is written as Int32");

void check_marker(const mesh::Mesh& mesh, mesh::Index marker) {
  if (marker < 0 || marker >= mesh.marker_count()) {
    throw std::invalid_argument("marker id " + std::to_string(marker) + " out of range (" +
                                std::to_string(mesh.marker_count()) + " markers)");
  }
}

}  // namespace

std::vector<mesh::Index> marker_vertices(const mesh::Mesh& mesh, mesh::Index marker) {
  check_marker(mesh, marker);
  std::vector<mesh::Index> vertices;
  for (mesh::Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != marker) continue;
    const auto face = mesh.boundary_face(f);
    vertices.insert(vertices.end(), face.begin(), face.end());
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

void write_vtp(const std::filesystem::path& path, const mesh::Mesh& mesh, mesh::Index marker,
               std::span<const Field> point_fields_on_marker) {
  const std::vector<mesh::Index> vertices = marker_vertices(mesh, marker);
  const std::string where = "write_vtp marker '" + mesh.marker_name(marker) + "'";
  constexpr std::string_view reserved[] = {"mesh_vertex", "mesh_face"};
  detail::validate_fields(point_fields_on_marker, static_cast<long long>(vertices.size()), where,
                          reserved);

  const auto vertex_count = static_cast<vtkIdType>(vertices.size());
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(vertex_count);
  vtkNew<vtkTypeInt32Array> mesh_vertex;
  mesh_vertex->SetName("mesh_vertex");
  mesh_vertex->SetNumberOfTuples(vertex_count);
  for (vtkIdType i = 0; i < vertex_count; ++i) {
    const mesh::Index v = vertices[static_cast<std::size_t>(i)];
    if (v < 0 || v >= mesh.point_count()) {
      throw std::invalid_argument("write_vtp: a face of marker '" + mesh.marker_name(marker) +
                                  "' refers to point " + std::to_string(v) + " of " +
                                  std::to_string(mesh.point_count()));
    }
    const Vec3& p = mesh.point(v);
    xyz->SetTuple3(i, p.x, p.y, p.z);
    mesh_vertex->SetValue(i, v);
  }

  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkTypeInt32Array> mesh_face;
  mesh_face->SetName("mesh_face");
  offsets->InsertNextValue(0);
  for (mesh::Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != marker) continue;
    for (const mesh::Index v : mesh.boundary_face(f)) {
      const auto at = std::lower_bound(vertices.begin(), vertices.end(), v);
      connectivity->InsertNextValue(at - vertices.begin());
    }
    offsets->InsertNextValue(connectivity->GetNumberOfTuples());
    mesh_face->InsertNextValue(f);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(polys);
  surface->GetPointData()->AddArray(mesh_vertex);
  detail::add_arrays(*surface->GetPointData(), point_fields_on_marker);
  surface->GetCellData()->AddArray(mesh_face);

  vtkNew<vtkXMLPolyDataWriter> writer;
  detail::write_xml(*writer, *surface, path);
}

}  // namespace mtsflow::io
