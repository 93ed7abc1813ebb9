#include "io/case/problems.hpp"

#include <algorithm>
#include <utility>

#include "engine/core/error.hpp"

namespace mtsflow::io {

void Problems::add(SourcePos where, std::string message) {
  entries_.push_back({where, std::move(message)});
}

std::string Problems::format(std::string_view file) const {
  std::vector<const Entry*> sorted;
  for (const Entry& e : entries_) sorted.push_back(&e);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) {
    if (a->where.line != b->where.line) return a->where.line < b->where.line;
    return a->where.column < b->where.column;
  });
  std::string out;
  for (const Entry* e : sorted) {
    if (!out.empty()) out += '\n';
    out += file;
    if (e->where.line > 0) {
      out += ':' + std::to_string(e->where.line) + ':' + std::to_string(e->where.column);
    }
    out += ": " + e->message;
  }
  return out;
}

void Problems::throw_if_any(std::string_view file) const {
  if (!entries_.empty()) throw InputError(format(file));
}

}  // namespace mtsflow::io
