#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/grids.hpp"
#include "app/report.hpp"
#include "io/case/case.hpp"
#include "io/vtk/pvd_series.hpp"

namespace mtsflow::app {

std::filesystem::path output_folder(const io::Case& c, const GlobalOptions& options) {
  return options.output ? *options.output : c.output_directory;
}

int mesh_command(const std::filesystem::path& case_file, const GlobalOptions& options) {
  const io::Case c = io::load_case(case_file);
  const std::filesystem::path out = output_folder(c, options);
  const std::filesystem::path mesh_folder = out / "mesh";
  spdlog::info("case '{}': meshing {} grid(s) into {}", c.name, c.grids.size(),
               mesh_folder.string());
  const std::vector<PreparedGrid> grids =
      build_grids(c, mesh_folder, {out / "cache", options.level});
  io::PvdSeries pvd(out / "mesh.pvd");
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const auto files = write_grid_vtk(grids[k], mesh_folder / grids[k].grid.name);
    pvd.add(0.0, static_cast<int>(k), files.front(), grids[k].grid.name);
  }
  pvd.write();
  fmt::print("{}", grid_table(grids));
  for (const PreparedGrid& g : grids)
    fmt::print("{}:\n{}{}", g.grid.name, volume_check(g), marker_table(g));
  spdlog::info("wrote {}", pvd.path().string());
  return 0;
}

}  // namespace mtsflow::app
