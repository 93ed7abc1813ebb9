#pragma once
// Progress of long work: a live line with rate and ETA when stdout is a terminal, plain log lines
// at every tenth of the work (and at least every 30 s) when it is not.
#include <chrono>
#include <cstdint>
#include <string>

namespace mtsflow::app {

class Progress {
 public:
  Progress(std::string what, std::int64_t total, std::string unit);
  /// Reports that `done` of the total units are finished.
  void update(std::int64_t done);
  /// Ends the live line and logs the total time.
  void finish();

 private:
  std::string what_, unit_;
  std::int64_t total_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::int64_t last_decile_ = 0;
};

/// "1 h 02 min", "3 min 05 s", "12.3 s".
std::string format_duration(double seconds);

}  // namespace mtsflow::app
