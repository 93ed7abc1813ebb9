#pragma once
// Shared by the coupled command-line and participant tests: a box of mixed elements over the
// AGARD 445.6 wing's planform whose floor carries the wing's modes, in an unsteady stream.
#include <filesystem>
#include <string>

namespace mtsflow::test {

/// A 0.8 m x 0.8 m x 0.4 m box of mixed elements over the wing's planform, its floor zmin a slip
/// wall, the rest far field; Mach 0.6 at 15 km and 3 deg, `steps` dual-time steps of 1 ms with 6
/// inner iterations; `flow_lines` are added to its [flow] table (say, the initial state).
inline std::string coupled_box_case(const std::string& name, int steps,
                                    const std::string& flow_lines = "") {
  std::string text = "[case]\nname = \"" + name +
                     "\"\n[time]\nstep_s = 0.001\nsteps = " + std::to_string(steps) + R"(
[output]
write_every_steps = 2
[[grid]]
name = "box"
[grid.mesh]
source = "structured_box"
element = "mixed"
min_m = [0.0, 0.0, 0.0]
max_m = [0.8, 0.8, 0.4]
cells = [6, 6, 3]
perturbation = 0.1
[flow]
mode = "unsteady"
mach = 0.6
angle_of_attack_deg = 3.0
pressure_pa = 12111.8
temperature_K = 216.65
inner_iterations = 6
inner_orders = 6.0
second_order = true
reference_area_m2 = 0.64
)" + flow_lines + R"([[flow.boundary]]
marker = "zmin"
kind = "slip_wall"
)";
  for (const char* m : {"xmin", "xmax", "ymin", "ymax", "zmax"})
    text += "[[flow.boundary]]\nmarker = \"" + std::string(m) + "\"\nkind = \"farfield\"\n";
  return text;
}

/// The [structure] table: the wing's 4 modes on the box's floor; `extra` lines follow.
inline std::string floor_structure_table(const std::string& extra) {
  const std::filesystem::path modes =
      std::filesystem::path(MTSFLOW_SOURCE_DIR) / "data/agard445/modes_121node_dz.csv";
  return "[structure]\nmodes_file = \"" + modes.string() + R"("
mode_count = 4
generalized_stiffness = [3695.0, 58114.0, 90645.0, 441536.0]
wall_marker = "zmin"
deformation_radius_m = 0.3
)" + extra;
}

}  // namespace mtsflow::test
