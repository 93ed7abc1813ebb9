#pragma once
// A named array of doubles attached to the points or cells of a written data set.
#include <span>
#include <string>

namespace mtsflow::io {

/// A view of `count * components` doubles, tuple-major: values[i * components + k] is component k
/// of entity i. The writer copies the values; the span need only live for the call.
struct Field {
  std::string name;
  int components = 1;
  std::span<const double> values;
};

/// Throws std::invalid_argument naming the field when its name is empty, its component count is
/// not positive or its size is not `count * components`. `where` starts the message and says what
/// the field belongs to, e.g. "write_vtu point fields".
void validate_field(const Field& field, long long count, const std::string& where);

}  // namespace mtsflow::io
