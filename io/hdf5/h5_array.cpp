// 1-D numeric arrays and byte-exact strings.
#include "io/hdf5/h5_array.hpp"

#include <type_traits>

namespace mtsflow::io::h5 {
namespace {

template <class T>
hid_t native_type();
template <>
hid_t native_type<double>() {
  return native_double();
}
template <>
hid_t native_type<std::int64_t>() {
  return native_int64();
}

// Link creation list that creates missing intermediate groups ("a/b/c" makes a and b).
Handle intermediate_groups(const Context& context) {
  Handle list = context.own(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "create link list");
  context.check(H5Pset_create_intermediate_group(list.get(), 1), "set intermediate groups");
  return list;
}

Handle create_dataset(hid_t location, const std::string& path, hid_t type, hid_t space,
                      const Context& context) {
  Handle links = intermediate_groups(context);
  return context.own(
      H5Dcreate2(location, path.c_str(), type, space, links.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "create dataset '" + path + "'");
}

}  // namespace

hsize_t length(hid_t dataset, const std::string& name, const Context& context) {
  Handle space = context.own(H5Dget_space(dataset), H5Sclose, "read dataspace of '" + name + "'");
  if (H5Sget_simple_extent_ndims(space.get()) != 1)
    context.fail_plain("dataset '" + name + "' is not one-dimensional");
  hsize_t size = 0;
  context.check(H5Sget_simple_extent_dims(space.get(), &size, nullptr),
                "read size of '" + name + "'");
  return size;
}

template <class T>
void write_array(hid_t location, const std::string& path, std::span<const T> values,
                 const Context& context) {
  const hsize_t size = values.size();
  Handle space = context.own(H5Screate_simple(1, &size, nullptr), H5Sclose, "create dataspace");
  Handle dataset = create_dataset(location, path, native_type<T>(), space.get(), context);
  if (values.empty()) return;
  context.check(
      H5Dwrite(dataset.get(), native_type<T>(), all_space, all_space, H5P_DEFAULT, values.data()),
      "write dataset '" + path + "'");
}

template <class T>
std::vector<T> read_array(hid_t dataset, const std::string& name, hsize_t count,
                          const Context& context) {
  Handle type = context.own(H5Dget_type(dataset), H5Tclose, "read type of '" + name + "'");
  const H5T_class_t wanted = std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER;
  if (H5Tget_class(type.get()) != wanted)
    context.fail_plain("dataset '" + name + "' has the wrong element type");
  std::vector<T> values(count);
  if (count == 0) return values;
  Handle file_space = context.own(H5Dget_space(dataset), H5Sclose, "read dataspace");
  const hsize_t start = 0;
  context.check(
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
      "select rows of '" + name + "'");
  Handle memory_space =
      context.own(H5Screate_simple(1, &count, nullptr), H5Sclose, "create dataspace");
  context.check(H5Dread(dataset, native_type<T>(), memory_space.get(), file_space.get(),
                        H5P_DEFAULT, values.data()),
                "read dataset '" + name + "'");
  return values;
}

template <class T>
std::vector<T> read_array(hid_t dataset, const std::string& name, const Context& context) {
  return read_array<T>(dataset, name, length(dataset, name, context), context);
}

template void write_array<double>(hid_t, const std::string&, std::span<const double>,
                                  const Context&);
template void write_array<std::int64_t>(hid_t, const std::string&, std::span<const std::int64_t>,
                                        const Context&);
template std::vector<double> read_array<double>(hid_t, const std::string&, const Context&);
template std::vector<std::int64_t> read_array<std::int64_t>(hid_t, const std::string&,
                                                            const Context&);
template std::vector<double> read_array<double>(hid_t, const std::string&, hsize_t, const Context&);
template std::vector<std::int64_t> read_array<std::int64_t>(hid_t, const std::string&, hsize_t,
                                                            const Context&);

void write_string(hid_t location, const std::string& path, std::string_view value,
                  const Context& context) {
  Handle type = context.own(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  context.check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "set string size");
  context.check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "set string padding");
  Handle space =
      context.own(H5Screate(value.empty() ? H5S_NULL : H5S_SCALAR), H5Sclose, "create dataspace");
  Handle dataset = create_dataset(location, path, type.get(), space.get(), context);
  if (value.empty()) return;
  context.check(
      H5Dwrite(dataset.get(), type.get(), all_space, all_space, H5P_DEFAULT, value.data()),
      "write dataset '" + path + "'");
}

std::string read_string(hid_t dataset, const std::string& name, const Context& context) {
  Handle file_type = context.own(H5Dget_type(dataset), H5Tclose, "read type of '" + name + "'");
  if (H5Tget_class(file_type.get()) != H5T_STRING || H5Tis_variable_str(file_type.get()) != 0)
    context.fail_plain("dataset '" + name + "' is not a fixed-length string");
  Handle space = context.own(H5Dget_space(dataset), H5Sclose, "read dataspace of '" + name + "'");
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return {};
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    context.fail_plain("dataset '" + name + "' is not a single string");
  // Read with the file's own type: HDF5 copies the bytes unchanged (no padding conversion).
  std::string value(H5Tget_size(file_type.get()), '\0');
  context.check(H5Dread(dataset, file_type.get(), all_space, all_space, H5P_DEFAULT, value.data()),
                "read dataset '" + name + "'");
  return value;
}

}  // namespace mtsflow::io::h5
