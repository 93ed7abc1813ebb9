#pragma once
// Internal to io/hdf5: RAII handles over HDF5 C identifiers and the one place where HDF5 failures
// become mtsflow exceptions. Include only from io/hdf5/*.cpp; no public header exposes HDF5.
#include <hdf5.h>

#include <string>
#include <string_view>
#include <utility>

namespace mtsflow::io::h5 {

/// H5S_ALL and H5S_UNLIMITED are old-style-cast macros; these are the same values.
inline constexpr hid_t all_space = 0;
inline constexpr hsize_t unlimited = ~hsize_t{0};

/// Native memory types (the HDF5 macros call H5open; wrapping them keeps call sites short).
inline hid_t native_double() {
  return H5T_NATIVE_DOUBLE;
}
inline hid_t native_int64() {
  return H5T_NATIVE_INT64;
}

/// Turns off HDF5's automatic printing of its error stack (once per thread; the stack is per thread
/// in the thread-safe build). Every entry point of this library calls it.
void silence_errors();

using Closer = herr_t (*)(hid_t);

/// An owned HDF5 identifier, closed by its closer (H5Fclose, H5Dclose, ...) when destroyed.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  /// Closes now and reports HDF5's status (closing a file writes what is still cached).
  herr_t close() {
    herr_t status = 0;
    if (id_ >= 0) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }
  void reset() noexcept { static_cast<void>(close()); }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// Which exception a failure becomes: reading a bad file is bad input, failing to write is a failed
/// run.
enum class Failure { input, run };

/// The file being worked on and what its failures mean. Messages read
/// "<what> '<file>': cannot <operation> (HDF5: <innermost HDF5 messages>)".
class Context {
 public:
  Context(std::string what, std::string file, Failure failure)
      : what_(std::move(what)), file_(std::move(file)), failure_(failure) {}

  const std::string& file() const { return file_; }
  Failure failure() const { return failure_; }
  /// The same file with another failure kind.
  Context as(Failure failure) const { return {what_, file_, failure}; }

  /// Throws InputError or RunError naming the file and the operation, with HDF5's own reason.
  [[noreturn]] void fail(std::string_view operation) const;
  /// As fail, without consulting the HDF5 error stack (for failures found by this library).
  [[noreturn]] void fail_plain(std::string_view message) const;
  /// Wraps id as a Handle or fails when it is negative.
  Handle own(hid_t id, Closer closer, std::string_view operation) const {
    if (id < 0) fail(operation);
    return {id, closer};
  }
  /// Fails when status is negative.
  void check(herr_t status, std::string_view operation) const {
    if (status < 0) fail(operation);
  }

 private:
  std::string what_;
  std::string file_;
  Failure failure_;
};

}  // namespace mtsflow::io::h5
