#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_generate_detail.hpp"

namespace mtsflow::io {
namespace {

constexpr const char* generator = "gmsh_box";

Vec3 extent(const GmshBoxSpec& spec) {
  return spec.max_m - spec.min_m;
}

void validate(const GmshBoxSpec& spec) {
  const Vec3 e = extent(spec);
  const std::array<double, 3> lengths{e.x, e.y, e.z};
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(lengths[a]) && lengths[a] > 0.0)) {
      throw InputError(std::string(generator) + ": max_m." + axes[a] + " must exceed min_m." +
                       axes[a] + " (both finite)");
    }
  }
  detail::require_positive(generator, "size_m", spec.size_m);
  detail::require_cell_count(generator, "size_m", spec.size_m, estimated_cell_count(spec));
}

// Names the six faces of the box from their bounding boxes.
void add_face_groups(const GmshBoxSpec& spec) {
  const Vec3 e = extent(spec);
  const double tol = 1e-6 * std::max({e.x, e.y, e.z});
  const std::array<double, 3> lo{spec.min_m.x, spec.min_m.y, spec.min_m.z};
  const std::array<double, 3> hi{spec.max_m.x, spec.max_m.y, spec.max_m.z};
  const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::array<std::vector<int>, 6> found;
  for (const auto& [dim, tag] : surfaces) {
    std::array<double, 3> b0{}, b1{};
    gmsh::model::getBoundingBox(dim, tag, b0[0], b0[1], b0[2], b1[0], b1[1], b1[2]);
    for (int a = 0; a < 3; ++a) {
      if (b1[a] - b0[a] > tol) continue;
      const double at = 0.5 * (b0[a] + b1[a]);
      if (std::abs(at - lo[a]) <= tol) found[2 * a].push_back(tag);
      if (std::abs(at - hi[a]) <= tol) found[2 * a + 1].push_back(tag);
    }
  }
  for (int k = 0; k < 6; ++k) {
    if (found[k].size() != 1) {
      throw RunError(std::string(generator) + ": could not identify face " + names[k / 2][k % 2]);
    }
    detail::add_physical_group(2, found[k], names[k / 2][k % 2]);
  }
}

}  // namespace

double estimated_cell_count(const GmshBoxSpec& spec) {
  const Vec3 e = extent(spec);
  return e.x * e.y * e.z / detail::regular_tet_volume(spec.size_m);
}

mesh::Mesh generate_gmsh_box(const GmshBoxSpec& spec, const std::filesystem::path& msh_out) {
  validate(spec);
  GmshSession session;
  const Vec3 e = extent(spec);
  gmsh_guard(std::string(generator) + ": Gmsh could not build the geometry", [&] {
    gmsh::model::add(generator);
    const int volume =
        gmsh::model::occ::addBox(spec.min_m.x, spec.min_m.y, spec.min_m.z, e.x, e.y, e.z);
    gmsh::model::occ::synchronize();
    add_face_groups(spec);
    detail::add_physical_group(3, {volume}, "fluid");
    detail::set_generator_options(spec.size_m);
  });
  return detail::mesh_current_model(session, generator, detail::describe("size_m", spec.size_m),
                                    "change size_m", msh_out);
}

}  // namespace mtsflow::io
