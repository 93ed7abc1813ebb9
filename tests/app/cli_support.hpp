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
