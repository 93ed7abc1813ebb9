#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/grids.hpp"
#include "app/report.hpp"
#include "engine/core/error.hpp"
#include "io/case/case.hpp"
#include "io/case/case_schema.hpp"
#include "io/gmsh/gmsh_read.hpp"

namespace mtsflow::app {

int info_command(const std::filesystem::path& file, bool schema) {
  if (schema) {
    fmt::print("{}", io::case_schema_markdown());
    return 0;
  }
  if (file.extension() == ".toml") {
    const io::Case c = io::load_case(file);
    fmt::print("case '{}': {}\n  {} steps of {} s, output to {}\n", c.name, c.description, c.steps,
               c.step_s, c.output_directory.string());
    for (const io::GridSpec& g : c.grids)
      fmt::print("  grid '{}': mesh from {}, motion {}\n", g.name, io::to_string(g.mesh.source),
                 io::to_string(g.motion));
    return 0;
  }
  if (file.extension() != ".msh")
    throw InputError(file.string() + ": expected a Gmsh mesh (.msh) or a case file (.toml)");
  PreparedGrid g = prepare_grid(io::read_msh(file), file.string());
  g.grid.name = file.stem().string();
  fmt::print("{}", grid_table({g}));
  fmt::print("{}{}", volume_check(g), marker_table(g));
  const auto& q = g.quality;
  fmt::print(
      "quality: volume {:.4e} m^3 (min {:.3e}, max {:.3e}), skewness mean {:.3f} max {:.3f},"
      " aspect ratio mean {:.2f} max {:.2f}, inverted {}\n",
      q.total_volume, q.min_volume, q.max_volume, q.mean_skewness, q.max_skewness,
      q.mean_aspect_ratio, q.max_aspect_ratio, q.inverted.size());
  fmt::print("median dual: {} edges in {} colours, bandwidth {} -> {} after RCM\n",
             g.dual.edges.size(), g.colouring.colour_count(), g.renumber.bandwidth_before,
             g.renumber.bandwidth_after);
  return 0;
}

}  // namespace mtsflow::app
