// ROM sample files: HDF5 and CSV round trips (bit-exact), and errors that name the file, line
// and column for malformed input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.hpp"
#include "io/rom/sample_file.hpp"

namespace mtsflow::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(MTSFLOW_TEST_TMP) / "samples" / name;
  fs::create_directories(p.parent_path());
  fs::remove(p);
  return p;
}

rom::Samples sample_set() {
  rom::Samples s;
  s.time_step_s = 1e-4;
  s.u = Eigen::MatrixXd::Random(40, 3);
  s.y = Eigen::MatrixXd::Random(40, 3) * 1e3;
  return s;
}

void expect_message(const std::string& path, const std::string& part) {
  try {
    read_samples(path);
    FAIL() << "expected InputError containing: " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SampleFile, HdfAndCsvRoundTripsAreBitExact) {
  const fs::path h5 = scratch("set.h5");
  const rom::Samples s = sample_set();
  write_samples(h5.string(), s);
  for (const fs::path& p : {h5, fs::path(h5).replace_extension(".csv")}) {
    const rom::Samples back = read_samples(p.string());
    EXPECT_EQ(back.u, s.u) << p;
    EXPECT_EQ(back.y, s.y) << p;
    EXPECT_NEAR(back.time_step_s, 1e-4, 1e-18) << p;
    EXPECT_EQ(back.name, p.string());
  }
}

TEST(SampleFile, InputsAloneAreASignal) {
  const fs::path p = scratch("signal.csv");
  std::ofstream(p) << "step,time_s,xi_1 [kg^0.5],xi_2\n0,0,1,2\n1,0.5,3,4\n2,1.0,5,6\n";
  const rom::Samples s = read_samples(p.string());
  EXPECT_EQ(s.u.rows(), 3);
  EXPECT_EQ(s.u.cols(), 2);
  EXPECT_EQ(s.u(2, 1), 6.0);
  EXPECT_EQ(s.y.cols(), 0);
  EXPECT_EQ(s.time_step_s, 0.5);
}

TEST(SampleFile, MalformedCsvNamesLineAndColumn) {
  const fs::path p = scratch("bad.csv");
  std::ofstream(p) << "step,time_s,xi_1,fa_1\n0,0,1,2\n1,0.1,abc,4\n";
  expect_message(p.string(), ":3: column 'xi_1': expected a number, found 'abc'");
  std::ofstream(p) << "step,time_s,xi_1,fa_1\n0,0,1,2\n1,0.1,3\n";
  expect_message(p.string(), ":3: expected 4 fields (as in the header), found 3");
}

TEST(SampleFile, RefusesGapsNonUniformTimesAndNan) {
  const fs::path p = scratch("gap.csv");
  std::ofstream(p) << "step,time_s,xi_1,xi_3\n0,0,1,2\n1,0.1,3,4\n";
  expect_message(p.string(), "column 'xi_3' found but 'xi_2' is missing");
  std::ofstream(p) << "step,time_s,xi_1\n0,0,1\n1,0.1,3\n2,0.3,3\n";
  expect_message(p.string(), "time levels must be uniformly spaced: step 1 -> 2");
  std::ofstream(p) << "step,time_s,xi_1,fa_1\n0,0,1,2\n1,0.1,nan,4\n";
  expect_message(p.string(), "expected finite values, found nan at time step 1");
  std::ofstream(p) << "step,time_s,fa_1\n0,0,1\n1,0.1,3\n";
  expect_message(p.string(), "no input column 'xi_1'");
  expect_message(scratch("none.csv").string(), "sample file not found");
  const fs::path txt = scratch("samples.txt");
  std::ofstream(txt) << "x";
  expect_message(txt.string(), "expected a sample file ending in .h5 or .csv");
}

}  // namespace
}  // namespace mtsflow::io
