// Writing checkpoints: to a temporary file, synced, then renamed over the target.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/core/error.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/checkpoint_names.hpp"
#include "io/hdf5/h5_array.hpp"

namespace mtsflow::io {
namespace detail {

void check_checkpoint_name(std::string_view kind, const std::string& name) {
  auto bad = [&](const char* why) {
    throw std::invalid_argument("checkpoint " + std::string(kind) + " name '" + name + "' " + why);
  };
  if (name.empty()) bad("is empty");
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t end = std::min(name.find('/', begin), name.size());
    const std::string_view part(name.data() + begin, end - begin);
    if (part.empty()) bad("has an empty component");
    if (part == "." || part == "..") bad("has a '.' or '..' component");
    begin = end + 1;
  }
}

}  // namespace detail

namespace {

// Forces the file's bytes to disk so that the rename never publishes a file the kernel has not
// yet written (POSIX: a rename is atomic, but not ordered after unsynced data).
void sync_path(const std::string& path, const h5::Context& context, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) context.fail_plain("cannot open '" + path + "' to sync: " + std::strerror(errno));
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (status != 0) context.fail_plain("cannot sync '" + path + "': " + std::strerror(saved));
}

void write_file(const std::string& tmp_path, const CheckpointData& data,
                const CheckpointWriteHooks& hooks, const h5::Context& context) {
  h5::Handle file = h5::create_file(context);
  h5::write_attribute(file.get(), "mtsflow_checkpoint_version", std::int64_t{1}, context);
  h5::write_attribute(file.get(), "mtsflow_version", MTSFLOW_VERSION, context);
  for (const char* group : {"reals", "integers", "strings"}) {
    context.own(H5Gcreate2(file.get(), group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                std::string("create group '") + group + "'");
  }
  auto written = [&](const std::string& dataset) {
    if (hooks.after_dataset) hooks.after_dataset(dataset);
  };
  for (const auto& [name, values] : data.reals) {
    h5::write_array<double>(file.get(), "reals/" + name, values, context);
    written("reals/" + name);
  }
  for (const auto& [name, values] : data.integers) {
    h5::write_array<std::int64_t>(file.get(), "integers/" + name, values, context);
    written("integers/" + name);
  }
  for (const auto& [name, value] : data.strings) {
    h5::write_string(file.get(), "strings/" + name, value, context);
    written("strings/" + name);
  }
  if (file.close() < 0) context.fail("close file");
  sync_path(tmp_path, context, false);
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointData& data,
                      const CheckpointWriteHooks& hooks) {
  detail::check_checkpoint_names("real", data.reals);
  detail::check_checkpoint_names("integer", data.integers);
  detail::check_checkpoint_names("string", data.strings);
  const std::string tmp_path = path + ".tmp";
  const h5::Context context("checkpoint", tmp_path, h5::Failure::run);
  try {
    write_file(tmp_path, data, hooks, context);
    std::error_code error;
    std::filesystem::rename(tmp_path, path, error);
    if (error)
      throw RunError("checkpoint '" + path + "': cannot rename '" + tmp_path +
                     "' onto it: " + error.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp_path, ignored);
    throw;
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  sync_path(folder.empty() ? "." : folder.string(),
            h5::Context("checkpoint", path, h5::Failure::run), true);
}

}  // namespace mtsflow::io
