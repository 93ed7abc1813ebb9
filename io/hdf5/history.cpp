// Writing histories: create, append one row, reopen and truncate for a restart.
#include "io/hdf5/history.hpp"

#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>

#include "engine/core/error.hpp"
#include "io/hdf5/h5_array.hpp"
#include "io/hdf5/history_csv.hpp"

namespace mtsflow::io {
namespace {

constexpr hsize_t chunk_rows = 1024;  // 8 KiB chunks of doubles

void check_text(const std::string& what, const std::string& text) {
  for (unsigned char c : text)
    if (c < 0x20 || c == 0x7f)
      throw std::invalid_argument("history " + what + " '" + text +
                                  "' contains a control character");
}

void check_columns(const std::vector<Column>& columns) {
  std::set<std::string> seen;
  for (const Column& column : columns) {
    const std::string& name = column.name;
    if (name.empty()) throw std::invalid_argument("history column name is empty");
    if (name.find_first_of("/,\"") != std::string::npos || name == "." || name == "..")
      throw std::invalid_argument("history column name '" + name +
                                  "' contains '/', ',' or '\"' or is '.' or '..'");
    if (name == "step" || name == "time_s")
      throw std::invalid_argument("history column name '" + name + "' is reserved");
    check_text("column name", name);
    check_text("unit of column '" + name + "'", column.unit);
    if (!seen.insert(name).second)
      throw std::invalid_argument("history column name '" + name + "' appears twice");
  }
}

h5::Handle create_extensible(hid_t location, const std::string& path, hid_t type,
                             const std::string& unit, const h5::Context& context) {
  const hsize_t size = 0;
  const hsize_t max_size = h5::unlimited;
  h5::Handle space =
      context.own(H5Screate_simple(1, &size, &max_size), H5Sclose, "create dataspace");
  h5::Handle create = context.own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create list");
  context.check(H5Pset_chunk(create.get(), 1, &chunk_rows), "set chunk size");
  h5::Handle dataset = context.own(
      H5Dcreate2(location, path.c_str(), type, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
      H5Dclose, "create dataset '" + path + "'");
  h5::write_attribute(dataset.get(), "unit", unit, context);
  return dataset;
}

}  // namespace

std::string history_csv_path(const std::string& path) {
  return std::filesystem::path(path).replace_extension(".csv").string();
}

struct History::Impl {
  Impl(std::string path_in, std::vector<Column> columns_in)
      : path(std::move(path_in)),
        csv_path(history_csv_path(path)),
        columns(std::move(columns_in)),
        context("history", path, h5::Failure::run) {}

  // Extends dataset to rows + 1 and writes value into the new last element.
  void append_value(hid_t dataset, const std::string& name, hid_t type, const void* value) {
    const hsize_t size = rows + 1;
    context.check(H5Dset_extent(dataset, &size), "extend dataset '" + name + "'");
    h5::Handle space = context.own(H5Dget_space(dataset), H5Sclose, "read dataspace");
    const hsize_t start = rows;
    const hsize_t count = 1;
    context.check(
        H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
        "select row of '" + name + "'");
    context.check(H5Dwrite(dataset, type, one_value.get(), space.get(), H5P_DEFAULT, value),
                  "write dataset '" + name + "'");
  }

  void open_datasets(const h5::Context& open_context) {
    one_value = context.own(H5Screate(H5S_SCALAR), H5Sclose, "create dataspace");
    step = h5::open_dataset(file.get(), "step", open_context);
    time = h5::open_dataset(file.get(), "time_s", open_context);
    for (const Column& column : columns)
      values.push_back(h5::open_dataset(file.get(), "columns/" + column.name, open_context));
  }

  std::string path;
  std::string csv_path;
  std::vector<Column> columns;
  h5::Context context;
  h5::Handle file;
  h5::Handle one_value;
  h5::Handle step;
  h5::Handle time;
  std::vector<h5::Handle> values;
  std::optional<detail::HistoryCsv> csv;
  hsize_t rows = 0;
  std::optional<std::int64_t> last_step;
  bool broken = false;
};

History::History(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
History::History(History&&) noexcept = default;
History& History::operator=(History&&) noexcept = default;
History::~History() = default;

History History::create(const std::string& path, std::vector<Column> columns) {
  check_columns(columns);
  auto impl = std::make_unique<Impl>(path, std::move(columns));
  const h5::Context& context = impl->context;
  impl->file = h5::create_file(context);
  h5::write_attribute(impl->file.get(), "mtsflow_history_version", std::int64_t{1}, context);
  h5::write_attribute(impl->file.get(), "mtsflow_version", MTSFLOW_VERSION, context);
  create_extensible(impl->file.get(), "step", h5::native_int64(), "", context);
  create_extensible(impl->file.get(), "time_s", h5::native_double(), "s", context);
  h5::Handle create = context.own(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "create list");
  context.check(
      H5Pset_link_creation_order(create.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
      "set link order");
  h5::Handle group =
      context.own(H5Gcreate2(impl->file.get(), "columns", H5P_DEFAULT, create.get(), H5P_DEFAULT),
                  H5Gclose, "create group 'columns'");
  for (const Column& column : impl->columns)
    create_extensible(group.get(), column.name, h5::native_double(), column.unit, context);
  context.check(H5Fflush(impl->file.get(), H5F_SCOPE_LOCAL), "flush file");
  impl->open_datasets(context);
  impl->csv = detail::HistoryCsv::create(impl->csv_path, impl->columns);
  return History(std::move(impl));
}

History History::open_append(const std::string& path, std::int64_t truncate_after_step) {
  HistoryData data = read_history(path);
  std::size_t keep = 0;
  while (keep < data.rows() && data.step[keep] <= truncate_after_step) ++keep;
  data.step.resize(keep);
  data.time_s.resize(keep);
  for (auto& column : data.values) column.resize(keep);

  auto impl = std::make_unique<Impl>(path, data.columns);
  impl->file = h5::open_file(impl->context, H5F_ACC_RDWR);
  impl->open_datasets(impl->context.as(h5::Failure::input));
  impl->rows = keep;
  if (keep > 0) impl->last_step = data.step.back();
  // Also drops any partial row a crash left in the column datasets beyond /step.
  const hsize_t size = keep;
  const h5::Context& context = impl->context;
  context.check(H5Dset_extent(impl->step.get(), &size), "truncate dataset 'step'");
  context.check(H5Dset_extent(impl->time.get(), &size), "truncate dataset 'time_s'");
  for (std::size_t c = 0; c < impl->values.size(); ++c)
    context.check(H5Dset_extent(impl->values[c].get(), &size),
                  "truncate dataset 'columns/" + impl->columns[c].name + "'");
  context.check(H5Fflush(impl->file.get(), H5F_SCOPE_LOCAL), "flush file");
  impl->csv = detail::HistoryCsv::rewrite(impl->csv_path, data);
  return History(std::move(impl));
}

History History::open_append(const std::string& path, const std::vector<Column>& expected,
                             std::int64_t truncate_after_step) {
  {
    const HistoryData data = read_history(path);
    auto text = [](const Column& c) { return "'" + c.name + "' [" + c.unit + "]"; };
    if (data.columns.size() != expected.size())
      throw InputError("history '" + path + "': has " + std::to_string(data.columns.size()) +
                       " columns, expected " + std::to_string(expected.size()));
    for (std::size_t c = 0; c < expected.size(); ++c)
      if (!(data.columns[c] == expected[c]))
        throw InputError("history '" + path + "': column " + std::to_string(c + 1) + " is " +
                         text(data.columns[c]) + ", expected " + text(expected[c]));
  }
  return open_append(path, truncate_after_step);
}

void History::append(std::int64_t step, double time_s, std::span<const double> values) {
  Impl& impl = *impl_;
  if (values.size() != impl.columns.size())
    throw std::invalid_argument("history '" + impl.path + "': append expected " +
                                std::to_string(impl.columns.size()) + " values, found " +
                                std::to_string(values.size()));
  if (impl.last_step && step <= *impl.last_step)
    throw std::invalid_argument("history '" + impl.path + "': step " + std::to_string(step) +
                                " is not after the last step " + std::to_string(*impl.last_step));
  if (impl.broken || !impl.csv)
    throw RunError("history '" + impl.path + "': cannot append after a failed write or close");
  impl.broken = true;  // until this row is complete
  for (std::size_t c = 0; c < values.size(); ++c)
    impl.append_value(impl.values[c].get(), "columns/" + impl.columns[c].name, h5::native_double(),
                      &values[c]);
  impl.append_value(impl.time.get(), "time_s", h5::native_double(), &time_s);
  impl.append_value(impl.step.get(), "step", h5::native_int64(), &step);  // commits the row
  impl.context.check(H5Fflush(impl.file.get(), H5F_SCOPE_LOCAL), "flush file");
  impl.csv->append(step, time_s, values);
  ++impl.rows;
  impl.last_step = step;
  impl.broken = false;
}

void History::close() {
  Impl& impl = *impl_;
  impl.values.clear();
  impl.step.reset();
  impl.time.reset();
  impl.one_value.reset();
  impl.broken = true;
  if (impl.file.close() < 0) impl.context.fail("close file");
  if (impl.csv) {
    impl.csv->close();
    impl.csv.reset();
  }
}

const std::vector<Column>& History::columns() const {
  return impl_->columns;
}
std::size_t History::rows() const {
  return impl_->rows;
}
const std::string& History::path() const {
  return impl_->path;
}
const std::string& History::csv_path() const {
  return impl_->csv_path;
}

}  // namespace mtsflow::io
