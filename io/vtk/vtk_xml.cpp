#include "io/vtk/vtk_xml.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkXMLWriter.h>

#include "engine/core/error.hpp"

namespace mtsflow::io::detail {
namespace {

/// Records the first error a VTK object reports instead of letting it print to the console.
class ErrorObserver : public vtkCommand {
 public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* call_data) override {
    if (event == vtkCommand::ErrorEvent && message.empty()) {
      message = call_data ? static_cast<const char*>(call_data) : "unknown VTK error";
      // VTK's text is "ERROR: In <source>, line <n>\n<class> (<address>): <what>\n": keep <what>.
      if (const auto line_end = message.find('\n'); line_end != std::string::npos) {
        message.erase(0, line_end + 1);
        if (const auto colon = message.find("): "); colon != std::string::npos)
          message.erase(0, colon + 3);
      }
      while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    }
  }
  std::string message;
};

}  // namespace

void remove_if_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

void ensure_parent_folder(const std::filesystem::path& file) {
  const std::filesystem::path folder = file.parent_path();
  if (folder.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    throw RunError("cannot create the folder '" + folder.string() + "' for '" + file.string() +
                   "': " + ec.message());
  }
}

void validate_fields(std::span<const Field> fields, long long count, const std::string& where,
                     std::span<const std::string_view> reserved) {
  std::vector<std::string_view> names;
  for (const Field& f : fields) {
    validate_field(f, count, where);
    if (std::find(reserved.begin(), reserved.end(), f.name) != reserved.end())
      throw std::invalid_argument(where + ": field name '" + f.name +
                                  "' is reserved by the writer");
    if (std::find(names.begin(), names.end(), f.name) != names.end())
      throw std::invalid_argument(where + ": field name '" + f.name + "' is used twice");
    names.push_back(f.name);
  }
}

vtkSmartPointer<vtkDoubleArray> make_array(const Field& field) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(field.name.c_str());
  array->SetNumberOfComponents(field.components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(field.values.size()) / field.components);
  if (!field.values.empty())
    std::memcpy(array->GetPointer(0), field.values.data(), field.values.size_bytes());
  return array;
}

void add_arrays(vtkFieldData& data, std::span<const Field> fields) {
  for (const Field& f : fields) data.AddArray(make_array(f));
}

void write_xml(vtkXMLWriter& writer, vtkDataObject& data, const std::filesystem::path& path) {
  ensure_parent_folder(path);
  std::filesystem::path temporary = path;
  temporary += ".tmp";

  vtkNew<ErrorObserver> observer;
  writer.AddObserver(vtkCommand::ErrorEvent, observer);
  writer.SetInputDataObject(&data);
  writer.SetFileName(temporary.c_str());
  writer.SetDataModeToAppended();
  writer.EncodeAppendedDataOff();
  writer.SetCompressorTypeToZLib();
  writer.SetHeaderTypeToUInt64();
  writer.SetByteOrderToLittleEndian();

  writer.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  const int ok = writer.Write();
  writer.SetInputDataObject(nullptr);
  const unsigned long code = writer.GetErrorCode();
  if (!ok || code != vtkErrorCode::NoError || !observer->message.empty()) {
    remove_if_file(temporary);
    std::string why = observer->message;
    if (why.empty()) why = vtkErrorCode::GetStringFromErrorCode(code);
    throw RunError("cannot write '" + path.string() + "': " + why);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string why = ec.message();
    remove_if_file(temporary);
    throw RunError("cannot write '" + path.string() +
                   "': renaming the temporary file failed: " + why);
  }
}

}  // namespace mtsflow::io::detail
