// `mtsflow rom`: the whole workflow on cases/agard445-rom (signal, train, check, flutter), whose
// forces come from a known lag model: the identified ROM must reproduce the model's forces on the
// disjoint verifying samples and its flutter point. Bad input exits 1 with the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"
#include "io/rom/rom_file.hpp"

namespace {

namespace fs = std::filesystem;
using mtsflow::test::mtsflow;
using mtsflow::test::scratch;

const std::string source_dir = MTSFLOW_SOURCE_DIR;
const std::string rom_case = source_dir + "/cases/agard445-rom/case.toml";

/// The number after `label` in text (the first occurrence), or NaN.
double number_after(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + label.size()));
}

/// Replaces the first occurrence of `what` (which must be there) in text.
std::string replaced(std::string text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return at == std::string::npos ? text : text.replace(at, what.size(), by);
}

/// Each test runs signal and train in its own folder (ctest runs tests in parallel processes).
class RomWorkflow : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = scratch(std::string("rom_") +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    signal_ = mtsflow("--output " + out_.string() + " rom signal " + rom_case);
    train_ = mtsflow("--output " + out_.string() + " rom train " + rom_case);
  }
  fs::path out_;
  mtsflow::test::Result signal_, train_;
};

TEST_F(RomWorkflow, SignalWritesSamplesAndSpectrum) {
  ASSERT_EQ(signal_.code, 0) << signal_.output;
  for (const char* f : {"training_samples.h5", "training_samples.csv", "verifying_samples.h5",
                        "verifying_samples.csv", "training_spectrum.csv"})
    EXPECT_TRUE(fs::exists(out_ / "rom" / f)) << f;
  EXPECT_NE(signal_.output.find("unit pulse 25 steps"), std::string::npos) << signal_.output;
  EXPECT_GT(number_after(signal_.output, "mode 4: amplitude 1e-06, spectral energy "), 50.0);
}

TEST_F(RomWorkflow, TrainPicksTheModelOrdersAndWritesTheRom) {
  ASSERT_EQ(train_.code, 0) << train_.output;
  // The lag model sampled under zero-order hold is exactly ARX(1, 2) (docs/theory/rom.md).
  EXPECT_NE(train_.output.find("ROM na = 1, nb = 2"), std::string::npos) << train_.output;
  const mtsflow::rom::RomRecord r = mtsflow::io::read_rom((out_ / "rom" / "rom.h5").string());
  EXPECT_EQ(r.model.orders.na, 1);
  EXPECT_EQ(r.model.orders.nb, 2);
  EXPECT_EQ(r.condition.mach, 0.96);
  EXPECT_EQ(r.condition.dynamic_pressure_pa, 3000.0);
  EXPECT_LT(r.verifying_error, 1e-10);
  EXPECT_TRUE(fs::exists(out_ / "rom" / "order_search.csv"));
  // The lag rates come back as the poles of the identified model.
  EXPECT_NE(train_.output.find(": -250 -300 -350 -400"), std::string::npos) << train_.output;
}

TEST_F(RomWorkflow, CheckOnDisjointSamplesIsExactForTheKnownModel) {
  ASSERT_EQ(train_.code, 0) << train_.output;
  const auto r = mtsflow("rom check " + (out_ / "rom" / "rom.h5").string() + " " +
                         (out_ / "rom" / "verifying_samples.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LT(number_after(r.output, "all forces: relative RMS error "), 1e-10) << r.output;
  EXPECT_TRUE(fs::exists(out_ / "rom" / "check_verifying_samples.csv"));
  EXPECT_EQ(r.output.find("not a verification"), std::string::npos);
  const auto own = mtsflow("rom check " + (out_ / "rom" / "rom.h5").string() + " " +
                           (out_ / "rom" / "training_samples.h5").string());
  EXPECT_NE(own.output.find("is the ROM's own training data"), std::string::npos) << own.output;
}

TEST_F(RomWorkflow, FlutterMatchesTheReferenceModel) {
  ASSERT_EQ(train_.code, 0) << train_.output;
  const auto r = mtsflow("--output " + out_.string() + " rom flutter " +
                         (out_ / "rom" / "rom.h5").string() + " " + rom_case);
  ASSERT_EQ(r.code, 0) << r.output;
  const double q_rom = number_after(r.output, "flutter: q_f = ");
  const double q_exact = number_after(r.output, "(exact, continuous): q_f = ");
  EXPECT_NEAR(q_rom, q_exact, 1e-5 * q_exact) << r.output;
  EXPECT_GT(q_exact, 1000.0);
  EXPECT_LT(q_exact, 6000.0);
  EXPECT_TRUE(fs::exists(out_ / "rom" / "flutter.csv"));
}

TEST_F(RomWorkflow, RefusesARomThatDoesNotFitTheCase) {
  ASSERT_EQ(train_.code, 0) << train_.output;
  const fs::path dir = scratch("rom_mismatch");
  std::ifstream in(rom_case);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = replaced(text, "../../data", source_dir + "/data");
  const std::string rom = (out_ / "rom" / "rom.h5").string();
  std::ofstream(dir / "ts.toml") << replaced(text, "time_step_s = 1.0e-4", "time_step_s = 2.0e-4");
  auto r = mtsflow("rom flutter " + rom + " " + (dir / "ts.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("trained at time step 0.0001 s"), std::string::npos) << r.output;
  std::ofstream(dir / "mach.toml") << replaced(text, "mach = 0.96", "mach = 0.9");
  r = mtsflow("rom flutter " + rom + " " + (dir / "mach.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("trained at Mach 0.96, but the case's rom.mach is 0.9"),
            std::string::npos)
      << r.output;
}

TEST(RomCli, BadCaseTablesAreNamed) {
  const fs::path dir = scratch("rom_bad_case");
  std::ofstream(dir / "case.toml") << R"([case]
name = "bad-rom"
[time]
step_s = 1e-4
steps = 1
[rom]
time_step_s = 1e-4
mach = 0.5
dynamic_pressure_pa = 1000.0
density_kg_m3 = 1.0
[rom.signal]
amplitude_ratios = [1.0, 0.1]
[rom.reference_model]
lag_rates_per_s = [100.0, 200.0]
steady_gain = [1.0, 2.0, 3.0]
lag_gain = [1.0, 0.0, 0.0, 1.0]
)";
  const auto r = mtsflow("rom signal " + (dir / "case.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("case.toml:15:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'rom.reference_model.steady_gain': expected 4 values"),
            std::string::npos)
      << r.output;
  const auto none = mtsflow("rom train " + source_dir + "/cases/agard445-modes/case.toml");
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.output.find("expected a [rom] table"), std::string::npos) << none.output;
}

}  // namespace
