#include "io/modes/modes_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.hpp"

namespace mtsflow::io {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

bool parse_double(std::string_view s, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size() && std::isfinite(value);
}

bool parse_int(std::string_view s, int& value) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

class Reader {
 public:
  Reader(const std::filesystem::path& file, int mode_count)
      : name_(file.string()), mode_count_(mode_count) {}

  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    std::string where = name_ + ":" + std::to_string(line);
    if (column > 0) where += ":" + std::to_string(column);
    throw InputError(where + ": " + what);
  }

  std::string column_name(int column) const {
    if (column <= static_cast<int>(header_.size())) return " (" + header_[column - 1] + ")";
    return "";
  }

  // Sets the field count from the header or first row and checks it holds enough modes.
  void set_layout(int line, std::size_t fields, bool header) {
    fields_ = fields;
    const int modes = static_cast<int>(fields) - 3;
    if (modes < mode_count_) {
      fail(line, 0,
           "missing mode data: " + std::to_string(mode_count_) + " modes requested, expected " +
               std::to_string(3 + mode_count_) + " columns (node, x_m, y_m, dz per mode), found " +
               std::to_string(fields) + (header ? " in the header" : " in the first row"));
    }
  }

  void row(int line, const std::vector<std::string_view>& fields) {
    if (fields.size() != fields_) {
      fail(line, 0,
           "wrong column count: expected " + std::to_string(fields_) + " columns, found " +
               std::to_string(fields.size()));
    }
    int id = 0;
    if (!parse_int(fields[0], id)) {
      fail(line, 1,
           "node id" + column_name(1) + ": expected an integer, found '" + std::string(fields[0]) +
               "'");
    }
    double values[2] = {0.0, 0.0};
    std::vector<double> dz(static_cast<std::size_t>(mode_count_));
    for (int c = 1; c < 3 + mode_count_; ++c) {
      double v = 0.0;
      if (!parse_double(fields[c], v)) {
        fail(line, c + 1,
             "value" + column_name(c + 1) + ": expected a finite number, found '" +
                 std::string(fields[c]) + "'");
      }
      (c < 3 ? values[c - 1] : dz[c - 3]) = v;
    }
    if (const auto [it, fresh] = id_lines_.emplace(id, line); !fresh) {
      fail(line, 1,
           "duplicated node: node " + std::to_string(id) + " is already given at line " +
               std::to_string(it->second));
    }
    if (const auto [it, fresh] = position_lines_.emplace(std::pair{values[0], values[1]}, line);
        !fresh) {
      fail(line, 2,
           "duplicated node: the position of node " + std::to_string(id) +
               " is already given at line " + std::to_string(it->second));
    }
    shapes_.node_ids.push_back(id);
    shapes_.nodes_m.push_back({values[0], values[1], 0.0});
    dz_.push_back(std::move(dz));
  }

  structure::ModeShapes read(std::istream& in) {
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      const std::string_view content = trim(text);
      if (content.empty() || content.front() == '#') continue;
      const auto fields = split(content);
      double probe = 0.0;
      if (fields_ == 0 && !parse_double(fields[0], probe)) {
        header_.assign(fields.begin(), fields.end());
        set_layout(line, fields.size(), true);
        continue;
      }
      if (fields_ == 0) set_layout(line, fields.size(), false);
      row(line, fields);
    }
    if (in.bad()) fail(line, 0, "read error");
    if (dz_.empty()) fail(line, 0, "expected rows of mode data, found none");
    shapes_.dz.resize(static_cast<Eigen::Index>(dz_.size()), mode_count_);
    for (std::size_t r = 0; r < dz_.size(); ++r) {
      for (int m = 0; m < mode_count_; ++m) {
        shapes_.dz(static_cast<Eigen::Index>(r), m) = dz_[r][static_cast<std::size_t>(m)];
      }
    }
    return std::move(shapes_);
  }

 private:
  std::string name_;
  int mode_count_;
  std::size_t fields_ = 0;
  std::vector<std::string> header_;
  std::map<int, int> id_lines_;
  std::map<std::pair<double, double>, int> position_lines_;
  structure::ModeShapes shapes_;
  std::vector<std::vector<double>> dz_;
};

}  // namespace

structure::ModeShapes read_modes_csv(const std::filesystem::path& file, int mode_count) {
  if (mode_count < 1) {
    throw InputError(file.string() + ": expected at least 1 mode to read, " +
                     std::to_string(mode_count) + " requested");
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the mode data file (missing?)");
  return Reader(file, mode_count).read(in);
}

}  // namespace mtsflow::io
