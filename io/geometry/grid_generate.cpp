#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "io/geometry/grid_detail.hpp"
#include "io/geometry/grids.hpp"
#include "io/gmsh/gmsh_model.hpp"
#include "io/gmsh/gmsh_session.hpp"
#include "io/gmsh/gmsh_write.hpp"

namespace mtsflow::geometry {
namespace {

namespace occ = gmsh::model::occ;
using io::gmsh_guard;
using io::GmshSession;

std::string grid_context(GridKind kind, MeshLevel level) {
  return "grid " + std::string(grid_name(kind)) + " (level " + std::string(level_name(level)) + ")";
}

void add_group(int dim, std::vector<int> tags, const std::string& name) {
  std::sort(tags.begin(), tags.end());
  const int g = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, g, name);
}

// Fixed options (on top of the session's): sizes from the callback only.
void set_size_options(double far_m) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", far_m);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::option::setNumber("Mesh.OptimizeNetgen", 0);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
}

// Splits the boundary of `volume` into faces lying in a plane of `box` (one name per plane
// predicate) and the others.
struct FaceSplit {
  std::vector<int> symmetry, outer, body;
};

// `to_box_frame` maps a model point to the frame in which `box` is axis-aligned.
template <class ToBoxFrame>
FaceSplit split_faces(int volume, const detail::Box& box, bool symmetry_at_ymin,
                      const ToBoxFrame& to_box_frame) {
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{3, volume}}, boundary, false, false, false);
  const Vec3 e = box.hi - box.lo;
  const double tol = 1e-6 * std::max({e.x, e.y, e.z});
  FaceSplit split;
  for (const auto& [dim, signed_tag] : boundary) {
    const int tag = std::abs(signed_tag);
    // A face of the box has its centre of mass in one of the box's planes; no face of the wing
    // or store comes near them.
    double cx = 0, cy = 0, cz = 0;
    occ::getCenterOfMass(dim, tag, cx, cy, cz);
    const Vec3 c = to_box_frame(Vec3{cx, cy, cz});
    const bool on_ymin = std::abs(c.y - box.lo.y) < tol;
    if (symmetry_at_ymin && on_ymin) {
      split.symmetry.push_back(tag);
    } else if (on_ymin || std::abs(c.x - box.lo.x) < tol || std::abs(c.x - box.hi.x) < tol ||
               std::abs(c.y - box.hi.y) < tol || std::abs(c.z - box.lo.z) < tol ||
               std::abs(c.z - box.hi.z) < tol) {
      split.outer.push_back(tag);
    } else {
      split.body.push_back(tag);
    }
  }
  return split;
}

int cut_one(int object, int tool, std::string_view what) {
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{3, object}}, {{3, tool}}, out, map);
  if (out.size() != 1 || out[0].first != 3) {
    throw RunError(std::string(what) + ": the boolean cut did not give one volume");
  }
  return out[0].second;
}

mesh::Mesh mesh_model(const GmshSession& session, const std::string& context,
                      const std::filesystem::path& msh_out) {
  gmsh_guard(context + ": Gmsh failed to mesh; check the wing/store parameters",
             [] { gmsh::model::mesh::generate(3); });
  if (const std::string errors = session.logged_errors(); !errors.empty()) {
    throw InputError(context + ": Gmsh failed to mesh: " + errors);
  }
  if (!msh_out.empty()) io::write_msh(session, msh_out, io::MshEncoding::binary);
  return io::mesh_from_gmsh_model(session, context);
}

// A grid with prism layers is assembled outside Gmsh, from the surface mesh of the model in
// `session`; it is written after the session is closed (write_mesh_msh opens its own).
mesh::Mesh mesh_layered(std::optional<GmshSession>& session, const BoundaryLayerSpec& layer,
                        const detail::LayeredFaces& faces, const detail::SizeFunction& size,
                        double fan_length_m, const std::string& context,
                        const std::filesystem::path& msh_out) {
  mesh::Mesh m =
      detail::mesh_with_boundary_layer(*session, layer, faces, size, fan_length_m, context);
  session.reset();
  if (!msh_out.empty()) io::write_mesh_msh(msh_out, m, io::MshEncoding::binary);
  return m;
}

mesh::Mesh background_grid(const ReferenceGeometry& g, MeshLevel level, bool fall_path,
                           const std::filesystem::path& msh_out, const std::string& context) {
  const SectionTable section = read_section_table(g.wing.section_file);
  const detail::BackgroundSizes sizes = detail::background_sizes(g, level, fall_path);
  const detail::WingSurfaceSpacing spacing = detail::wing_surface_spacing(level);
  // Region to keep far from the far field: the wing, and the fall path when refined.
  detail::Box core{{0, 0, -0.1 * g.wing.root_chord_m},
                   {std::max(g.wing.root_chord_m, g.wing.tip_leading_edge_x_m + g.wing.tip_chord_m),
                    g.wing.semi_span_m, 0.1 * g.wing.root_chord_m}};
  core.lo.x = std::min(core.lo.x, g.wing.tip_leading_edge_x_m);
  if (fall_path) {
    core.lo = {std::min(core.lo.x, sizes.fall.lo.x), 0.0, std::min(core.lo.z, sizes.fall.lo.z)};
    core.hi = {std::max(core.hi.x, sizes.fall.hi.x), std::max(core.hi.y, sizes.fall.hi.y),
               std::max(core.hi.z, sizes.fall.hi.z)};
  }
  const double d = g.farfield_root_chords * g.wing.root_chord_m;
  const detail::Box box{{core.lo.x - d, 0.0, core.lo.z - d},
                        {core.hi.x + d, core.hi.y + d, core.hi.z + d}};
  detail::LayeredFaces layered{{}, {}, {}, "wing", "symmetry", "farfield"};
  std::optional<GmshSession> session(std::in_place);
  gmsh_guard(context + ": Gmsh could not build the geometry (check wing.* parameters)", [&] {
    gmsh::model::add(std::string(grid_name(GridKind::background)));
    const int wing = detail::add_wing_solid(g.wing, section);
    const Vec3 e = box.hi - box.lo;
    const int outer = occ::addBox(box.lo.x, box.lo.y, box.lo.z, e.x, e.y, e.z);
    const int fluid = cut_one(outer, wing, context);
    occ::synchronize();
    const FaceSplit faces = split_faces(fluid, box, true, [](const Vec3& p) { return p; });
    if (faces.symmetry.empty() || faces.body.empty() || faces.outer.size() != 5) {
      throw RunError(context + ": could not identify the wing, symmetry and far-field faces");
    }
    add_group(2, faces.body, "wing");
    add_group(2, faces.symmetry, "symmetry");
    add_group(2, faces.outer, "farfield");
    add_group(3, {fluid}, "fluid");
    set_size_options(sizes.far_m);
    gmsh::model::mesh::setSizeCallback([sizes](int, int, double x, double y, double z) {
      return sizes(Vec3{x, y, z});
    });
    layered.wall = faces.body;
    layered.symmetry = faces.symmetry;
    layered.outer = faces.outer;
    if (g.boundary_layer) detail::set_structured_wing_surface(faces.body, g.wing, spacing);
  });
  if (g.boundary_layer)
    return mesh_layered(session, *g.boundary_layer, layered, sizes, spacing.fan_length_m, context,
                        msh_out);
  return mesh_model(*session, context, msh_out);
}

// Rotates and translates the model's volume from the store's body frame to the CFD frame.
void place_store(int volume, const StoreSpec& s) {
  constexpr double deg = std::numbers::pi / 180.0;
  const gmsh::vectorpair v{{3, volume}};
  if (s.roll_deg != 0.0) occ::rotate(v, 0, 0, 0, 1, 0, 0, s.roll_deg * deg);
  if (s.pitch_deg != 0.0) occ::rotate(v, 0, 0, 0, 0, 1, 0, s.pitch_deg * deg);
  if (s.yaw_deg != 0.0) occ::rotate(v, 0, 0, 0, 0, 0, 1, s.yaw_deg * deg);
  const Vec3& n = s.nose_position_m;
  occ::translate(v, n.x, n.y, n.z);
}

mesh::Mesh store_grid(const ReferenceGeometry& g, MeshLevel level, bool alone,
                      const std::filesystem::path& msh_out, const std::string& context) {
  const StoreSpec& s = g.store;
  const detail::StoreSizes sizes = detail::store_sizes(g, level, alone);
  const double gap =
      alone ? g.farfield_root_chords * g.wing.root_chord_m : g.store_grid_gap_lengths * s.length_m;
  const double half = 0.5 * s.wing_span_m, r = 0.5 * s.diameter_m;
  const detail::Box box{{-gap, -half - gap, -r - gap}, {s.length_m + gap, half + gap, r + gap}};
  detail::LayeredFaces layered{{}, {}, {}, "store", "", alone ? "farfield" : "overset"};
  std::optional<GmshSession> session(std::in_place);
  gmsh_guard(context + ": Gmsh could not build the geometry (check store.* parameters)", [&] {
    gmsh::model::add(std::string(grid_name(GridKind::store)));
    const int store = detail::add_store_solid(s);
    const Vec3 e = box.hi - box.lo;
    const int outer = occ::addBox(box.lo.x, box.lo.y, box.lo.z, e.x, e.y, e.z);
    const int fluid = cut_one(outer, store, context);
    occ::synchronize();
    place_store(fluid, s);
    occ::synchronize();
    const FaceSplit faces = split_faces(fluid, box, false, [&](const Vec3& p) {
      return rotate_back(sizes.placement.rotation, p - sizes.placement.nose_m);
    });
    if (faces.body.empty() || faces.outer.size() != 6) {
      throw RunError(context + ": could not identify the store and outer faces (" +
                     std::to_string(faces.body.size()) + " store, " +
                     std::to_string(faces.outer.size()) + " outer)");
    }
    add_group(2, faces.body, "store");
    add_group(2, faces.outer, layered.outer_name);
    add_group(3, {fluid}, "fluid");
    set_size_options(sizes.far_m);
    gmsh::model::mesh::setSizeCallback([sizes](int, int, double x, double y, double z) {
      return sizes(Vec3{x, y, z});
    });
    layered.wall = faces.body;
    layered.outer = faces.outer;
  });
  if (g.boundary_layer)
    return mesh_layered(session, *g.boundary_layer, layered, sizes, 0.0, context, msh_out);
  return mesh_model(*session, context, msh_out);
}

}  // namespace

mesh::Mesh generate_grid(GridKind kind, const ReferenceGeometry& geometry, MeshLevel level,
                         const std::filesystem::path& msh_out) {
  validate(geometry);
  const std::string context = grid_context(kind, level);
  switch (kind) {
    case GridKind::background:
      return background_grid(geometry, level, true, msh_out, context);
    case GridKind::wing_alone:
      return background_grid(geometry, level, false, msh_out, context);
    case GridKind::store:
      return store_grid(geometry, level, false, msh_out, context);
    case GridKind::store_alone:
      return store_grid(geometry, level, true, msh_out, context);
  }
  throw InputError(context + ": unknown grid kind");
}

}  // namespace mtsflow::geometry
