#pragma once
// Shared by the command-line tests: run `mtsflow` with arguments and capture its output and exit
// code; a scratch folder per test.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace mtsflow::test {

namespace fs = std::filesystem;

/// Gmsh 4.8 (Debian) reports an AddressSanitizer bad-free inside its own fullMatrix::luSolve
/// (curve-surface intersection while meshing curved OpenCASCADE faces) when the mtsflow binary
/// is built with ASan; in-process Gmsh tests (tests/io_gmsh, tests/geometry) pass under ASan.
/// Command-line tests that mesh curved surfaces skip under ASan and run in the ci build.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool gmsh_curved_meshing_under_asan = true;
#else
inline constexpr bool gmsh_curved_meshing_under_asan = false;
#endif
#define MTSFLOW_SKIP_GMSH_UNDER_ASAN()                                                       \
  if (mtsflow::test::gmsh_curved_meshing_under_asan)                                         \
  GTEST_SKIP() << "Gmsh 4.8 curved-surface meshing reports a bad-free inside libgmsh under " \
                  "ASan (see tests/app/cli_support.hpp); covered by the ci build"

struct Result {
  int code;
  std::string output;
};

inline Result mtsflow(const std::string& args) {
  const std::string cmd = std::string(MTSFLOW_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(MTSFLOW_TEST_TMP) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace mtsflow::test
