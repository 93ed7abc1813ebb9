#include "app/progress.hpp"

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace mtsflow::app {

std::string format_duration(double s) {
  if (s >= 3600) {
    const auto m = static_cast<long>(s / 60);
    return fmt::format("{} h {:02d} min", m / 60, m % 60);
  }
  if (s >= 60) {
    const auto t = static_cast<long>(s);
    return fmt::format("{} min {:02d} s", t / 60, t % 60);
  }
  return fmt::format("{:.1f} s", s);
}

Progress::Progress(std::string what, std::int64_t total, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      terminal_(isatty(STDOUT_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::update(std::int64_t done) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  const std::string line =
      fmt::format("{}: {}/{} {} ({:.0f} %), {:.3g} {}/s, ETA {}", what_, done, total_, unit_,
                  100.0 * static_cast<double>(done) / static_cast<double>(total_), rate, unit_,
                  format_duration(eta));
  if (terminal_) {
    if (now - last_print_ < std::chrono::milliseconds(100) && done < total_) return;
    std::fprintf(stdout, "\r%s\x1b[K", line.c_str());
    std::fflush(stdout);
    last_print_ = now;
    return;
  }
  const std::int64_t decile = total_ > 0 ? done * 10 / total_ : 10;
  if (decile > last_decile_ || now - last_print_ > std::chrono::seconds(30)) {
    spdlog::info("{}", line);
    last_decile_ = decile;
    last_print_ = now;
  }
}

void Progress::finish() {
  if (terminal_) std::fprintf(stdout, "\n");
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  spdlog::info("{}: {} {} in {}", what_, total_, unit_, format_duration(elapsed));
}

}  // namespace mtsflow::app
