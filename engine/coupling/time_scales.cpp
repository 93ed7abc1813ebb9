#include "engine/coupling/time_scales.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/core/error.hpp"

namespace mtsflow::coupling {
namespace {

std::string key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : fmt::format("{}.{}", prefix, name);
}

void require_step(double step_s, std::string_view prefix, std::string_view name) {
  if (!(step_s > 0.0) || !std::isfinite(step_s))
    throw InputError(fmt::format("key '{}': expected a positive, finite step, found {} s",
                                 key(prefix, name), step_s));
}

}  // namespace

TimeScales make_time_scales(double cfd_step_s, double rom_step_s, std::int64_t steps,
                            std::int64_t startup_steps, double startup_step_s,
                            std::string_view key_prefix) {
  require_step(cfd_step_s, key_prefix, "step_s");
  require_step(rom_step_s, key_prefix, "rom_step_s");
  const double ratio = cfd_step_s / rom_step_s;
  const double n = std::round(ratio);
  if (!(n >= 1.0) || !(std::abs(ratio - n) <= 1e-9) ||
      n > static_cast<double>(std::numeric_limits<int>::max()))
    throw InputError(fmt::format(
        "key '{}': expected a ROM/CSD step that divides the CFD step {} = {} s into a whole "
        "number n >= 1 of sub-steps, found {} s (n = {})",
        key(key_prefix, "rom_step_s"), key(key_prefix, "step_s"), cfd_step_s, rom_step_s, ratio));
  if (steps < 1)
    throw InputError(fmt::format("key '{}': expected at least 1 step, found {}",
                                 key(key_prefix, "steps"), steps));
  if (startup_steps < 0)
    throw InputError(fmt::format("key '{}': expected 0 or more start-up steps, found {}",
                                 key(key_prefix, "startup_steps"), startup_steps));
  if (startup_steps > 0) {
    require_step(startup_step_s, key_prefix, "startup_step_s");
  } else if (startup_step_s != 0.0) {
    throw InputError(fmt::format(
        "key '{}': expected no start-up step without start-up steps ({} "
        "= 0), found {} s",
        key(key_prefix, "startup_step_s"), key(key_prefix, "startup_steps"), startup_step_s));
  }
  if (steps > std::numeric_limits<std::int64_t>::max() - startup_steps)
    throw InputError(fmt::format("keys '{}' and '{}': too many steps",
                                 key(key_prefix, "startup_steps"), key(key_prefix, "steps")));
  return {cfd_step_s, rom_step_s, static_cast<int>(n), startup_steps, startup_step_s, steps};
}

TimeScales single_rate(double step_s, std::int64_t steps) {
  return make_time_scales(step_s, step_s, steps, 0, 0.0, "");
}

std::int64_t total_steps(const TimeScales& s) {
  return s.startup_steps + s.steps;
}

namespace {

void require_index(const TimeScales& s, std::int64_t k) {
  if (k < 0 || k > total_steps(s))
    throw std::out_of_range(fmt::format("time scales: step {} outside 0..{}", k, total_steps(s)));
}

}  // namespace

double time_after(const TimeScales& s, std::int64_t k) {
  require_index(s, k);
  if (k <= s.startup_steps) return static_cast<double>(k) * s.startup_step_s;
  if (s.startup_steps == 0) return static_cast<double>(k) * s.cfd_step_s;
  return static_cast<double>(s.startup_steps) * s.startup_step_s +
         static_cast<double>(k - s.startup_steps) * s.cfd_step_s;
}

double step_size(const TimeScales& s, std::int64_t k) {
  require_index(s, k);
  if (k == 0) return 0.0;
  return k <= s.startup_steps ? s.startup_step_s : s.cfd_step_s;
}

Clock clock_at(const TimeScales& s, std::int64_t k) {
  return {k, time_after(s, k), step_size(s, k)};
}

}  // namespace mtsflow::coupling
