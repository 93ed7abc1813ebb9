// Files, groups, links and attributes.
#include <filesystem>
#include <system_error>

#include "io/hdf5/h5_array.hpp"

namespace mtsflow::io::h5 {

Handle create_file(const Context& context) {
  silence_errors();
  const std::filesystem::path parent = std::filesystem::path(context.file()).parent_path();
  std::error_code error;
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  if (error)
    context.fail_plain("cannot create folder '" + parent.string() + "': " + error.message());
  Handle access = context.own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access list");
  // The 1.8 format, not 1.10's: a 1.10 file opened for writing carries "file is open" flags, so
  // that after a crash it would not open again (not even to read) without the h5clear tool.
  context.check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18),
                "set file format version");
  return context.own(H5Fcreate(context.file().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                     H5Fclose, "create file");
}

Handle open_file(const Context& context, unsigned flags) {
  silence_errors();
  const Context input = context.as(Failure::input);
  std::error_code error;
  if (!std::filesystem::exists(context.file(), error)) input.fail_plain("file not found");
  if (H5Fis_hdf5(context.file().c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    input.fail_plain("not an HDF5 file");
  }
  return input.own(H5Fopen(context.file().c_str(), flags, H5P_DEFAULT), H5Fclose, "open file");
}

namespace {

Handle scalar_string_type(std::size_t size, const Context& context) {
  Handle type = context.own(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  context.check(H5Tset_size(type.get(), size), "set string size");
  return type;
}

Handle create_attribute(hid_t object, const char* name, hid_t type, const Context& context) {
  Handle space = context.own(H5Screate(H5S_SCALAR), H5Sclose, "create scalar dataspace");
  if (H5Aexists(object, name) > 0) context.check(H5Adelete(object, name), "replace attribute");
  return context.own(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, std::string("create attribute '") + name + "'");
}

Handle open_attribute(hid_t object, const char* name, const Context& context) {
  if (!has_attribute(object, name))
    context.fail_plain(std::string("missing attribute '") + name + "'");
  return context.own(H5Aopen(object, name, H5P_DEFAULT), H5Aclose,
                     std::string("open attribute '") + name + "'");
}

}  // namespace

void write_attribute(hid_t object, const char* name, std::string_view value,
                     const Context& context) {
  // A C string (NUL-terminated), as h5dump and h5py expect of text attributes.
  Handle type = scalar_string_type(value.size() + 1, context);
  context.check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "set string padding");
  Handle attribute = create_attribute(object, name, type.get(), context);
  const std::string text(value);
  context.check(H5Awrite(attribute.get(), type.get(), text.c_str()),
                std::string("write attribute '") + name + "'");
}

void write_attribute(hid_t object, const char* name, std::int64_t value, const Context& context) {
  Handle attribute = create_attribute(object, name, native_int64(), context);
  context.check(H5Awrite(attribute.get(), native_int64(), &value),
                std::string("write attribute '") + name + "'");
}

bool has_attribute(hid_t object, const char* name) {
  return H5Aexists(object, name) > 0;
}

std::string read_string_attribute(hid_t object, const char* name, const Context& context) {
  Handle attribute = open_attribute(object, name, context);
  Handle file_type = context.own(H5Aget_type(attribute.get()), H5Tclose, "read attribute type");
  if (H5Tget_class(file_type.get()) != H5T_STRING || H5Tis_variable_str(file_type.get()) != 0)
    context.fail_plain(std::string("attribute '") + name + "' is not a fixed-length string");
  const std::size_t size = H5Tget_size(file_type.get());
  Handle type = scalar_string_type(size, context);
  std::string text(size, '\0');
  context.check(H5Aread(attribute.get(), type.get(), text.data()),
                std::string("read attribute '") + name + "'");
  text.resize(text.find('\0') == std::string::npos ? size : text.find('\0'));
  return text;
}

std::int64_t read_int64_attribute(hid_t object, const char* name, const Context& context) {
  Handle attribute = open_attribute(object, name, context);
  std::int64_t value = 0;
  context.check(H5Aread(attribute.get(), native_int64(), &value),
                std::string("read attribute '") + name + "'");
  return value;
}

namespace {

void require_link(hid_t location, const std::string& path, const char* kind,
                  const Context& context) {
  if (H5Lexists(location, path.c_str(), H5P_DEFAULT) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    context.fail_plain("missing " + std::string(kind) + " '" + path + "'");
  }
}

}  // namespace

Handle open_group(hid_t location, const std::string& path, const Context& context) {
  require_link(location, path, "group", context);
  return context.own(H5Gopen2(location, path.c_str(), H5P_DEFAULT), H5Gclose,
                     "open group '" + path + "'");
}

Handle open_dataset(hid_t location, const std::string& path, const Context& context) {
  require_link(location, path, "dataset", context);
  return context.own(H5Dopen2(location, path.c_str(), H5P_DEFAULT), H5Dclose,
                     "open dataset '" + path + "'");
}

std::vector<std::string> link_names(hid_t group, const Context& context) {
  H5G_info_t info{};
  context.check(H5Gget_info(group, &info), "list group");
  Handle create = context.own(H5Gget_create_plist(group), H5Pclose, "read group properties");
  unsigned order_flags = 0;
  context.check(H5Pget_link_creation_order(create.get(), &order_flags), "read link order");
  const H5_index_t index =
      (order_flags & H5P_CRT_ORDER_INDEXED) != 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size < 0) context.fail("read link name");
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    if (H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT) < 0)
      context.fail("read link name");
    name.resize(static_cast<std::size_t>(size));
    names.push_back(std::move(name));
  }
  return names;
}

bool is_group(hid_t group, const std::string& name, const Context& context) {
  Handle object = context.own(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose,
                              "open object '" + name + "'");
  return H5Iget_type(object.get()) == H5I_GROUP;
}

}  // namespace mtsflow::io::h5
