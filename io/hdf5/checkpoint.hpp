#pragma once
// Checkpoints: named arrays of doubles and 64-bit integers and named strings, stored bit-exactly.
//
// File layout (mtsflow_checkpoint_version 1):
//   /            attributes mtsflow_checkpoint_version (int64), mtsflow_version (string)
//   /reals/<name>     float64, 1-D (possibly empty)
//   /integers/<name>  int64, 1-D (possibly empty)
//   /strings/<name>   fixed-length string of exactly the bytes (NULs kept); "" has a null dataspace
// A name may contain '/' to form groups: reals["flow/density"] is the dataset /reals/flow/density.
// Components must be non-empty and not "." or ".."; within one
// kind a name cannot also be a group of another ("a" and "a/b").
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mtsflow::io {

struct CheckpointData {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> strings;
  bool operator==(const CheckpointData&) const = default;  // NaN != NaN: compare bits in tests
};

/// Test hook: called after each dataset is written into the temporary file, with its path in the
/// file ("reals/flow/density"). An exception thrown from it aborts the write as a failure would.
struct CheckpointWriteHooks {
  std::function<void(const std::string& dataset)> after_dataset;
};

/// Writes data to path + ".tmp", flushes it to disk (fsync), then renames it onto path, so that a
/// crash or failure at any point leaves the previous checkpoint at path intact; on failure the
/// temporary file is removed. Invalid names: std::invalid_argument naming them (nothing written).
/// Write failures: RunError naming the file; exceptions from hooks propagate unchanged.
void write_checkpoint(const std::string& path, const CheckpointData& data,
                      const CheckpointWriteHooks& hooks = {});

/// Reads a whole checkpoint back. A missing file, one that is not HDF5 or not a checkpoint, or a
/// missing group: InputError naming the file (and the group or dataset).
CheckpointData read_checkpoint(const std::string& path);

}  // namespace mtsflow::io
