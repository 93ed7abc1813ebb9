#pragma once
// Time histories (one row per physical step) in HDF5, with a CSV copy beside them.
//
// File layout (mtsflow_history_version 1):
//   /            attributes mtsflow_history_version (int64), mtsflow_version (string)
//   /step        int64, one entry per row
//   /time_s      float64, attribute unit = "s"
//   /columns/<name>  float64 per column, attribute unit; the group keeps creation order, which is
//                    the column order
// Every dataset is 1-D, chunked, with an unlimited maximum size. The row count is the length of
// /step, which append extends last, so a row is complete once /step holds it.
//
// The CSV copy is the same path with the extension .csv: a header "step,time_s,name [unit],..."
// ("name" alone when the unit is empty) and one line per row, doubles printed with 17 significant
// digits (like %.17g, but independent of the C locale) so that they read back bit-exactly.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mtsflow::io {

/// One history column: a name (unique, non-empty, no '/', ',' '"' or control characters, not
/// "step" or "time_s") and its unit (free text without control characters; may be empty).
struct Column {
  std::string name;
  std::string unit;
  bool operator==(const Column&) const = default;
};

/// A history read back whole.
struct HistoryData {
  std::vector<Column> columns;
  std::vector<std::int64_t> step;           ///< one per row
  std::vector<double> time_s;               ///< one per row
  std::vector<std::vector<double>> values;  ///< values[column][row]

  std::size_t rows() const { return step.size(); }
  /// The values of the named column; std::out_of_range when there is none.
  const std::vector<double>& column(std::string_view name) const;
};

/// An open history file being appended to. Move-only; closes the file when destroyed.
/// Not safe for concurrent use from several threads.
class History {
 public:
  /// Creates path (replacing any file there, creating missing folders) and its CSV copy.
  /// Invalid or duplicate column names: std::invalid_argument naming the column.
  /// Write failures: RunError naming the file.
  static History create(const std::string& path, std::vector<Column> columns);

  /// Reopens an existing history to continue a run restarted from the checkpoint of step
  /// truncate_after_step: keeps the rows before the first row whose step is greater (also in the
  /// CSV copy, which is rewritten from the HDF5 rows) and appends after them.
  /// A missing, non-HDF5 or malformed file: InputError naming it; write failures: RunError.
  static History open_append(const std::string& path, std::int64_t truncate_after_step);
  /// As above, and the file's columns (names and units, in order) must equal expected, else
  /// InputError naming the first difference.
  static History open_append(const std::string& path, const std::vector<Column>& expected,
                             std::int64_t truncate_after_step);

  History(History&&) noexcept;
  History& operator=(History&&) noexcept;
  ~History();

  /// Appends one row: values in column order. Steps must increase strictly. Wrong value count or
  /// a step not after the last: std::invalid_argument. The row is flushed from HDF5's caches and
  /// to the CSV copy before returning. Write failures: RunError naming the file; the history then
  /// refuses further appends.
  void append(std::int64_t step, double time_s, std::span<const double> values);

  /// Closes both files now, reporting failures as RunError (the destructor ignores them).
  void close();

  const std::vector<Column>& columns() const;
  std::size_t rows() const;
  const std::string& path() const;
  const std::string& csv_path() const;

 private:
  struct Impl;
  explicit History(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Reads a whole history. A missing, non-HDF5 or malformed file (missing dataset or attribute):
/// InputError naming the file and the object.
HistoryData read_history(const std::string& path);

/// The CSV copy's path for a history path (the extension replaced by .csv).
std::string history_csv_path(const std::string& path);

}  // namespace mtsflow::io
