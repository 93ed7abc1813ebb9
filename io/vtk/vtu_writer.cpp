#include "io/vtk/vtu_writer.hpp"

#include <array>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "io/vtk/vtk_xml.hpp"

namespace mtsflow::io {
namespace {

struct VtkCell {
  unsigned char type;
  std::array<int, mesh::max_cell_vertices> order;  ///< VTK node k is Gmsh node order[k]
};

constexpr VtkCell vtk_cell(mesh::CellType t) {
  switch (t) {
    case mesh::CellType::tet:
      return {VTK_TETRA, {0, 1, 2, 3}};
    case mesh::CellType::pyramid:
      return {VTK_PYRAMID, {0, 1, 2, 3, 4}};
    case mesh::CellType::prism:
      // Gmsh: (0,1,2) has its right-hand normal towards (3,4,5); VTK wants it pointing away.
      return {VTK_WEDGE, {0, 2, 1, 3, 5, 4}};
    case mesh::CellType::hex:
      return {VTK_HEXAHEDRON, {0, 1, 2, 3, 4, 5, 6, 7}};
  }
  return {VTK_EMPTY_CELL, {}};
}

vtkSmartPointer<vtkPoints> make_points(const mesh::Mesh& mesh) {
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(mesh.point_count());
  double* out = xyz->GetPointer(0);
  for (const Vec3& p : mesh.points()) {
    *out++ = p.x;
    *out++ = p.y;
    *out++ = p.z;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  return points;
}

void set_cells(const mesh::Mesh& mesh, vtkUnstructuredGrid& grid) {
  const auto offsets_in = mesh.cell_offsets();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(offsets_in.size()));
  for (std::size_t i = 0; i < offsets_in.size(); ++i)
    offsets->SetValue(static_cast<vtkIdType>(i), offsets_in[i]);

  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(mesh.cell_nodes().size()));
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfTuples(mesh.cell_count());
  vtkIdType* out = connectivity->GetPointer(0);
  for (mesh::Index c = 0; c < mesh.cell_count(); ++c) {
    const VtkCell vc = vtk_cell(mesh.cell_type(c));
    const auto nodes = mesh.cell(c);
    types->SetValue(c, vc.type);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const mesh::Index v = nodes[vc.order[k]];
      if (v < 0 || v >= mesh.point_count()) {
        throw std::invalid_argument("write_vtu: cell " + std::to_string(c) + " refers to point " +
                                    std::to_string(v) + " of " +
                                    std::to_string(mesh.point_count()));
      }
      *out++ = v;
    }
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid.SetCells(types, cells);
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh,
               std::span<const Field> point_fields, std::span<const Field> cell_fields) {
  detail::validate_fields(point_fields, mesh.point_count(), "write_vtu point fields");
  detail::validate_fields(cell_fields, mesh.cell_count(), "write_vtu cell fields");

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh));
  set_cells(mesh, *grid);
  detail::add_arrays(*grid->GetPointData(), point_fields);
  detail::add_arrays(*grid->GetCellData(), cell_fields);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  detail::write_xml(*writer, *grid, path);
}

}  // namespace mtsflow::io
