#pragma once
// Internal to io/hdf5: the CSV copy of a history.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/hdf5/history.hpp"

namespace mtsflow::io::detail {

/// An open CSV history file, appended to and flushed one row at a time. Failures: RunError.
class HistoryCsv {
 public:
  /// Creates (truncates) path and writes the header.
  static HistoryCsv create(const std::string& path, const std::vector<Column>& columns);
  /// Rewrites path with the header and data's rows (through path + ".tmp" and a rename), then
  /// keeps it open for appending.
  static HistoryCsv rewrite(const std::string& path, const HistoryData& data);

  void append(std::int64_t step, double time_s, std::span<const double> values);
  /// Closes now, reporting a failure as RunError.
  void close();

 private:
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  HistoryCsv(std::string path, std::FILE* file) : path_(std::move(path)), file_(file) {}
  void write(const std::string& text, bool flush);

  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
};

/// The CSV header line (with its newline) for columns.
std::string csv_header(const std::vector<Column>& columns);
/// One CSV row (with its newline); doubles with 17 significant digits.
std::string csv_row(std::int64_t step, double time_s, std::span<const double> values);

}  // namespace mtsflow::io::detail
