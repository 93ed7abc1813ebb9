#include <gmsh.h>

#include <cmath>
#include <sstream>

#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_generate_detail.hpp"
#include "io/gmsh/gmsh_model.hpp"

namespace mtsflow::io::detail {

double regular_tet_volume(double size_m) {
  return size_m * size_m * size_m / (6.0 * std::sqrt(2.0));
}

std::string describe(std::string_view name, double value) {
  std::ostringstream s;
  s.precision(12);
  s << name << " = " << value;
  return s.str();
}

void require_positive(std::string_view generator, std::string_view parameter, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string(generator) + ": " + describe(parameter, value) +
                     " must be a positive finite number");
  }
}

void require_cell_count(std::string_view generator, std::string_view parameter, double value,
                        double estimate) {
  if (!(estimate <= gmsh_max_cells)) {
    std::ostringstream s;
    s.precision(3);
    s << generator << ": " << describe(parameter, value) << " gives about " << estimate
      << " tetrahedra, more than the limit of " << gmsh_max_cells << "; increase " << parameter;
    throw InputError(s.str());
  }
}

void set_generator_options(double size_max_m) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", size_max_m);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::option::setNumber("Mesh.OptimizeNetgen", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", 0);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
}

void add_physical_group(int dim, const std::vector<int>& entities, const std::string& name) {
  const int tag = gmsh::model::addPhysicalGroup(dim, entities);
  gmsh::model::setPhysicalName(dim, tag, name);
}

mesh::Mesh mesh_current_model(const GmshSession& session, std::string_view generator,
                              const std::string& parameters, std::string_view advice,
                              const std::filesystem::path& msh_out) {
  const std::string context = std::string(generator) + " (" + parameters + ")";
  gmsh_guard(context + ": Gmsh failed to mesh; " + std::string(advice),
             [] { gmsh::model::mesh::generate(3); });
  if (const std::string errors = session.logged_errors(); !errors.empty()) {
    throw InputError(context + ": Gmsh failed to mesh; " + std::string(advice) + ": " + errors);
  }
  if (!msh_out.empty()) write_msh(session, msh_out);
  return mesh_from_gmsh_model(session, generator);
}

}  // namespace mtsflow::io::detail
