// PvdSeries: parsed back with vtkXMLDataParser (VTK 9.1 has no .pvd reader), files loaded with
// the XML readers.
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkDataSet.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtp_writer.hpp"
#include "io/vtk/vtu_writer.hpp"
#include "vtk_test_support.hpp"

namespace mtsflow::io {
namespace {

using test::bits;

struct ParsedEntry {
  std::string timestep, group, part, file, name;
};

/// The DataSet entries of a .pvd, read with VTK's XML parser; fails the test on a malformed file.
std::vector<ParsedEntry> parse_pvd(const std::filesystem::path& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  EXPECT_EQ(parser->Parse(), 1) << path;
  vtkXMLDataElement* root = parser->GetRootElement();
  std::vector<ParsedEntry> out;
  if (!root) return out;
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  EXPECT_STREQ(root->GetAttribute("byte_order"), "LittleEndian");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  EXPECT_NE(collection, nullptr);
  if (!collection) return out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    EXPECT_STREQ(e->GetName(), "DataSet");
    auto attribute = [e](const char* key) {
      const char* value = e->GetAttribute(key);
      return std::string(value ? value : "<missing>");
    };
    // vtkXMLDataParser drops attributes with empty values, such as group="".
    out.push_back({attribute("timestep"), e->GetAttribute("group") ? attribute("group") : "",
                   attribute("part"), attribute("file"),
                   e->GetAttribute("name") ? attribute("name") : ""});
  }
  return out;
}

TEST(VtkWriterPvd, SeriesReadsBackWithExactTimesAndRelativeFiles) {
  const auto folder = test::scratch_folder();
  mesh::Mesh m;
  test::add_reference_cell(m, mesh::CellType::prism);
  const mesh::Index tri[] = {0, 2, 1};
  m.add_boundary_face("floor", tri);

  const std::vector<double> times = {0.0, 0.1, 1.0 / 3.0, 2.5e-300, 12345.678901234567};
  PvdSeries series(folder / "run" / "flow.pvd");
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto volume = folder / "run" / "snap" / ("flow_" + std::to_string(k) + ".vtu");
    const auto surface = folder / "run" / "snap" / ("floor_" + std::to_string(k) + ".vtp");
    write_vtu(volume, m, {});
    write_vtp(surface, m, 0, {});
    series.add(times[k], 0, volume);
    series.add(times[k], 1, surface, "floor");
    series.write();
    EXPECT_EQ(parse_pvd(series.path()).size(), 2 * (k + 1));  // complete after every write
    EXPECT_FALSE(std::filesystem::exists(series.path().string() + ".tmp"));
  }

  const auto entries = parse_pvd(series.path());
  ASSERT_EQ(entries.size(), 2 * times.size());
  const std::string text = test::read_text(series.path());
  std::size_t groups = 0;
  for (auto at = text.find("group=\"\""); at != std::string::npos;
       at = text.find("group=\"\"", at + 1))
    ++groups;
  EXPECT_EQ(groups, entries.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    for (int part = 0; part < 2; ++part) {
      const ParsedEntry& e = entries[2 * k + static_cast<std::size_t>(part)];
      EXPECT_EQ(bits(std::strtod(e.timestep.c_str(), nullptr)), bits(times[k])) << e.timestep;
      EXPECT_EQ(e.group, "");
      EXPECT_EQ(e.part, std::to_string(part));
      EXPECT_EQ(e.file, (part == 0 ? "snap/flow_" : "snap/floor_") + std::to_string(k) +
                            (part == 0 ? ".vtu" : ".vtp"));
      EXPECT_EQ(e.name, part == 0 ? "" : "floor");
    }
  }
  EXPECT_EQ(series.entries().size(), entries.size());

  // Each file resolves beside the .pvd, as ParaView resolves it, and reads back.
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto file = series.path().parent_path() / entries[k].file;
    if (k % 2 == 0) {
      EXPECT_EQ(test::read_vtu(file)->GetNumberOfCells(), 1) << file;
    } else {
      EXPECT_EQ(test::read_vtp(file)->GetNumberOfCells(), 1) << file;
    }
  }
}

TEST(VtkWriterPvd, FilesOutsideThePvdFolderAndSpecialCharacters) {
  const auto folder = test::scratch_folder();
  PvdSeries series(folder / "pvd" / "series.pvd");
  series.add(1.0, 0, folder / "other" / "a&b \"c\".vtu", "wing <left>");
  series.add(2.0, 3, "/absolute/elsewhere.vtu");
  series.write();
  const auto entries = parse_pvd(series.path());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].file, "../other/a&b \"c\".vtu");
  EXPECT_EQ(entries[0].name, "wing <left>");
  EXPECT_EQ(entries[1].part, "3");
  EXPECT_EQ(entries[1].timestep, "2");
  const auto expected = std::filesystem::relative("/absolute/elsewhere.vtu", folder / "pvd");
  EXPECT_EQ(entries[1].file, expected.generic_string());
}

TEST(VtkWriterPvd, EmptySeriesIsAValidCollection) {
  PvdSeries series(test::scratch_folder() / "empty.pvd");
  series.write();
  EXPECT_TRUE(parse_pvd(series.path()).empty());
}

TEST(VtkWriterPvd, RejectsNonFiniteTimesAndNegativeParts) {
  PvdSeries series(test::scratch_folder() / "bad.pvd");
  EXPECT_THROW(series.add(std::numeric_limits<double>::quiet_NaN(), 0, "a.vtu"),
               std::invalid_argument);
  EXPECT_THROW(series.add(1.0, -1, "a.vtu"), std::invalid_argument);
  EXPECT_TRUE(series.entries().empty());
}

}  // namespace
}  // namespace mtsflow::io
