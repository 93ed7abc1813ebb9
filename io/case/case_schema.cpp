// The case file schema: adding a key is one line here (plus reading it in case.cpp).
#include "io/case/case_schema.hpp"

#include <vector>

namespace mtsflow::io {

namespace {

template <class E, std::size_t N>
std::vector<std::string> names(const std::array<NamedValue<E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& [name, value] : table) out.emplace_back(name);
  return out;
}

schema::Key make_case_schema() {
  using namespace schema;
  const std::vector<std::string> box{"structured_box", "gmsh_box"};
  const std::vector<std::string> gmsh{"gmsh_box", "gmsh_sphere_shell"};
  const std::vector<std::string> sphere{"gmsh_sphere_shell"};
  const std::vector<std::string> rigid{"rigid"};
  const std::vector<double> zero{0.0, 0.0, 0.0};
  // clang-format off
  return table("", "", {
    table("case", "What the case is.", {
      string("name", "Short name of the case, used in output file names.").not_empty().required(),
      string("description", "Free text describing the case.").default_to(""),
    }).required(),
    table("time", "Physical time stepping.", {
      floating("step_s", "s", "Physical time step.").above(0.0).required(),
      integer("steps", "", "Number of physical time steps.").at_least(1).required(),
    }).required(),
    table("output", "Where and how often results are written.", {
      string("directory", "Output folder, relative to the case file's folder; the command "
             "line's --output overrides it.").default_to("output"),
      integer("write_every_steps", "", "VTK output interval in physical steps.")
          .at_least(1).default_to(std::int64_t{1}),
      integer("checkpoint_every_steps", "", "Checkpoint interval in physical steps; 0 writes "
              "one only at the end.").at_least(0).default_to(std::int64_t{0}),
    }),
    table_array("grid", "Component grids (a background grid, near-body grids), each with its "
                "own mesh and motion; names are unique.", {
      string("name", "Unique name of the grid.").not_empty().required(),
      table("mesh", "How the grid's mesh is made; which keys apply depends on `source`.", {
        one_of("source", names(mesh_source_names), "Where the mesh comes from.").required(),
        string("file", "Mesh file, relative to the case file's folder.")
            .not_empty().required().when("source", {"file"}),
        one_of("element", names(box_pattern_names), "Elements filling each block of the box.")
            .default_to("tet").when("source", {"structured_box"}),
        float_array("min_m", 3, "m", "Lower corner of the box.").required().when("source", box),
        float_array("max_m", 3, "m", "Upper corner of the box (> min_m in every component).")
            .required().when("source", box),
        integer_array("cells", 3, "", "Blocks in x, y and z.")
            .in_range(1, 1e6).required().when("source", {"structured_box"}),
        floating("perturbation", "", "Random displacement of interior vertices as a fraction "
                 "of the block size (deterministic).")
            .in_range(0.0, 0.3).default_to(0.0).when("source", {"structured_box"}),
        floating("size_m", "m", "Target element size.").above(0.0).required().when("source", gmsh),
        float_array("centre_m", 3, "m", "Centre of the spheres.").required().when("source", sphere),
        floating("radius_inner_m", "m", "Radius of the inner sphere (the body surface).")
            .above(0.0).required().when("source", sphere),
        floating("radius_outer_m", "m", "Radius of the outer sphere (> radius_inner_m).")
            .above(0.0).required().when("source", sphere),
      }).required(),
      table("motion", "Prescribed motion of the grid.", {
        one_of("kind", names(motion_kind_names), "How the grid moves.").default_to("fixed"),
        float_array("velocity_m_per_s", 3, "m/s", "Constant translation velocity.")
            .default_to(zero).when("kind", rigid),
        float_array("angular_velocity_rad_per_s", 3, "rad/s", "Constant angular velocity.")
            .default_to(zero).when("kind", rigid),
        float_array("centre_m", 3, "m", "Centre of rotation at t = 0; it moves with the grid.")
            .default_to(zero).when("kind", rigid),
      }),
    }).required().at_least_count(1),
  });
  // clang-format on
}

}  // namespace

const schema::Key& case_schema() {
  static const schema::Key root = make_case_schema();
  return root;
}

std::string case_schema_markdown() {
  return schema::render_markdown(case_schema());
}

}  // namespace mtsflow::io
