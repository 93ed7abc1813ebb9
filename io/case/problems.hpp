#pragma once
// Problems found in an input file, collected so that one InputError lists all of them, each as
// `FILE:LINE:COL: message` on its own line.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mtsflow::io {

/// A position in an input file, 1-based; line 0 means unknown.
struct SourcePos {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

class Problems {
 public:
  void add(SourcePos where, std::string message);
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  /// One line per problem, ordered by position (ties keep the order they were found in).
  std::string format(std::string_view file) const;
  /// Throws InputError carrying format(file) when any problem was added.
  void throw_if_any(std::string_view file) const;

 private:
  struct Entry {
    SourcePos where;
    std::string message;
  };
  std::vector<Entry> entries_;
};

}  // namespace mtsflow::io
