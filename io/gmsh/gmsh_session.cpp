#include "io/gmsh/gmsh_session.hpp"

#include <gmsh.h>

#include <sys/resource.h>

#include <array>
#include <clocale>
#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mtsflow::io {
namespace {

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

thread_local bool t_in_session = false;

// Options fixed for every session: quiet (errors and warnings go to the logger only), errors thrown
// as exceptions, one thread, fixed random seed and algorithms so that the same input gives the same
// mesh bit for bit. General.Terminal and General.AbortOnError are reset by gmsh::initialize, so
// everything is set after it.
constexpr std::array<std::pair<const char*, double>, 13> fixed_options{{
    {"General.Terminal", 0},
    {"General.Verbosity", 2},
    {"General.AbortOnError", 2},
    {"General.NumThreads", 1},
    {"Mesh.MaxNumThreads1D", 1},
    {"Mesh.MaxNumThreads2D", 1},
    {"Mesh.MaxNumThreads3D", 1},
    {"Geometry.OCCParallel", 0},
    {"Mesh.RandomSeed", 1},
    {"Mesh.Algorithm", 6},
    {"Mesh.Algorithm3D", 1},
    {"Mesh.ElementOrder", 1},
    {"Mesh.Binary", 0},
}};

}  // namespace

// What gmsh::initialize changes in the process and the session puts back.
struct GmshSession::ProcessState {
  std::string locale;
  rlimit stack{};
  bool have_stack = false;

  ProcessState() {
    if (const char* l = std::setlocale(LC_ALL, nullptr)) locale = l;
    have_stack = getrlimit(RLIMIT_STACK, &stack) == 0;
  }
  void restore() const {
    if (!locale.empty()) std::setlocale(LC_ALL, locale.c_str());
    if (have_stack) setrlimit(RLIMIT_STACK, &stack);
  }
};

GmshSession::GmshSession() {
  if (t_in_session)
    throw std::logic_error("GmshSession: a Gmsh session is already open on this thread");
  lock_ = std::unique_lock(gmsh_mutex());
  saved_ = std::make_unique<ProcessState>();
  // argv keeps initialisation itself quiet and single-threaded; no user configuration files are
  // read.
  std::array<char*, 5> argv{const_cast<char*>("mtsflow"), const_cast<char*>("-v"),
                            const_cast<char*>("2"), const_cast<char*>("-nt"),
                            const_cast<char*>("1")};
  try {
    gmsh::initialize(static_cast<int>(argv.size()), argv.data(), false);
    for (const auto& [name, value] : fixed_options) gmsh::option::setNumber(name, value);
    gmsh::logger::start();
  } catch (...) {
    try {
      gmsh::finalize();
    } catch (...) {
    }
    saved_->restore();
    rethrow_gmsh_error("Gmsh initialisation");
  }
  t_in_session = true;
}

GmshSession::~GmshSession() {
  t_in_session = false;
  try {
    gmsh::logger::stop();
    gmsh::finalize();
  } catch (...) {
    // Nothing sensible to do while unwinding; Gmsh is left as it is.
  }
  saved_->restore();
}

std::string GmshSession::logged_errors() const {
  std::vector<std::string> log;
  gmsh::logger::get(log);
  std::string out;
  for (const auto& line : log) {
    if (line.rfind("Error", 0) != 0) continue;
    if (!out.empty()) out += "; ";
    out += line;
  }
  return out;
}

void rethrow_gmsh_error(std::string_view context) {
  std::string what;
  try {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const RunError&) {
    throw;
  } catch (const std::string& s) {  // Gmsh 4.8 throws the error text as std::string
    what = s;
  } catch (const char* s) {
    what = s ? s : "";
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "unknown Gmsh error";
  }
  std::string last;
  try {
    gmsh::logger::getLastError(last);
  } catch (...) {
  }
  std::string message = std::string(context) + ": " + what;
  if (!last.empty() && last != what) message += " (last Gmsh error: " + last + ")";
  throw InputError(message);
}

}  // namespace mtsflow::io
