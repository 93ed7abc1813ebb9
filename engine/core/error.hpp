#pragma once
// Error kinds shared by every module. The command line maps them to exit codes:
// InputError -> 1 (bad input, nothing was run), RunError -> 2 (the run failed).
#include <stdexcept>
#include <string>

namespace mtsflow {

/// Bad input: a case file, mesh or parameter that cannot be used. The message names the file,
/// line or key, what was expected and what was found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// A run that started but failed: divergence, an I/O error while writing results.
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mtsflow
