#pragma once
// Shared helpers of the structure tests: the AGARD 445.6 data, the 4-mode reference model, the
// store-weight load and a scratch folder below MTSFLOW_TEST_TMP.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.hpp"
#include "engine/structure/agard445.hpp"
#include "engine/structure/modal_model.hpp"
#include "io/modes/modes_csv.hpp"

namespace mtsflow::structure::test {

inline std::filesystem::path agard_modes_file() {
  return std::filesystem::path(MTSFLOW_SOURCE_DIR) / "data" / "agard445" / "modes_121node_dz.csv";
}

/// The reference model: the first mode_count AGARD modes, M = I, G = 0, K = diag(omega^2).
inline ModalModel agard_model(int mode_count = 4) {
  return make_modal_model(io::read_modes_csv(agard_modes_file(), mode_count),
                          agard445::generalized_stiffness, mode_count);
}

/// The store's weight, 4.124 kg * 9.80665 m/s^2, downward (-z).
inline constexpr double store_weight_n = 4.124 * 9.80665;

/// Attachment point: mid semi-span, mid-chord of the local chord (x = 0.636425 m, y = 0.381 m).
inline Vec3 store_attachment_m() {
  return agard445::planform.point_m(0.5 * agard445::planform.semi_span_m, 0.5);
}

inline std::filesystem::path scratch_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder = std::filesystem::path(MTSFLOW_TEST_TMP) /
                                       (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::filesystem::path write_file(const std::filesystem::path& path,
                                        const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// Runs f and returns the InputError's message; fails the test when nothing is thrown.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

/// A double as "%.6e" for RecordProperty.
inline std::string sci(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6e", value);
  return text;
}

/// Success when text contains part.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

}  // namespace mtsflow::structure::test

#define EXPECT_HAS_SUBSTR(text, part) EXPECT_TRUE(::mtsflow::structure::test::contains(text, part))
