#include "io/geometry/section_table.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string_view>

#include "engine/core/error.hpp"

namespace mtsflow::geometry {
namespace {

std::string where(const std::filesystem::path& file, int line) {
  return file.string() + ":" + std::to_string(line);
}

double parse_number(std::string_view text, const std::filesystem::path& file, int line) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  std::string s(text);
  std::istringstream in(s);
  double value = 0.0;
  in >> value;
  if (s.empty() || in.fail() || !in.eof()) {
    throw InputError(where(file, line) + ": expected a number, found '" + s + "'");
  }
  return value;
}

}  // namespace

std::string read_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SectionTable read_section_table(const std::filesystem::path& file) {
  std::istringstream in(read_file_bytes(file));
  SectionTable table;
  table.source = file.string();
  std::string text;
  int line = 0;
  bool header_seen = false;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#' || text == "\r") continue;
    if (!header_seen) {  // the column names
      header_seen = true;
      continue;
    }
    const auto comma = text.find(',');
    if (comma == std::string::npos) {
      throw InputError(where(file, line) + ": expected 'x_over_c_percent,half_thickness_percent'");
    }
    const double x = parse_number(std::string_view(text).substr(0, comma), file, line) / 100.0;
    const double t = parse_number(std::string_view(text).substr(comma + 1), file, line) / 100.0;
    if (table.x_over_c.empty() ? x != 0.0 : !(x > table.x_over_c.back())) {
      throw InputError(where(file, line) +
                       ": x/c must start at 0 and increase strictly from row to row");
    }
    if (!(t >= 0.0 && t < 0.5)) {
      throw InputError(where(file, line) + ": half thickness must be in [0, 50) percent");
    }
    table.x_over_c.push_back(x);
    table.half_thickness_over_c.push_back(t);
  }
  if (table.x_over_c.size() < 5) {
    throw InputError(file.string() + ": expected at least 5 rows of x/c, z/c (found " +
                     std::to_string(table.x_over_c.size()) + ")");
  }
  if (table.x_over_c.back() != 1.0 || table.half_thickness_over_c.back() != 0.0 ||
      table.half_thickness_over_c.front() != 0.0) {
    throw InputError(file.string() +
                     ": the section must run from x/c = 0 to 100 with zero thickness at both "
                     "ends (closed trailing edge)");
  }
  return table;
}

double half_thickness(const SectionTable& section, double xi) {
  const auto& x = section.x_over_c;
  const auto& t = section.half_thickness_over_c;
  xi = std::clamp(xi, 0.0, 1.0);
  const auto it = std::upper_bound(x.begin(), x.end(), xi);
  if (it == x.end()) return t.back();
  const auto k = static_cast<std::size_t>(it - x.begin());
  const double w = (xi - x[k - 1]) / (x[k] - x[k - 1]);
  return t[k - 1] + w * (t[k] - t[k - 1]);
}

std::size_t max_thickness_row(const SectionTable& section) {
  const auto& t = section.half_thickness_over_c;
  return static_cast<std::size_t>(std::max_element(t.begin(), t.end()) - t.begin());
}

}  // namespace mtsflow::geometry
