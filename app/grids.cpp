#include "app/grids.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "engine/mesh/box_mesh.hpp"
#include "engine/motion/prescribed_motion.hpp"
#include "io/geometry/geometry_spec.hpp"
#include "io/geometry/grids.hpp"
#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_read.hpp"
#include "io/gmsh/gmsh_write.hpp"
#include "io/vtk/vtp_writer.hpp"
#include "io/vtk/vtu_writer.hpp"

namespace mtsflow::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

geometry::ReferenceGeometry reference_geometry(const io::Case& c) {
  geometry::ReferenceGeometry g;
  g.wing.section_file = c.geometry.section_file;
  g.store.nose_position_m = c.geometry.store_nose_m;
  return g;
}

mesh::Mesh make_grid_mesh(const io::Case& c, const io::GridSpec& spec, const GridOptions& options) {
  const io::MeshSpec& m = spec.mesh;
  const std::filesystem::path msh_out;  // the prepared grid is written by build_grids
  switch (m.source) {
    case io::MeshSource::reference: {
      geometry::ReferenceGeometry g = reference_geometry(c);
      const std::string level = options.level.value_or(m.level);
      if (c.geometry.boundary_layer) {
        // The Reynolds number on the root chord: the flow's, when it gives one.
        const double reynolds =
            c.flow && c.flow->reynolds_number > 0.0
                ? c.flow->reynolds_number * g.wing.root_chord_m / c.flow->reynolds_length_m
                : geometry::reference_reynolds_number;
        g.boundary_layer = geometry::reference_boundary_layer(
            g, geometry::parse_mesh_level(level, "--level"), c.geometry.boundary_layer_y_plus,
            reynolds, c.geometry.boundary_layer_growth);
        spdlog::info(
            "grid '{}': prism layers, first height {:.4g} m (y+ {} at Re {:.4g}), "
            "growth {}, {} layers",
            spec.name, g.boundary_layer->first_cell_height_m, c.geometry.boundary_layer_y_plus,
            reynolds, g.boundary_layer->growth, g.boundary_layer->layers);
      }
      const auto kind = m.reference_grid == "store"         ? geometry::GridKind::store
                        : m.reference_grid == "wing_alone"  ? geometry::GridKind::wing_alone
                        : m.reference_grid == "store_alone" ? geometry::GridKind::store_alone
                                                            : geometry::GridKind::background;
      geometry::CachedGrid cached = geometry::cached_grid(
          kind, g, geometry::parse_mesh_level(level, "--level"), options.cache_folder);
      spdlog::info("grid '{}': reference {} grid, level {}, {} ({:.1f} s)", spec.name,
                   m.reference_grid, level,
                   cached.from_cache ? "from the cache " + cached.msh_file.string() : "generated",
                   cached.time_s);
      return std::move(cached.mesh);
    }
    case io::MeshSource::file:
      return io::read_msh(m.file);
    case io::MeshSource::structured_box: {
      mesh::BoxSpec b;
      b.min_m = m.min_m;
      b.max_m = m.max_m;
      b.cells = m.cells;
      b.pattern = m.element;
      b.perturbation = m.perturbation;
      return mesh::make_box_mesh(b);
    }
    case io::MeshSource::gmsh_box: {
      io::GmshBoxSpec b;
      b.min_m = m.min_m;
      b.max_m = m.max_m;
      b.size_m = m.size_m;
      return io::generate_gmsh_box(b, msh_out);
    }
    case io::MeshSource::gmsh_sphere_shell: {
      io::GmshSphereShellSpec s;
      s.centre_m = m.centre_m;
      s.radius_inner_m = m.radius_inner_m;
      s.radius_outer_m = m.radius_outer_m;
      s.size_m = m.size_m;
      s.size_wall_m = m.size_wall_m;
      return io::generate_gmsh_sphere_shell(s, msh_out);
    }
    case io::MeshSource::gmsh_flat_plate:
      return io::generate_gmsh_flat_plate(m.flat_plate, msh_out);
    case io::MeshSource::gmsh_airfoil:
      return io::generate_gmsh_airfoil(m.airfoil, msh_out);
  }
  throw std::logic_error("make_grid_mesh: unknown mesh source");
}

PreparedGrid prepare_grid(mesh::Mesh mesh, const std::string& source, bool cell_pieces) {
  const auto t0 = std::chrono::steady_clock::now();
  PreparedGrid g;
  g.boundary = mesh::prepare_boundary(mesh, source);
  if (g.boundary.untagged_faces > 0)
    spdlog::warn("{}: {} exterior faces carry no marker; they were put on marker 'untagged'",
                 source, g.boundary.untagged_faces);
  // Check before renumbering, so that inverted cells are reported by their index in the input.
  mesh::require_no_inverted(mesh::summarize_quality(mesh, mesh::compute_cell_quality(mesh)),
                            source);
  g.renumber = mesh::renumber_rcm(mesh);
  g.cell_quality = mesh::compute_cell_quality(mesh);
  g.quality = mesh::summarize_quality(mesh, g.cell_quality);
  g.dual = mesh::build_median_dual(mesh, cell_pieces);
  g.colouring = mesh::colour_edges(g.dual.edges, mesh.point_count());
  g.grid.mesh = std::move(mesh);
  g.prepare_seconds = seconds_since(t0);
  return g;
}

std::vector<PreparedGrid> build_grids(const io::Case& c, const std::filesystem::path& mesh_folder,
                                      const GridOptions& options) {
  bool reference = false;
  std::vector<PreparedGrid> grids;
  for (std::size_t i = 0; i < c.grids.size(); ++i) {
    if (c.grids[i].motion == mesh::MotionKind::deform)  // before the (slow) grid is made
      motion::check_deformation(c.grids[i].deform, c.file.string() + ": key 'grid[" +
                                                       std::to_string(i) + "].motion.amplitude_m'");
  }
  for (const io::GridSpec& spec : c.grids) {
    const auto t0 = std::chrono::steady_clock::now();
    mesh::Mesh m = make_grid_mesh(c, spec, options);
    reference = reference || spec.mesh.source == io::MeshSource::reference;
    const double make_s = seconds_since(t0);
    const std::string source = spec.mesh.source == io::MeshSource::file
                                   ? spec.mesh.file.string()
                                   : c.file.string() + ": grid '" + spec.name + "'";
    PreparedGrid g =
        prepare_grid(std::move(m), source, c.flow && c.flow->model == flow::FlowModel::sst);
    g.grid.name = spec.name;
    g.grid.motion = spec.motion;
    g.grid.rigid = spec.rigid;
    g.grid.pitch = spec.pitch;
    g.grid.deform = spec.deform;
    g.make_seconds = make_s;
    // The grid as the solver uses it (renumbered, boundary outward) for Gmsh and `mtsflow info`.
    g.msh_file = mesh_folder / (spec.name + ".msh");
    std::filesystem::create_directories(mesh_folder);
    io::write_mesh_msh(g.msh_file, g.grid.mesh);
    spdlog::info("grid '{}': {} vertices, {} cells, {} edges in {} colours ({:.2f} s + {:.2f} s)",
                 spec.name, g.grid.mesh.point_count(), g.grid.mesh.cell_count(),
                 g.dual.edges.size(), g.colouring.colour_count(), g.make_seconds,
                 g.prepare_seconds);
    grids.push_back(std::move(g));
  }
  if (reference) {  // the attachment point and the store's placement, written with the geometry
    geometry::write_attachment_csv(mesh_folder / "attachment.csv", reference_geometry(c));
    spdlog::info("wrote {}", (mesh_folder / "attachment.csv").string());
  }
  return grids;
}

std::vector<std::filesystem::path> write_grid_vtk(const PreparedGrid& g,
                                                  const std::filesystem::path& stem) {
  std::vector<std::filesystem::path> files;
  const mesh::Mesh& m = g.grid.mesh;
  std::vector<double> cell_type(m.cell_count());
  for (mesh::Index c = 0; c < m.cell_count(); ++c)
    cell_type[c] = static_cast<double>(m.cell_type(c));
  const io::Field point_fields[] = {{"dual_volume", 1, g.dual.volume}};
  const io::Field cell_fields[] = {{"volume", 1, g.cell_quality.volume},
                                   {"skewness", 1, g.cell_quality.skewness},
                                   {"aspect_ratio", 1, g.cell_quality.aspect_ratio},
                                   {"cell_type", 1, cell_type}};
  files.push_back(stem.string() + ".vtu");
  io::write_vtu(files.back(), m, point_fields, cell_fields);
  for (mesh::Index k = 0; k < m.marker_count(); ++k) {
    const mesh::BoundaryMetrics& b = g.dual.boundary[k];
    std::vector<double> area;
    area.reserve(3 * b.area.size());
    for (const Vec3& a : b.area) area.insert(area.end(), {a.x, a.y, a.z});
    const io::Field fields[] = {{"area_vector", 3, area}};
    files.push_back(stem.string() + "_" + b.marker + ".vtp");
    io::write_vtp(files.back(), m, k, fields);
  }
  return files;
}

}  // namespace mtsflow::app
