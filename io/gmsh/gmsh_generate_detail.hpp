#pragma once
// Shared steps of the Gmsh generators (internal to io/gmsh).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/mesh/mesh.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::io::detail {

/// Volume of a regular tetrahedron of edge `size_m`.
double regular_tet_volume(double size_m);

/// InputError "<generator>: <parameter> = <value> must be a positive finite number" unless it is.
void require_positive(std::string_view generator, std::string_view parameter, double value);

/// InputError naming `parameter` (of that value) when `estimate` exceeds gmsh_max_cells.
void require_cell_count(std::string_view generator, std::string_view parameter, double value,
                        double estimate);

/// "name=value" for messages, with enough digits to tell values apart.
std::string describe(std::string_view name, double value);

/// Fixed meshing options for generators: sizes only from `size_max_m` and any background field.
void set_generator_options(double size_max_m);

/// Adds a physical group of dimension `dim` over `entities` with that name.
void add_physical_group(int dim, const std::vector<int>& entities, const std::string& name);

/// Meshes the current model in 3-D, writes it to `msh_out` unless that is empty, and extracts it.
/// A Gmsh failure becomes InputError "<generator> (<parameters>): ... change <advice>".
mesh::Mesh mesh_current_model(const GmshSession& session, std::string_view generator,
                              const std::string& parameters, std::string_view advice,
                              const std::filesystem::path& msh_out);

}  // namespace mtsflow::io::detail
