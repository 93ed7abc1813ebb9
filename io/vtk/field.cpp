#include "io/vtk/field.hpp"

#include <stdexcept>

namespace mtsflow::io {

void validate_field(const Field& field, long long count, const std::string& where) {
  if (field.name.empty()) throw std::invalid_argument(where + ": a field has an empty name");
  if (field.components < 1) {
    throw std::invalid_argument(where + ": field '" + field.name + "' has " +
                                std::to_string(field.components) + " components, expected >= 1");
  }
  const long long expected = count * field.components;
  if (static_cast<long long>(field.values.size()) != expected) {
    throw std::invalid_argument(where + ": field '" + field.name + "' has " +
                                std::to_string(field.values.size()) + " values, expected " +
                                std::to_string(expected) + " (" + std::to_string(count) + " x " +
                                std::to_string(field.components) + ")");
  }
}

}  // namespace mtsflow::io
