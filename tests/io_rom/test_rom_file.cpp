// ROM files: bit-exact round trip of the model and its metadata, the Eq. 11 matrices stored for
// outside use, and clear errors for files that are not ROMs or do not fit the case.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/rom/rom_file.hpp"

namespace mtsflow::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(MTSFLOW_TEST_TMP) / name;
  fs::create_directories(p.parent_path());
  fs::remove(p);
  return p;
}

rom::RomRecord sample_rom() {
  rom::RomRecord r;
  r.model.orders = {2, 3};
  r.model.time_step_s = 1e-4;
  for (int i = 0; i < 2; ++i) r.model.a.push_back(Eigen::MatrixXd::Random(3, 3) * 0.2);
  for (int i = 0; i < 3; ++i) r.model.b.push_back(Eigen::MatrixXd::Random(3, 3));
  r.model.intercept = Eigen::VectorXd::Random(3);
  r.condition = {0.96, 1.5, 3000.0, 0.0624};
  r.training_error = 1.25e-3;
  r.verifying_error = 2.5e-3;
  r.training_hash = 0xfedcba9876543210ULL;
  r.training_steps = 1426;
  r.source = "training.h5 | verified on verifying.h5";
  return r;
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(RomFile, RoundTripIsBitExact) {
  const fs::path path = scratch("round_trip.h5");
  const rom::RomRecord r = sample_rom();
  write_rom(path.string(), r);
  const rom::RomRecord back = read_rom(path.string());
  EXPECT_EQ(back.model.orders.na, 2);
  EXPECT_EQ(back.model.orders.nb, 3);
  EXPECT_EQ(back.model.time_step_s, r.model.time_step_s);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(same_bits(back.model.a[i], r.model.a[i]));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(back.model.b[i], r.model.b[i]));
  EXPECT_TRUE(same_bits(back.model.intercept, r.model.intercept));
  EXPECT_EQ(back.condition.mach, 0.96);
  EXPECT_EQ(back.condition.angle_of_attack_deg, 1.5);
  EXPECT_EQ(back.condition.dynamic_pressure_pa, 3000.0);
  EXPECT_EQ(back.condition.density_kg_m3, 0.0624);
  EXPECT_EQ(back.training_error, 1.25e-3);
  EXPECT_EQ(back.verifying_error, 2.5e-3);
  EXPECT_EQ(back.training_hash, r.training_hash);
  EXPECT_EQ(back.training_steps, 1426);
  EXPECT_EQ(back.source, r.source);
}

TEST(RomFile, StoresTheEq11MatricesRowMajor) {
  const fs::path path = scratch("eq11.h5");
  const rom::RomRecord r = sample_rom();
  write_rom(path.string(), r);
  const CheckpointData d = read_checkpoint(path.string());
  const rom::RomStateSpace eq11 = rom::discrete_state_space(r.model);
  const std::vector<double>& a = d.reals.at("eq11/A");
  ASSERT_EQ(a.size(), static_cast<std::size_t>(eq11.a.size()));
  for (Eigen::Index i = 0; i < eq11.a.rows(); ++i)
    for (Eigen::Index j = 0; j < eq11.a.cols(); ++j)
      EXPECT_EQ(a[static_cast<std::size_t>(i * eq11.a.cols() + j)], eq11.a(i, j));
  EXPECT_EQ(d.reals.at("eq11/D").size(), 9u);
}

TEST(RomFile, RefusesFilesThatAreNotRoms) {
  const fs::path path = scratch("not_a_rom.h5");
  CheckpointData other;
  other.reals["x"] = {1.0};
  write_checkpoint(path.string(), other);
  try {
    read_rom(path.string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a ROM file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_rom(scratch("missing.h5").string()), InputError);
}

TEST(RomFile, NamesAMissingOrMisSizedEntry) {
  const fs::path path = scratch("damaged.h5");
  write_rom(path.string(), sample_rom());
  CheckpointData d = read_checkpoint(path.string());
  d.reals["rom/B/1"].pop_back();
  write_checkpoint(path.string(), d);
  try {
    read_rom(path.string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'rom/B/1'"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 3 x 3 = 9 values, found 8"), std::string::npos) << m;
  }
  d.reals.erase("condition/mach");
  write_checkpoint(path.string(), d);
  EXPECT_THROW(read_rom(path.string()), InputError);
}

TEST(RomFile, CompatibilityChecksNameStepAndModes) {
  const rom::RomRecord r = sample_rom();
  EXPECT_NO_THROW(rom::require_compatible(r, "rom.h5", 1e-4 * (1 + 1e-12), 3, "the case"));
  try {
    rom::require_compatible(r, "rom.h5", 2e-4, 3, "the case");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trained at time step 0.0001 s, but the case uses 0.0002"),
              std::string::npos)
        << e.what();
  }
  try {
    rom::require_compatible(r, "rom.h5", 1e-4, 4, "the case");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trained on 3 modes, but the case has 4 modes"),
              std::string::npos)
        << e.what();
  }
}

TEST(RomFile, SampleHashSeesEveryBit) {
  rom::Samples s;
  s.time_step_s = 1e-4;
  s.u = Eigen::MatrixXd::Random(50, 2);
  s.y = Eigen::MatrixXd::Random(50, 2);
  const std::uint64_t h = rom::sample_hash(s);
  rom::Samples t = s;
  t.y(17, 1) = std::nextafter(t.y(17, 1), 2.0);
  EXPECT_NE(rom::sample_hash(t), h);
  t = s;
  t.time_step_s = std::nextafter(1e-4, 1.0);
  EXPECT_NE(rom::sample_hash(t), h);
  EXPECT_EQ(rom::sample_hash(s), h);
  EXPECT_EQ(rom::hash_hex(0xabcULL), "0000000000000abc");
}

}  // namespace
}  // namespace mtsflow::io
