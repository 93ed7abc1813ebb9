#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_generate_detail.hpp"

namespace mtsflow::io {
namespace {

constexpr const char* generator = "gmsh_sphere_shell";

double wall_size(const GmshSphereShellSpec& spec) {
  return spec.size_wall_m > 0.0 ? std::min(spec.size_wall_m, spec.size_m) : spec.size_m;
}

// Target edge length at distance `radius_m` from the centre: size_wall_m on the wall, growing
// linearly to size_m at half the gap.
double size_at(const GmshSphereShellSpec& spec, double radius_m) {
  const double ramp = 0.5 * (spec.radius_outer_m - spec.radius_inner_m);
  const double t = std::clamp((radius_m - spec.radius_inner_m) / ramp, 0.0, 1.0);
  return wall_size(spec) + t * (spec.size_m - wall_size(spec));
}

void validate(const GmshSphereShellSpec& spec) {
  detail::require_positive(generator, "radius_inner_m", spec.radius_inner_m);
  detail::require_positive(generator, "radius_outer_m", spec.radius_outer_m);
  if (!(spec.radius_outer_m > spec.radius_inner_m)) {
    throw InputError(std::string(generator) + ": radius_outer_m must exceed radius_inner_m (" +
                     detail::describe("radius_inner_m", spec.radius_inner_m) + ", " +
                     detail::describe("radius_outer_m", spec.radius_outer_m) + ")");
  }
  if (!(std::isfinite(spec.centre_m.x) && std::isfinite(spec.centre_m.y) &&
        std::isfinite(spec.centre_m.z))) {
    throw InputError(std::string(generator) + ": centre_m must be finite");
  }
  detail::require_positive(generator, "size_m", spec.size_m);
  if (spec.size_wall_m != 0.0) detail::require_positive(generator, "size_wall_m", spec.size_wall_m);
  const bool graded = wall_size(spec) < spec.size_m;
  detail::require_cell_count(generator, graded ? "size_wall_m" : "size_m",
                             graded ? spec.size_wall_m : spec.size_m, estimated_cell_count(spec));
}

// Sizes from size_at() through a callback (no background field: a MathEval formula that Gmsh
// cannot parse throws inside its OpenMP loops, which terminates the process).
void set_size_callback(const GmshSphereShellSpec& spec) {
  if (!(wall_size(spec) < spec.size_m)) return;
  gmsh::model::mesh::setSizeCallback([spec](int, int, double x, double y, double z) {
    return size_at(spec, norm(Vec3{x, y, z} - spec.centre_m));
  });
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
}

void add_groups(const GmshSphereShellSpec& spec, int volume) {
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{3, volume}}, boundary, false, false, false);
  std::vector<int> wall, overset;
  for (const auto& [dim, signed_tag] : boundary) {
    const int tag = std::abs(signed_tag);
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    const double half_width = 0.5 * (x1 - x0);
    const bool inner =
        std::abs(half_width - spec.radius_inner_m) < std::abs(half_width - spec.radius_outer_m);
    (inner ? wall : overset).push_back(tag);
  }
  if (wall.empty() || overset.empty()) {
    throw RunError(std::string(generator) + ": could not identify the wall and overset spheres");
  }
  std::sort(wall.begin(), wall.end());
  std::sort(overset.begin(), overset.end());
  detail::add_physical_group(2, wall, "wall");
  detail::add_physical_group(2, overset, "overset");
  detail::add_physical_group(3, {volume}, "fluid");
}

}  // namespace

double estimated_cell_count(const GmshSphereShellSpec& spec) {
  // Midpoint rule over the radius of 4 pi r^2 / (volume of a regular tetrahedron of size_at(r)).
  constexpr int steps = 256;
  const double dr = (spec.radius_outer_m - spec.radius_inner_m) / steps;
  double count = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double r = spec.radius_inner_m + (i + 0.5) * dr;
    count += 4.0 * std::numbers::pi * r * r * dr / detail::regular_tet_volume(size_at(spec, r));
  }
  return count;
}

mesh::Mesh generate_gmsh_sphere_shell(const GmshSphereShellSpec& spec,
                                      const std::filesystem::path& msh_out) {
  validate(spec);
  GmshSession session;
  gmsh_guard(std::string(generator) + ": Gmsh could not build the geometry", [&] {
    namespace occ = gmsh::model::occ;
    gmsh::model::add(generator);
    const Vec3& c = spec.centre_m;
    const int outer = occ::addSphere(c.x, c.y, c.z, spec.radius_outer_m);
    const int inner = occ::addSphere(c.x, c.y, c.z, spec.radius_inner_m);
    gmsh::vectorpair cut;
    std::vector<gmsh::vectorpair> cut_map;
    occ::cut({{3, outer}}, {{3, inner}}, cut, cut_map);
    occ::synchronize();
    if (cut.size() != 1 || cut[0].first != 3) {
      throw RunError(std::string(generator) + ": the boolean cut did not give one volume");
    }
    add_groups(spec, cut[0].second);
    detail::set_generator_options(spec.size_m);
    set_size_callback(spec);
  });
  const std::string parameters = detail::describe("radius_inner_m", spec.radius_inner_m) + ", " +
                                 detail::describe("radius_outer_m", spec.radius_outer_m) + ", " +
                                 detail::describe("size_m", spec.size_m) + ", " +
                                 detail::describe("size_wall_m", spec.size_wall_m);
  return detail::mesh_current_model(session, generator, parameters, "change size_m or size_wall_m",
                                    msh_out);
}

}  // namespace mtsflow::io
