#include "io/hdf5/history_csv.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/core/error.hpp"

namespace mtsflow::io::detail {
namespace {

// RFC 4180 quoting, only where a field needs it.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

void append_double(std::string& line, double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
  line.append(buffer, result.ptr);
}

std::FILE* open_or_throw(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr)
    throw RunError("history CSV '" + path + "': cannot create file: " + std::strerror(errno));
  return file;
}

}  // namespace

std::string csv_header(const std::vector<Column>& columns) {
  std::string line = "step,time_s";
  for (const Column& column : columns) {
    line += ',';
    line += csv_field(column.unit.empty() ? column.name : column.name + " [" + column.unit + "]");
  }
  return line + '\n';
}

std::string csv_row(std::int64_t step, double time_s, std::span<const double> values) {
  std::string line = std::to_string(step);
  line += ',';
  append_double(line, time_s);
  for (double value : values) {
    line += ',';
    append_double(line, value);
  }
  return line + '\n';
}

HistoryCsv HistoryCsv::create(const std::string& path, const std::vector<Column>& columns) {
  HistoryCsv csv(path, open_or_throw(path));
  csv.write(csv_header(columns), true);
  return csv;
}

HistoryCsv HistoryCsv::rewrite(const std::string& path, const HistoryData& data) {
  const std::string tmp_path = path + ".tmp";
  try {
    HistoryCsv tmp(tmp_path, open_or_throw(tmp_path));
    tmp.write(csv_header(data.columns), false);
    std::vector<double> row(data.columns.size());
    for (std::size_t r = 0; r < data.rows(); ++r) {
      for (std::size_t c = 0; c < row.size(); ++c) row[c] = data.values[c][r];
      tmp.write(csv_row(data.step[r], data.time_s[r], row), false);
    }
    tmp.close();
    std::error_code error;
    std::filesystem::rename(tmp_path, path, error);
    if (error)
      throw RunError("history CSV '" + path + "': cannot rename '" + tmp_path +
                     "' onto it: " + error.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp_path, ignored);
    throw;
  }
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr)
    throw RunError("history CSV '" + path + "': cannot reopen file: " + std::strerror(errno));
  return HistoryCsv(path, file);
}

void HistoryCsv::append(std::int64_t step, double time_s, std::span<const double> values) {
  write(csv_row(step, time_s, values), true);
}

void HistoryCsv::write(const std::string& text, bool flush) {
  if (!file_) throw RunError("history CSV '" + path_ + "': file is closed");
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size() ||
      (flush && std::fflush(file_.get()) != 0))
    throw RunError("history CSV '" + path_ + "': cannot write: " + std::strerror(errno));
}

void HistoryCsv::close() {
  if (!file_) return;
  const int status = std::fclose(file_.release());
  if (status != 0)
    throw RunError("history CSV '" + path_ + "': cannot close: " + std::strerror(errno));
}

}  // namespace mtsflow::io::detail
