#include "io/vtk/pvd_series.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "engine/core/error.hpp"
#include "io/vtk/vtk_xml.hpp"

namespace mtsflow::io {
namespace {

std::string xml_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// %.17g without the locale: enough digits to read back the same double.
std::string full_precision(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
  return {buffer, result.ptr};
}

std::filesystem::path absolute_normal(const std::filesystem::path& p) {
  return std::filesystem::absolute(p.empty() ? std::filesystem::path(".") : p).lexically_normal();
}

}  // namespace

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {
  if (path_.empty()) throw std::invalid_argument("PvdSeries: empty .pvd path");
}

void PvdSeries::add(double time_s, int part, const std::filesystem::path& file, std::string name) {
  if (!std::isfinite(time_s))
    throw std::invalid_argument("PvdSeries '" + path_.string() + "': time is not finite");
  if (part < 0)
    throw std::invalid_argument("PvdSeries '" + path_.string() + "': negative part number");
  const std::filesystem::path target = absolute_normal(file);
  std::filesystem::path relative = target.lexically_relative(absolute_normal(path_.parent_path()));
  if (relative.empty()) relative = target;
  entries_.push_back({time_s, part, relative.generic_string(), std::move(name)});
}

void PvdSeries::write() const {
  detail::ensure_parent_folder(path_);
  std::filesystem::path temporary = path_;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out.is_open()) {
      throw RunError("cannot write '" + path_.string() + "': cannot open '" + temporary.string() +
                     "': " + std::strerror(errno));
    }
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const Entry& e : entries_) {
      out << "    <DataSet timestep=\"" << full_precision(e.time_s) << "\" group=\"\" part=\""
          << e.part << "\" file=\"" << xml_escaped(e.file) << '"';
      if (!e.name.empty()) out << " name=\"" << xml_escaped(e.name) << '"';
      out << "/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    out.close();
    if (!out) {
      detail::remove_if_file(temporary);
      throw RunError("cannot write '" + path_.string() + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path_, ec);
  if (ec) {
    const std::string why = ec.message();
    detail::remove_if_file(temporary);
    throw RunError("cannot write '" + path_.string() +
                   "': renaming the temporary file failed: " + why);
  }
}

}  // namespace mtsflow::io
