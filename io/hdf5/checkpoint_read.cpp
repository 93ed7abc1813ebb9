// Reading checkpoints back whole.
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/h5_array.hpp"

namespace mtsflow::io {
namespace {

constexpr std::int64_t checkpoint_version = 1;

// Calls read(dataset handle, name relative to the kind's group) for every dataset below group.
template <class Read>
void visit_datasets(hid_t group, const std::string& prefix, const std::string& file_prefix,
                    const h5::Context& context, const Read& read) {
  for (const std::string& link : h5::link_names(group, context)) {
    if (h5::is_group(group, link, context)) {
      h5::Handle child = h5::open_group(group, link, context);
      visit_datasets(child.get(), prefix + link + "/", file_prefix, context, read);
    } else {
      h5::Handle dataset = h5::open_dataset(group, link, context);
      read(dataset.get(), prefix + link, file_prefix + prefix + link);
    }
  }
}

}  // namespace

CheckpointData read_checkpoint(const std::string& path) {
  const h5::Context context("checkpoint", path, h5::Failure::input);
  h5::Handle file = h5::open_file(context, H5F_ACC_RDONLY);
  if (!h5::has_attribute(file.get(), "mtsflow_checkpoint_version"))
    context.fail_plain("not an mtsflow checkpoint (no attribute 'mtsflow_checkpoint_version')");
  const std::int64_t version =
      h5::read_int64_attribute(file.get(), "mtsflow_checkpoint_version", context);
  if (version != checkpoint_version)
    context.fail_plain("unsupported checkpoint version " + std::to_string(version) +
                       " (this build reads " + std::to_string(checkpoint_version) + ")");
  CheckpointData data;
  h5::Handle reals = h5::open_group(file.get(), "reals", context);
  visit_datasets(reals.get(), "", "reals/", context,
                 [&](hid_t dataset, const std::string& name, const std::string& where) {
                   data.reals[name] = h5::read_array<double>(dataset, where, context);
                 });
  h5::Handle integers = h5::open_group(file.get(), "integers", context);
  visit_datasets(integers.get(), "", "integers/", context,
                 [&](hid_t dataset, const std::string& name, const std::string& where) {
                   data.integers[name] = h5::read_array<std::int64_t>(dataset, where, context);
                 });
  h5::Handle strings = h5::open_group(file.get(), "strings", context);
  visit_datasets(strings.get(), "", "strings/", context,
                 [&](hid_t dataset, const std::string& name, const std::string& where) {
                   data.strings[name] = h5::read_string(dataset, where, context);
                 });
  return data;
}

}  // namespace mtsflow::io
