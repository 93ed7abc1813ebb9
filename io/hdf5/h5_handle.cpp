#include "io/hdf5/h5_handle.hpp"

#include <vector>

#include "engine/core/error.hpp"

namespace mtsflow::io::h5 {
namespace {

herr_t collect_message(unsigned /*n*/, const H5E_error2_t* error, void* data) {
  auto* messages = static_cast<std::vector<std::string>*>(data);
  try {
    messages->emplace_back(error->desc != nullptr ? error->desc : "");
  } catch (...) {
    return -1;
  }
  return 0;
}

// The outermost (API) and innermost (cause) messages of the current HDF5 error stack, then clears
// it.
std::string take_hdf5_reason() {
  std::vector<std::string> messages;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_message, &messages);
  H5Eclear2(H5E_DEFAULT);
  if (messages.empty()) return {};
  if (messages.size() == 1) return messages.front();
  return messages.front() + "; " + messages.back();
}

}  // namespace

void silence_errors() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

void Context::fail(std::string_view operation) const {
  std::string reason = take_hdf5_reason();
  std::string message = "cannot " + std::string(operation);
  if (!reason.empty()) message += " (HDF5: " + reason + ")";
  fail_plain(message);
}

void Context::fail_plain(std::string_view message) const {
  std::string text = what_ + " '" + file_ + "': " + std::string(message);
  if (failure_ == Failure::input) throw InputError(text);
  throw RunError(text);
}

}  // namespace mtsflow::io::h5
