#pragma once
// A case file (TOML) read into typed values: the case's name, time stepping, output and its
// component grids (how each mesh is made and how it moves). The format is described in
// docs/case-format.md, generated from the schema in case_schema.cpp.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/domain.hpp"

namespace mtsflow::io {

enum class MeshSource { file, structured_box, gmsh_box, gmsh_sphere_shell };

/// How a component grid's mesh is made; only the members of the chosen source are meaningful.
struct MeshSpec {
  MeshSource source = MeshSource::structured_box;
  std::filesystem::path file;  ///< file: resolved against the case file's folder
  mesh::BoxPattern element = mesh::BoxPattern::tet;  ///< structured_box
  Vec3 min_m{0.0, 0.0, 0.0};                         ///< structured_box, gmsh_box
  Vec3 max_m{1.0, 1.0, 1.0};                         ///< structured_box, gmsh_box
  std::array<int, 3> cells{4, 4, 4};                 ///< structured_box
  double perturbation = 0.0;                         ///< structured_box
  double size_m = 0.1;                               ///< gmsh kinds: target element size
  Vec3 centre_m{0.0, 0.0, 0.0};                      ///< gmsh_sphere_shell
  double radius_inner_m = 0.5;                       ///< gmsh_sphere_shell
  double radius_outer_m = 1.0;                       ///< gmsh_sphere_shell
};

struct GridSpec {
  std::string name;
  MeshSpec mesh;
  mesh::MotionKind motion = mesh::MotionKind::fixed;
  mesh::RigidMotion rigid;  ///< zero unless motion = rigid
};

struct Case {
  std::filesystem::path file;    ///< the case file, as given
  std::filesystem::path folder;  ///< absolute folder of the case file
  std::string name;
  std::string description;
  double step_s = 0.01;
  std::int64_t steps = 1;
  std::filesystem::path output_directory;  ///< resolved against folder
  std::int64_t write_every_steps = 1;
  std::int64_t checkpoint_every_steps = 0;  ///< 0: only at the end
  std::vector<GridSpec> grids;
};

/// Reads and checks a case file; throws InputError listing every problem found.
Case load_case(const std::filesystem::path& file);
/// As load_case for text already in memory; `file_for_messages` names it in messages and its
/// folder is the one relative paths are resolved against.
Case parse_case(std::string_view toml_text, const std::filesystem::path& file_for_messages);

std::string_view to_string(MeshSource source);

}  // namespace mtsflow::io
