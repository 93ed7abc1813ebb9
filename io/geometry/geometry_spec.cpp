#include "io/geometry/geometry_spec.hpp"

#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::geometry {

std::string_view level_name(MeshLevel level) {
  switch (level) {
    case MeshLevel::coarse:
      return "coarse";
    case MeshLevel::medium:
      return "medium";
    case MeshLevel::fine:
      return "fine";
  }
  return "unknown";
}

MeshLevel parse_mesh_level(std::string_view name, std::string_view key) {
  for (MeshLevel level : {MeshLevel::coarse, MeshLevel::medium, MeshLevel::fine}) {
    if (name == level_name(level)) return level;
  }
  throw InputError(std::string(key) + ": expected coarse, medium or fine, found '" +
                   std::string(name) + "'");
}

std::string_view grid_name(GridKind kind) {
  switch (kind) {
    case GridKind::background:
      return "background";
    case GridKind::store:
      return "store";
    case GridKind::wing_alone:
      return "wing_alone";
    case GridKind::store_alone:
      return "store_alone";
  }
  return "unknown";
}

}  // namespace mtsflow::geometry
