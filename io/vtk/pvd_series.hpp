#pragma once
// A ParaView time series: the .pvd collection file that lists the snapshots of a run.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace mtsflow::io {

/// Collects (time, part, file) entries and writes them as a ParaView .pvd collection:
///   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian"><Collection>
///     <DataSet timestep="0.5" group="" part="0" file="flow_0001.vtu"/> ...
/// Times are printed with 17 significant digits, so they read back bit for bit. Each write()
/// replaces the whole file atomically, so ParaView can open the series at any moment of a run.
class PvdSeries {
 public:
  struct Entry {
    double time_s;
    int part;
    std::string file;  ///< relative to the .pvd's folder, '/'-separated
    std::string name;  ///< optional block name ("name" attribute), empty for none
  };

  explicit PvdSeries(std::filesystem::path pvd_path);

  /// Adds a data set. `file` is the path the data set was written to (absolute, or relative to the
  /// working folder like the .pvd path itself); it is stored relative to the .pvd's folder.
  /// Throws std::invalid_argument for a time that is not finite or a negative part.
  void add(double time_s, int part, const std::filesystem::path& file, std::string name = {});

  /// Writes every entry added so far to the .pvd path (via path + ".tmp" and a rename), creating
  /// missing parent folders. Throws RunError naming the file on failure.
  void write() const;

  const std::filesystem::path& path() const { return path_; }
  std::span<const Entry> entries() const { return entries_; }

 private:
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace mtsflow::io
