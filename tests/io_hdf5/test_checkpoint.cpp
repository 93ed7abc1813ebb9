// Checkpoints: bit-exact round trips, atomic replacement, name checks, error messages.
#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "engine/core/error.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"
#include "scratch.hpp"

namespace mtsflow::io {
namespace {

using test::scratch_folder;

double from_bits(std::uint64_t bits) {
  return std::bit_cast<double>(bits);
}

CheckpointData checkpoint_a() {
  using limits = std::numeric_limits<double>;
  CheckpointData data;
  data.reals["flow/density"] = {1.0,
                                -0.0,
                                limits::infinity(),
                                -limits::infinity(),
                                limits::quiet_NaN(),
                                from_bits(0xfff8000000000123u),  // negative NaN with a payload
                                from_bits(0x7ff4000000000001u),  // signalling NaN
                                limits::denorm_min(),
                                -limits::denorm_min() * 3.0,
                                limits::max(),
                                limits::lowest(),
                                0.1};
  data.reals["flow/turbulence/nu_tilde"] = {1.0e-5, 2.0e-5};
  data.reals["empty"] = {};
  data.reals["structure.q"] = std::vector<double>(5000, 1.0 / 3.0);
  data.integers["step"] = {1234};
  data.integers["limits"] = {std::numeric_limits<std::int64_t>::min(),
                             std::numeric_limits<std::int64_t>::max(), 0, -1};
  data.integers["none"] = {};
  data.strings["case"] = "wing \xce\xb1=5\xc2\xb0";  // UTF-8
  data.strings["empty"] = "";
  data.strings["meta/with_nul"] = std::string("a\0b\0", 4);
  return data;
}

CheckpointData checkpoint_b() {
  CheckpointData data;
  data.reals["flow/density"] = {2.0, 3.0};
  data.reals["flow/energy"] = {4.0};
  data.integers["step"] = {2000};
  data.strings["case"] = "b";
  return data;
}

void expect_bitwise_equal(const CheckpointData& actual, const CheckpointData& expected) {
  ASSERT_EQ(actual.reals.size(), expected.reals.size());
  for (const auto& [name, values] : expected.reals) {
    ASSERT_TRUE(actual.reals.contains(name)) << name;
    const std::vector<double>& read = actual.reals.at(name);
    ASSERT_EQ(read.size(), values.size()) << name;
    for (std::size_t i = 0; i < values.size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(read[i]), std::bit_cast<std::uint64_t>(values[i]))
          << name << "[" << i << "]";
  }
  EXPECT_EQ(actual.integers, expected.integers);
  EXPECT_EQ(actual.strings, expected.strings);
}

TEST(CheckpointFile, RoundTripsBitExactly) {
  const std::string path = (scratch_folder() / "a.h5").string();
  const CheckpointData data = checkpoint_a();
  write_checkpoint(path, data);
  expect_bitwise_equal(read_checkpoint(path), data);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(CheckpointFile, EmptyCheckpointRoundTrips) {
  const std::string path = (scratch_folder() / "nested" / "folder" / "empty.h5").string();
  write_checkpoint(path, {});
  const CheckpointData read = read_checkpoint(path);
  EXPECT_TRUE(read.reals.empty() && read.integers.empty() && read.strings.empty());
}

TEST(CheckpointFile, ReplacesThePreviousCheckpoint) {
  const std::string path = (scratch_folder() / "c.h5").string();
  write_checkpoint(path, checkpoint_a());
  write_checkpoint(path, checkpoint_b());
  expect_bitwise_equal(read_checkpoint(path), checkpoint_b());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

// A write that fails midway, with the temporary file partly written, leaves the old checkpoint.
TEST(CheckpointFile, FailedWriteKeepsThePreviousCheckpoint) {
  const std::string path = (scratch_folder() / "c.h5").string();
  write_checkpoint(path, checkpoint_a());
  int datasets_written = 0;
  CheckpointWriteHooks hooks;
  hooks.after_dataset = [&](const std::string& dataset) {
    EXPECT_TRUE(std::filesystem::exists(path + ".tmp"));
    if (++datasets_written == 2) throw RunError("injected failure after " + dataset);
  };
  EXPECT_THROW(write_checkpoint(path, checkpoint_b(), hooks), RunError);
  EXPECT_EQ(datasets_written, 2);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  expect_bitwise_equal(read_checkpoint(path), checkpoint_a());
}

TEST(CheckpointFile, UnwritableFolderIsRunErrorNamingTheFile) {
  const auto folder = scratch_folder();
  test::write_text(folder / "plain_file", "not a folder");
  const std::string path = (folder / "plain_file" / "c.h5").string();
  try {
    write_checkpoint(path, checkpoint_b());
    ADD_FAILURE() << "no exception";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(CheckpointFile, RejectsInvalidNamesBeforeWriting) {
  const std::string path = (scratch_folder() / "c.h5").string();
  for (const std::string name : {"", "/a", "a/", "a//b", "a/./b", ".."}) {
    CheckpointData data;
    data.reals[name] = {1.0};
    EXPECT_THROW(write_checkpoint(path, data), std::invalid_argument) << "'" << name << "'";
  }
  CheckpointData clash;
  clash.integers["a"] = {1};
  clash.integers["a/b"] = {2};
  try {
    write_checkpoint(path, clash);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'a' is also a group of 'a/b'"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

void expect_input_error(const std::string& path, const std::string& reason) {
  try {
    static_cast<void>(read_checkpoint(path));
    ADD_FAILURE() << "no exception for " << path;
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(CheckpointFile, ReadErrorsNameTheFile) {
  const auto folder = scratch_folder();
  expect_input_error((folder / "missing.h5").string(), "file not found");
  test::write_text(folder / "garbage.h5", "this is not HDF5\n");
  expect_input_error((folder / "garbage.h5").string(), "not an HDF5 file");
  const std::string history = (folder / "history.h5").string();
  History::create(history, {{"x", ""}}).close();
  expect_input_error(history, "not an mtsflow checkpoint");
}

TEST(CheckpointFile, HistoryReadErrorsNameTheFile) {
  const auto folder = scratch_folder();
  const std::string missing = (folder / "missing.h5").string();
  EXPECT_THROW(static_cast<void>(read_history(missing)), InputError);
  test::write_text(folder / "garbage.h5", "step,time_s\n");
  const std::string garbage = (folder / "garbage.h5").string();
  try {
    static_cast<void>(read_history(garbage));
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("history '" + garbage + "': not an HDF5 file"),
              std::string::npos)
        << error.what();
  }
  const std::string checkpoint = (folder / "c.h5").string();
  write_checkpoint(checkpoint, checkpoint_b());
  EXPECT_THROW(static_cast<void>(read_history(checkpoint)), InputError);
}

}  // namespace
}  // namespace mtsflow::io
