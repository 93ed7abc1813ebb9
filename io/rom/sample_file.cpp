#include "io/rom/sample_file.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "engine/core/error.hpp"
#include "io/hdf5/history.hpp"

namespace mtsflow::io {
namespace {

constexpr const char* xi_unit = "kg^0.5";
constexpr const char* fa_unit = "N m kg^-0.5";

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string strip(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  return s.substr(b);
}

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sample file");
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty sample file (expected a header)");
  for (const std::string& h : split(line)) {
    const std::string name = strip(h);
    t.names.push_back(strip(name.substr(0, name.find(" ["))));
  }
  t.columns.resize(t.names.size());
  for (long number = 2; std::getline(in, line); ++number) {
    if (strip(line).empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.names.size()) {
      throw InputError(fmt::format("{}:{}: expected {} fields (as in the header), found {}", path,
                                   number, t.names.size(), fields.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string f = strip(fields[c]);
      double v = 0.0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
        throw InputError(fmt::format("{}:{}: column '{}': expected a number, found '{}'", path,
                                     number, t.names[c], f));
      }
      t.columns[c].push_back(v);
    }
  }
  return t;
}

Table read_h5(const std::string& path) {
  const HistoryData h = read_history(path);
  Table t;
  t.names.push_back("time_s");
  t.columns.push_back(h.time_s);
  for (std::size_t c = 0; c < h.columns.size(); ++c) {
    t.names.push_back(h.columns[c].name);
    t.columns.push_back(h.values[c]);
  }
  return t;
}

std::optional<std::size_t> find(const Table& t, const std::string& name) {
  for (std::size_t c = 0; c < t.names.size(); ++c)
    if (t.names[c] == name) return c;
  return std::nullopt;
}

/// Columns prefix_1, prefix_2, ... as a matrix; stops at the first missing index and refuses a
/// later one (a gap).
Eigen::MatrixXd numbered(const Table& t, const std::string& prefix, const std::string& path) {
  std::vector<std::size_t> cols;
  while (const auto c = find(t, fmt::format("{}_{}", prefix, cols.size() + 1))) cols.push_back(*c);
  for (const std::string& name : t.names) {
    if (name.rfind(prefix + "_", 0) != 0) continue;
    const std::string index = name.substr(prefix.size() + 1);
    int j = 0;
    const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), j);
    if (ec == std::errc() && end == index.data() + index.size() &&
        j > static_cast<int>(cols.size())) {
      throw InputError(fmt::format("{}: column '{}' found but '{}_{}' is missing", path, name,
                                   prefix, cols.size() + 1));
    }
  }
  const std::size_t rows = t.columns.empty() ? 0 : t.columns.front().size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j)
    for (std::size_t i = 0; i < rows; ++i)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = t.columns[cols[j]][i];
  return m;
}

}  // namespace

void write_samples(const std::string& path, const rom::Samples& s) {
  std::vector<Column> columns;
  for (Eigen::Index j = 0; j < s.u.cols(); ++j)
    columns.push_back({fmt::format("xi_{}", j + 1), xi_unit});
  for (Eigen::Index j = 0; j < s.y.cols(); ++j)
    columns.push_back({fmt::format("fa_{}", j + 1), fa_unit});
  History h = History::create(path, columns);
  std::vector<double> row(columns.size());
  for (Eigen::Index k = 0; k < s.u.rows(); ++k) {
    std::size_t c = 0;
    for (Eigen::Index j = 0; j < s.u.cols(); ++j) row[c++] = s.u(k, j);
    for (Eigen::Index j = 0; j < s.y.cols(); ++j) row[c++] = s.y(k, j);
    h.append(k, static_cast<double>(k) * s.time_step_s, row);
  }
  h.close();
}

rom::Samples read_samples(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": sample file not found");
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".csv" && ext != ".h5")
    throw InputError(path + ": expected a sample file ending in .h5 or .csv, found '" + ext + "'");
  const Table t = ext == ".csv" ? read_csv(path) : read_h5(path);
  const auto time = find(t, "time_s");
  if (!time) throw InputError(path + ": no 'time_s' column");
  rom::Samples s;
  s.name = path;
  s.u = numbered(t, "xi", path);
  s.y = numbered(t, "fa", path);
  if (s.u.cols() == 0) throw InputError(path + ": no input column 'xi_1'");
  const std::vector<double>& times = t.columns[*time];
  if (times.size() < 2)
    throw InputError(
        fmt::format("{}: expected at least 2 time levels, found {}", path, times.size()));
  s.time_step_s = times[1] - times[0];
  for (std::size_t k = 1; k < times.size(); ++k) {
    const double dt = times[k] - times[k - 1];
    if (!(std::abs(dt - s.time_step_s) <= 1e-6 * std::abs(s.time_step_s))) {
      throw InputError(
          fmt::format("{}: time levels must be uniformly spaced: step {} -> {} is "
                      "{:.9g} s, the first is {:.9g} s",
                      path, k - 1, k, dt, s.time_step_s));
    }
  }
  rom::validate_samples(s);
  return s;
}

}  // namespace mtsflow::io
