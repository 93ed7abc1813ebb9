#include <charconv>
#include <fstream>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "io/geometry/grids.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {

Vec3 attachment_point(const ReferenceGeometry& geometry) {
  if (geometry.attachment_point_m) return *geometry.attachment_point_m;
  const Vec3 cm = store_placement(geometry.store).centre_of_mass_m;
  return {cm.x, cm.y, 0.0};
}

void write_attachment_csv(const std::filesystem::path& file, const ReferenceGeometry& geometry) {
  const StorePlacement p = store_placement(geometry.store);
  std::ofstream out(file);
  auto number = [](double v) {  // shortest text that reads back to the same double
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  };
  auto row = [&](const char* name, const Vec3& v) {
    out << name << ',' << number(v.x) << ',' << number(v.y) << ',' << number(v.z) << '\n';
  };
  out << "# reference-case geometry points, CFD frame (x aft, y right span, z up) [m]\n";
  out << "name,x_m,y_m,z_m\n";
  row("attachment_point", attachment_point(geometry));
  row("store_centre_of_mass", p.centre_of_mass_m);
  row("store_nose", p.nose_m);
  row("store_axis", p.axis);
  out.close();
  if (!out) throw RunError(file.string() + ": cannot write the attachment-point file");
}

mesh::Mesh extract_surface(const mesh::Mesh& mesh, std::string_view marker) {
  const mesh::Index m = mesh.find_marker(marker);
  if (m < 0)
    throw InputError("extract_surface: the mesh has no marker '" + std::string(marker) + "'");
  mesh::Mesh surface;
  surface.add_marker(marker);
  std::vector<mesh::Index> new_index(static_cast<std::size_t>(mesh.point_count()), -1);
  std::vector<mesh::Index> face;
  for (mesh::Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != m) continue;
    face.clear();
    for (mesh::Index v : mesh.boundary_face(f)) {
      auto& k = new_index[static_cast<std::size_t>(v)];
      if (k < 0) k = surface.add_point(mesh.point(v));
      face.push_back(k);
    }
    surface.add_boundary_face(marker, face);
  }
  return surface;
}

}  // namespace mtsflow::geometry
