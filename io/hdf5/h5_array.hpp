#pragma once
// Internal to io/hdf5: files, attributes, 1-D arrays and strings over the HDF5 C API, with every
// failure reported through a Context (so messages name the file, the object and the operation).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/hdf5/h5_handle.hpp"

namespace mtsflow::io::h5 {

/// Creates (or truncates) the file, creating missing parent folders. Failures are RunError.
Handle create_file(const Context& context);
/// Opens an existing HDF5 file (flags H5F_ACC_RDONLY or H5F_ACC_RDWR). A missing file or one that
/// is not HDF5 is an InputError naming the file.
Handle open_file(const Context& context, unsigned flags);

/// Scalar attributes on any object (file, group, dataset).
void write_attribute(hid_t object, const char* name, std::string_view value,
                     const Context& context);
void write_attribute(hid_t object, const char* name, std::int64_t value, const Context& context);
bool has_attribute(hid_t object, const char* name);
std::string read_string_attribute(hid_t object, const char* name, const Context& context);
std::int64_t read_int64_attribute(hid_t object, const char* name, const Context& context);

/// Opens a group or dataset at path below location; a missing one fails naming it.
Handle open_group(hid_t location, const std::string& path, const Context& context);
Handle open_dataset(hid_t location, const std::string& path, const Context& context);
/// Names of the links directly in group, in creation order when tracked, else by name.
std::vector<std::string> link_names(hid_t group, const Context& context);
/// True when the object at name below group is a group (else a dataset or other object).
bool is_group(hid_t group, const std::string& name, const Context& context);

/// Number of elements of a 1-D dataset.
hsize_t length(hid_t dataset, const std::string& name, const Context& context);

/// Writes a contiguous 1-D dataset at path, creating intermediate groups.
template <class T>
void write_array(hid_t location, const std::string& path, std::span<const T> values,
                 const Context& context);
/// Reads the first count elements of a 1-D dataset (all of them when count is omitted).
template <class T>
std::vector<T> read_array(hid_t dataset, const std::string& name, const Context& context);
template <class T>
std::vector<T> read_array(hid_t dataset, const std::string& name, hsize_t count,
                          const Context& context);

/// A string as a dataset of exactly its bytes (embedded NULs kept); the empty string is a dataset
/// with a null dataspace.
void write_string(hid_t location, const std::string& path, std::string_view value,
                  const Context& context);
std::string read_string(hid_t dataset, const std::string& name, const Context& context);

}  // namespace mtsflow::io::h5
