#pragma once
// Scoped access to the Gmsh API. Gmsh is a process-wide, non-thread-safe singleton: a GmshSession
// holds a global mutex for its whole life, initialises Gmsh with fixed, quiet, single-threaded
// options on construction and finalises it on destruction. Sessions are not re-entrant: opening a
// second one on the same thread throws std::logic_error instead of dead-locking.
// gmsh::initialize also changes process state (locale from the environment, unlimited stack
// rlimit); the session restores both after gmsh::finalize.
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "engine/core/error.hpp"

namespace mtsflow::io {

class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// Errors Gmsh logged during this session ("Error: ..." lines), joined by "; "; empty if none.
  std::string logged_errors() const;

 private:
  struct ProcessState;
  std::unique_lock<std::mutex> lock_;
  std::unique_ptr<ProcessState> saved_;
};

/// Maps the exception in flight (call only inside a catch block) to InputError
/// "<context>: <Gmsh's message>" (plus Gmsh's last logged error where that differs). InputError and
/// RunError pass through unchanged.
[[noreturn]] void rethrow_gmsh_error(std::string_view context);

/// Runs `body` (Gmsh API calls); whatever Gmsh throws comes back as InputError naming `context`.
template <class F>
auto gmsh_guard(std::string_view context, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (...) {
    rethrow_gmsh_error(context);
  }
}

}  // namespace mtsflow::io
