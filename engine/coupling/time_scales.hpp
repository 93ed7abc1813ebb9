#pragma once
// The time scales of a run, written once (docs/theory/coupling.md):
//   ts  the ROM/CSD step (the structure's sub-step),
//   n   the number of ROM/CSD steps in one CFD step, an integer >= 1,
//   n ts the CFD/RBD step (the MTS large step; = ts for a run that is not sub-cycled),
// after an optional start-up of m fully coupled steps of ts'. Step k (k = 1..m + steps) leads
// from t_(k-1) to t_k; t_0 = 0 is the initial state:
//   t_k = k ts'                      for k <= m,
//   t_k = m ts' + (k - m) cfd_step   for k > m,
// products, never running sums, so that a single-rate run has t_k = k dt bit for bit.
#include <cstdint>
#include <string_view>

namespace mtsflow::coupling {

struct TimeScales {
  double cfd_step_s = 0.0;  ///< the CFD/RBD step (the MTS large step n ts, or the coupled step)
  double rom_step_s = 0.0;  ///< the ROM/CSD step ts (= cfd_step_s when not sub-cycled)
  int substeps = 1;         ///< n = cfd_step_s / rom_step_s, an integer >= 1
  std::int64_t startup_steps = 0;  ///< m, fully coupled steps of startup_step_s first (0: none)
  double startup_step_s = 0.0;     ///< ts' (0 when m = 0)
  std::int64_t steps = 0;          ///< CFD steps after the start-up
};

/// Builds and checks the time scales. InputError naming the key (`key_prefix` is the table the
/// keys step_s, rom_step_s, steps, startup_steps and startup_step_s belong to; "" for the top
/// level) when a step is not positive and finite, cfd_step_s / rom_step_s is not within 1e-9 of
/// an integer n >= 1, steps < 1, startup_steps < 0, or startup_step_s is not positive for m > 0
/// or not zero for m = 0.
TimeScales make_time_scales(double cfd_step_s, double rom_step_s, std::int64_t steps,
                            std::int64_t startup_steps, double startup_step_s,
                            std::string_view key_prefix);

/// A single-rate run: rom_step = cfd_step = step_s, n = 1, m = 0 (keys step_s and steps).
TimeScales single_rate(double step_s, std::int64_t steps);

/// One clock for the whole run: the step index k (0: the initial state) and its time.
struct Clock {
  std::int64_t step = 0;
  double time_s = 0.0;
  double step_s = 0.0;  ///< the step that led to time_s (0 at k = 0)
};

/// m + steps: the number of steps of the run.
std::int64_t total_steps(const TimeScales& scales);
/// t_k, k = 0..total_steps (std::out_of_range otherwise).
double time_after(const TimeScales& scales, std::int64_t k);
/// The size of step k (from t_(k-1) to t_k): ts' for k <= m, cfd_step_s after; 0 for k = 0.
double step_size(const TimeScales& scales, std::int64_t k);
/// {k, t_k, step_size(k)}.
Clock clock_at(const TimeScales& scales, std::int64_t k);

}  // namespace mtsflow::coupling
