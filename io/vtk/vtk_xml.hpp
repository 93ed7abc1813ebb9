#pragma once
// Internal helpers shared by the VTK XML writers; includes VTK, so it is not for the public
// headers.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include <vtkDoubleArray.h>
#include <vtkSmartPointer.h>

#include "io/vtk/field.hpp"

class vtkDataObject;
class vtkFieldData;
class vtkXMLWriter;

namespace mtsflow::io::detail {

/// Creates the folder that will hold `file` when missing; throws RunError naming the file.
void ensure_parent_folder(const std::filesystem::path& file);

/// Removes `path` when it is a regular file (a temporary left by a failed write), else nothing.
void remove_if_file(const std::filesystem::path& path);

/// Validates each field against `count` entities and checks the names are unique and none of
/// `reserved` (the names of arrays the writer adds itself).
void validate_fields(std::span<const Field> fields, long long count, const std::string& where,
                     std::span<const std::string_view> reserved = {});

/// A copy of the field as a VTK double array of that name.
vtkSmartPointer<vtkDoubleArray> make_array(const Field& field);

/// Adds a copy of every field to `data`.
void add_arrays(vtkFieldData& data, std::span<const Field> fields);

/// Writes `data` with `writer` as appended raw binary, zlib compressed, through a temporary file
/// renamed onto `path` once complete. Throws RunError naming the file on any failure.
void write_xml(vtkXMLWriter& writer, vtkDataObject& data, const std::filesystem::path& path);

}  // namespace mtsflow::io::detail
