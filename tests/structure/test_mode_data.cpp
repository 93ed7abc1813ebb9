// io/modes: the mode-table reader on the AGARD file and on small broken files.
#include <gtest/gtest.h>

#include <string>

#include "io/modes/modes_csv.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::io {
namespace {

using structure::test::input_error_of;
using structure::test::scratch_folder;
using structure::test::write_file;

const std::string header = "# a comment\nnode,x_m,y_m,dz_mode1,dz_mode2\n";

TEST(ModeData, ReadsTheAgardTable) {
  const structure::ModeShapes s = read_modes_csv(structure::test::agard_modes_file(), 6);
  ASSERT_EQ(s.node_count(), 121);
  ASSERT_EQ(s.mode_count(), 6);
  EXPECT_EQ(s.node_ids.front(), 1);
  EXPECT_EQ(s.node_ids.back(), 121);
  EXPECT_DOUBLE_EQ(s.nodes_m[1].x, 0.055778);
  EXPECT_DOUBLE_EQ(s.nodes_m[120].x, 1.177595);
  EXPECT_DOUBLE_EQ(s.nodes_m[120].y, 0.762);
  EXPECT_DOUBLE_EQ(s.nodes_m[120].z, 0.0);
  EXPECT_DOUBLE_EQ(s.dz(0, 0), -0.003098);
  EXPECT_DOUBLE_EQ(s.dz(120, 3), 7.858810);
  EXPECT_DOUBLE_EQ(s.dz(120, 5), 0.027355);
  const structure::ModeShapes four = read_modes_csv(structure::test::agard_modes_file(), 4);
  EXPECT_EQ(four.mode_count(), 4);
  EXPECT_EQ(four.dz, s.dz.leftCols(4));
}

TEST(ModeData, HeaderlessCrlfAndSpacesAreAccepted) {
  const auto file = write_file(scratch_folder() / "m.csv",
                               "1, 0.0, 0.0, 0.1\r\n\r\n2,1.0,0.0,+0.2\r\n3,0.0,1.0,-3e-1\r\n");
  const structure::ModeShapes s = read_modes_csv(file, 1);
  ASSERT_EQ(s.node_count(), 3);
  EXPECT_DOUBLE_EQ(s.dz(2, 0), -0.3);
  EXPECT_DOUBLE_EQ(s.dz(1, 0), 0.2);
}

TEST(ModeData, MissingFileNamesFile) {
  const auto file = scratch_folder() / "absent.csv";
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 4); }),
                    file.string() + ": cannot open the mode data file");
}

TEST(ModeData, WrongColumnCountNamesLine) {
  const auto file =
      write_file(scratch_folder() / "m.csv", header + "1,0,0,0.1,0.2\n2,1,0,0.1\n3,0,1,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 2); }),
                    file.string() + ":4: wrong column count: expected 5 columns, found 4");
}

TEST(ModeData, NonNumericValueNamesLineAndColumn) {
  const auto file = write_file(scratch_folder() / "m.csv",
                               header + "1,0,0,0.1,0.2\n2,1,0,abc,0.2\n3,0,1,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(
      input_error_of([&] { read_modes_csv(file, 2); }),
      file.string() + ":4:4: value (dz_mode1): expected a finite number, found 'abc'");
  const auto nan_file = write_file(scratch_folder() / "n.csv", header + "1,0,nan,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(nan_file, 2); }),
                    ":3:3: value (y_m): expected a finite number, found 'nan'");
  const auto id_file = write_file(scratch_folder() / "i.csv", header + "1.5,0,0,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(id_file, 2); }),
                    ":3:1: node id (node): expected an integer, found '1.5'");
}

TEST(ModeData, FewerModesThanRequestedNamesFile) {
  const auto file = write_file(scratch_folder() / "m.csv", header + "1,0,0,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 4); }),
                    file.string() +
                        ":2: missing mode data: 4 modes requested, expected 7 columns (node, "
                        "x_m, y_m, dz per mode), found 5 in the header");
  const auto bare = write_file(scratch_folder() / "b.csv", "1,0,0,0.1\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(bare, 2); }),
                    ":1: missing mode data: 2 modes requested");
}

TEST(ModeData, DuplicatedNodesNameBothLines) {
  const auto file = write_file(scratch_folder() / "m.csv",
                               header + "1,0,0,0.1,0.2\n2,1,0,0.1,0.2\n1,0,1,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 2); }),
                    file.string() + ":5:1: duplicated node: node 1 is already given at line 3");
  const auto same_place = write_file(scratch_folder() / "p.csv",
                                     header + "1,0,0,0.1,0.2\n2,1,0,0.1,0.2\n3,1.0,0.0,0.1,0.2\n");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(same_place, 2); }),
                    ":5:2: duplicated node: the position of node 3 is already given at line 4");
}

TEST(ModeData, EmptyFileAndBadCountAreErrors) {
  const auto file = write_file(scratch_folder() / "m.csv", header);
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 2); }),
                    ": expected rows of mode data, found none");
  EXPECT_HAS_SUBSTR(input_error_of([&] { read_modes_csv(file, 0); }),
                    "expected at least 1 mode to read");
}

}  // namespace
}  // namespace mtsflow::io
