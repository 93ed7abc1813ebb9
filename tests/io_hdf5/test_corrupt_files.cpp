// Files with a group or dataset removed (with the HDF5 C API) fail with the object's name.
#include <gtest/gtest.h>
#include <hdf5.h>

#include "engine/core/error.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"
#include "scratch.hpp"

namespace mtsflow::io {
namespace {

void remove_object(const std::string& path, const char* object) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_GE(H5Ldelete(file, object, H5P_DEFAULT), 0);
  H5Fclose(file);
}

template <class Read>
void expect_input_error(const std::string& path, const std::string& object, const Read& read) {
  try {
    read();
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("missing " + object), std::string::npos) << what;
  }
}

TEST(CheckpointCorrupt, MissingGroupNamesFileAndGroup) {
  const std::string path = (test::scratch_folder() / "c.h5").string();
  CheckpointData data;
  data.integers["step"] = {1};
  write_checkpoint(path, data);
  remove_object(path, "integers");
  expect_input_error(path, "group 'integers'", [&] { static_cast<void>(read_checkpoint(path)); });
}

TEST(HistoryCorrupt, MissingDatasetNamesFileAndDataset) {
  const std::string path = (test::scratch_folder() / "h.h5").string();
  History::create(path, {{"x", ""}}).append(1, 0.0, std::vector<double>{2.0});
  remove_object(path, "time_s");
  expect_input_error(path, "dataset 'time_s'", [&] { static_cast<void>(read_history(path)); });
  EXPECT_THROW(History::open_append(path, 0), InputError);
}

}  // namespace
}  // namespace mtsflow::io
