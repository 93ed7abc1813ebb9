#include "engine/flow/flow_geometry.hpp"

#include <string>

#include "engine/core/error.hpp"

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

BoundaryKind parse_boundary_kind(std::string_view name, std::string_view key) {
  std::string accepted;
  for (BoundaryKind k : all_boundary_kinds) {
    if (name == boundary_kind_name(k)) return k;
    accepted += accepted.empty() ? "" : ", ";
    accepted += boundary_kind_name(k);
  }
  throw InputError(std::string(key) + ": unknown boundary kind '" + std::string(name) +
                   "', expected one of " + accepted);
}

}  // namespace mtsflow::flow
