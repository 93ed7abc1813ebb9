// The TMR zero-pressure-gradient flat plate as a quasi-2-D prism grid (docs/grids-quasi-2d.md).
#include <sstream>
#include <string>
#include <vector>

#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_generate_detail.hpp"
#include "io/gmsh/gmsh_grading.hpp"
#include "io/gmsh/gmsh_quasi_2d.hpp"

namespace mtsflow::io {
namespace {

constexpr const char* generator = "gmsh_flat_plate";

void require_cells(const char* parameter, int value) {
  if (value < 2) {
    throw InputError(std::string(generator) + ": " + parameter + " = " + std::to_string(value) +
                     " must be an integer >= 2");
  }
}

void validate(const GmshFlatPlateSpec& s) {
  detail::require_positive(generator, "plate_length_m", s.plate_length_m);
  detail::require_positive(generator, "upstream_m", s.upstream_m);
  detail::require_positive(generator, "height_m", s.height_m);
  detail::require_positive(generator, "span_m", s.span_m);
  detail::require_positive(generator, "first_cell_height_m", s.first_cell_height_m);
  detail::require_positive(generator, "first_cell_length_m", s.first_cell_length_m);
  require_cells("cells_x_plate", s.cells_x_plate);
  require_cells("cells_x_upstream", s.cells_x_upstream);
  require_cells("cells_y", s.cells_y);
  const double prisms = 2.0 * (static_cast<double>(s.cells_x_plate) + s.cells_x_upstream) *
                        static_cast<double>(s.cells_y);
  if (prisms > gmsh_max_cells) {
    std::ostringstream message;
    message.precision(3);
    message << generator << ": cells_x_plate, cells_x_upstream and cells_y give " << prisms
            << " prisms, more than the limit of " << gmsh_max_cells << "; decrease them";
    throw InputError(message.str());
  }
}

Grading grading(double first, const char* first_key, double growth, const char* growth_key,
                int cells, const char* cells_key, double length, const char* length_key) {
  return {first, growth, cells, length, generator, first_key, growth_key, cells_key, length_key};
}

}  // namespace

mesh::Mesh generate_gmsh_flat_plate(const GmshFlatPlateSpec& spec,
                                    const std::filesystem::path& msh_out) {
  validate(spec);
  const std::vector<double> upstream = graded_positions(
      grading(spec.first_cell_length_m, "first_cell_length_m", spec.growth_x, "growth_x",
              spec.cells_x_upstream, "cells_x_upstream", spec.upstream_m, "upstream_m"));
  const std::vector<double> plate = graded_positions(
      grading(spec.first_cell_length_m, "first_cell_length_m", spec.growth_x, "growth_x",
              spec.cells_x_plate, "cells_x_plate", spec.plate_length_m, "plate_length_m"));
  const std::vector<double> y =
      graded_positions(grading(spec.first_cell_height_m, "first_cell_height_m", spec.growth_y,
                               "growth_y", spec.cells_y, "cells_y", spec.height_m, "height_m"));

  // x from -upstream_m to plate_length_m, the leading edge x = 0 at i = cells_x_upstream.
  std::vector<double> x;
  for (auto it = upstream.rbegin(); it != upstream.rend(); ++it) x.push_back(-*it);
  x.insert(x.end(), plate.begin() + 1, plate.end());

  detail::PlanarGrid g;
  g.ni = static_cast<int>(x.size());
  g.nj = static_cast<int>(y.size());
  g.x.resize(static_cast<std::size_t>(g.ni * g.nj));
  g.y.resize(g.x.size());
  for (int j = 0; j < g.nj; ++j) {
    for (int i = 0; i < g.ni; ++i) {
      g.px(i, j) = x[static_cast<std::size_t>(i)];
      g.py(i, j) = y[static_cast<std::size_t>(j)];
    }
  }
  g.mirror_from_i = g.ni;  // one diagonal everywhere
  g.hexahedra = spec.hexahedra;
  g.markers = {"plate", "plate_upstream", "inflow", "outflow", "top"};
  for (int i = 0; i + 1 < g.ni; ++i) g.south.push_back(i < spec.cells_x_upstream ? 1 : 0);
  g.north.assign(static_cast<std::size_t>(g.ni - 1), 4);
  g.west.assign(static_cast<std::size_t>(g.nj - 1), 2);
  g.east.assign(static_cast<std::size_t>(g.nj - 1), 3);
  return detail::extrude_planar_grid(g, spec.span_m, generator, msh_out);
}

}  // namespace mtsflow::io
