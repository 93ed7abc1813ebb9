#include "engine/flow/flow_geometry.hpp"

namespace mtsflow::flow {

std::string_view boundary_kind_name(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::farfield:
      return "farfield";
    case BoundaryKind::slip_wall:
      return "slip_wall";
    case BoundaryKind::symmetry:
      return "symmetry";
    case BoundaryKind::interface:
      return "interface";
  }
  return "?";
}

}  // namespace mtsflow::flow
