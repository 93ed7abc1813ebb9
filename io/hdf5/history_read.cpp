// Reading histories back whole.
#include <stdexcept>

#include "io/hdf5/h5_array.hpp"
#include "io/hdf5/history.hpp"

namespace mtsflow::io {

namespace {
constexpr std::int64_t history_version = 1;
}  // namespace

const std::vector<double>& HistoryData::column(std::string_view name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == name) return values[c];
  throw std::out_of_range("history has no column '" + std::string(name) + "'");
}

HistoryData read_history(const std::string& path) {
  const h5::Context context("history", path, h5::Failure::input);
  h5::Handle file = h5::open_file(context, H5F_ACC_RDONLY);
  if (!h5::has_attribute(file.get(), "mtsflow_history_version"))
    context.fail_plain("not an mtsflow history (no attribute 'mtsflow_history_version')");
  const std::int64_t version =
      h5::read_int64_attribute(file.get(), "mtsflow_history_version", context);
  if (version != history_version)
    context.fail_plain("unsupported history version " + std::to_string(version) +
                       " (this build reads " + std::to_string(history_version) + ")");

  HistoryData data;
  h5::Handle step = h5::open_dataset(file.get(), "step", context);
  // /step is extended last by each append: its length is the number of complete rows.
  const hsize_t rows = h5::length(step.get(), "step", context);
  data.step = h5::read_array<std::int64_t>(step.get(), "step", rows, context);
  // Reads the first rows entries of a dataset that must hold at least that many.
  auto read_rows = [&](hid_t dataset, const std::string& name) {
    const hsize_t size = h5::length(dataset, name, context);
    if (size < rows)
      context.fail_plain("dataset '" + name + "' has " + std::to_string(size) +
                         " rows, dataset 'step' has " + std::to_string(rows));
    return h5::read_array<double>(dataset, name, rows, context);
  };
  h5::Handle time = h5::open_dataset(file.get(), "time_s", context);
  data.time_s = read_rows(time.get(), "time_s");
  h5::Handle group = h5::open_group(file.get(), "columns", context);
  for (const std::string& name : h5::link_names(group.get(), context)) {
    const std::string where = "columns/" + name;
    h5::Handle dataset = h5::open_dataset(file.get(), where, context);
    data.columns.push_back({name, h5::read_string_attribute(dataset.get(), "unit", context)});
    data.values.push_back(read_rows(dataset.get(), where));
  }
  return data;
}

}  // namespace mtsflow::io
