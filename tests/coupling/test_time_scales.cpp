// The time scales of a run: checks, the sub-step count n, and times as products.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "engine/core/error.hpp"
#include "engine/coupling/time_scales.hpp"

namespace mtsflow::coupling {
namespace {

std::string error_of(double cfd, double rom, std::int64_t steps, std::int64_t m, double ts1,
                     std::string_view prefix = "coupling") {
  try {
    make_time_scales(cfd, rom, steps, m, ts1, prefix);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(TimeScales, SingleRateTimesAreProductsBitForBit) {
  const double dt = 0.1;  // not a binary fraction: a running sum drifts from k * dt
  const TimeScales s = single_rate(dt, 1000);
  EXPECT_EQ(s.substeps, 1);
  EXPECT_EQ(s.rom_step_s, dt);
  EXPECT_EQ(s.startup_steps, 0);
  EXPECT_EQ(s.startup_step_s, 0.0);
  EXPECT_EQ(total_steps(s), 1000);
  double sum = 0.0;
  bool drifted = false;
  for (std::int64_t k = 0; k <= total_steps(s); ++k) {
    EXPECT_EQ(time_after(s, k), static_cast<double>(k) * dt) << k;
    drifted = drifted || sum != static_cast<double>(k) * dt;
    sum += dt;
  }
  EXPECT_TRUE(drifted);  // the test would not tell a sum from a product otherwise
  EXPECT_EQ(step_size(s, 0), 0.0);
  EXPECT_EQ(step_size(s, 1), dt);
  EXPECT_EQ(step_size(s, 1000), dt);
  const Clock c = clock_at(s, 7);
  EXPECT_EQ(c.step, 7);
  EXPECT_EQ(c.time_s, 7.0 * dt);
  EXPECT_EQ(c.step_s, dt);
}

TEST(TimeScales, SubCyclingAndStartUp) {
  // n = 10 ROM steps of 1e-4 s per CFD step; 5 coupled start-up steps of 2e-5 s first.
  const TimeScales s = make_time_scales(1e-3, 1e-4, 40, 5, 2e-5, "coupling");
  EXPECT_EQ(s.substeps, 10);
  EXPECT_EQ(total_steps(s), 45);
  EXPECT_EQ(time_after(s, 0), 0.0);
  EXPECT_EQ(time_after(s, 3), 3.0 * 2e-5);
  EXPECT_EQ(time_after(s, 5), 5.0 * 2e-5);
  EXPECT_EQ(time_after(s, 6), 5.0 * 2e-5 + 1e-3);
  EXPECT_EQ(time_after(s, 45), 5.0 * 2e-5 + 40.0 * 1e-3);
  EXPECT_EQ(step_size(s, 5), 2e-5);
  EXPECT_EQ(step_size(s, 6), 1e-3);
  for (std::int64_t k = 1; k <= total_steps(s); ++k)
    EXPECT_NEAR(time_after(s, k) - time_after(s, k - 1), step_size(s, k), 1e-15) << k;
  EXPECT_THROW(time_after(s, 46), std::out_of_range);
  EXPECT_THROW(step_size(s, -1), std::out_of_range);
  // A ratio within 1e-9 of an integer counts as that integer (0.3 / 0.1 = 2.9999999999999996).
  EXPECT_EQ(make_time_scales(0.3, 0.1, 1, 0, 0.0, "").substeps, 3);
}

TEST(TimeScales, ErrorsNameTheKeys) {
  EXPECT_TRUE(contains(error_of(1e-3, 3e-4, 10, 0, 0.0),
                       "key 'coupling.rom_step_s': expected a ROM/CSD step that divides the CFD "
                       "step coupling.step_s = 0.001 s into a whole number n >= 1"));
  EXPECT_TRUE(contains(error_of(1e-4, 1e-3, 10, 0, 0.0), "key 'coupling.rom_step_s'"));
  EXPECT_TRUE(contains(error_of(0.0, 1e-3, 10, 0, 0.0),
                       "key 'coupling.step_s': expected a positive, finite step, found 0 s"));
  EXPECT_TRUE(contains(error_of(1e-3, -1e-3, 10, 0, 0.0), "key 'coupling.rom_step_s'"));
  EXPECT_TRUE(contains(error_of(1e-3, 1e-3, 0, 0, 0.0),
                       "key 'coupling.steps': expected at least 1 step, found 0"));
  EXPECT_TRUE(contains(error_of(1e-3, 1e-3, 10, -1, 0.0), "key 'coupling.startup_steps'"));
  EXPECT_TRUE(contains(error_of(1e-3, 1e-3, 10, 2, 0.0),
                       "key 'coupling.startup_step_s': expected a positive, finite step"));
  EXPECT_TRUE(contains(error_of(1e-3, 1e-3, 10, 0, 1e-5),
                       "key 'coupling.startup_step_s': expected no start-up step without "
                       "start-up steps (coupling.startup_steps = 0), found 1e-05 s"));
  EXPECT_TRUE(contains(error_of(1e-3, 1e-3, 0, 0, 0.0, ""), "key 'steps'"));
  EXPECT_THROW(single_rate(-1.0, 10), InputError);
}

}  // namespace
}  // namespace mtsflow::coupling
