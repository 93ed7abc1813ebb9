// History files: bit-exact round trips through HDF5 and the CSV copy, units, argument checks.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "csv_parse.hpp"
#include "engine/core/error.hpp"
#include "io/hdf5/history.hpp"
#include "scratch.hpp"

namespace mtsflow::io {
namespace {

using test::parse_csv;
using test::read_text;
using test::scratch_folder;

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

// Values that need all 17 digits, of both signs and many magnitudes.
double sample(std::size_t row, std::size_t column) {
  const double r = static_cast<double>(row);
  switch (column) {
    case 0:
      return std::sin(0.001 * r) / 3.0;
    case 1:
      return -1.0e-300 * (r + 1.0) / 7.0;
    default:
      return std::exp(0.01 * r) * 1.0e10 / 11.0;
  }
}

const std::vector<Column> three_columns{{"lift_N", "N"}, {"alpha", "rad"}, {"q1", ""}};

TEST(HistoryFile, TenThousandRowsReadBackBitExactly) {
  const std::string path = (scratch_folder() / "history.h5").string();
  constexpr std::size_t rows = 10000;
  {
    History history = History::create(path, three_columns);
    for (std::size_t r = 0; r < rows; ++r) {
      const double values[3] = {sample(r, 0), sample(r, 1), sample(r, 2)};
      history.append(static_cast<std::int64_t>(r), 1.0e-3 * static_cast<double>(r) / 3.0, values);
    }
    EXPECT_EQ(history.rows(), rows);
    history.close();
  }
  const HistoryData data = read_history(path);
  ASSERT_EQ(data.rows(), rows);
  EXPECT_EQ(data.columns, three_columns);
  const test::CsvTable csv = parse_csv(read_text(history_csv_path(path)));
  ASSERT_EQ(csv.step.size(), rows);
  EXPECT_EQ(csv.header,
            (std::vector<std::string>{"step", "time_s", "lift_N [N]", "alpha [rad]", "q1"}));
  for (std::size_t r = 0; r < rows; ++r) {
    const double time_s = 1.0e-3 * static_cast<double>(r) / 3.0;
    ASSERT_EQ(data.step[r], static_cast<std::int64_t>(r));
    ASSERT_EQ(csv.step[r], static_cast<std::int64_t>(r));
    ASSERT_EQ(bits(data.time_s[r]), bits(time_s));
    ASSERT_EQ(bits(csv.time_s[r]), bits(time_s));
    for (std::size_t c = 0; c < 3; ++c) {
      ASSERT_EQ(bits(data.values[c][r]), bits(sample(r, c))) << "row " << r << " column " << c;
      ASSERT_EQ(bits(csv.values[c][r]), bits(sample(r, c))) << "row " << r << " column " << c;
    }
  }
}

TEST(HistoryFile, SpecialValuesRoundTripInBothFiles) {
  const std::string path = (scratch_folder() / "special.h5").string();
  const std::vector<double> specials{-0.0,
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::lowest(),
                                     std::numeric_limits<double>::min(),
                                     0.1};
  {
    History history = History::create(path, {{"x", "m"}});
    for (std::size_t i = 0; i < specials.size(); ++i)
      history.append(static_cast<std::int64_t>(i), specials[i], std::span(&specials[i], 1));
    history.append(100, 0.0, std::vector<double>{std::numeric_limits<double>::quiet_NaN()});
  }
  const HistoryData data = read_history(path);
  const test::CsvTable csv = parse_csv(read_text(history_csv_path(path)));
  ASSERT_EQ(data.rows(), specials.size() + 1);
  ASSERT_EQ(csv.step.size(), specials.size() + 1);
  for (std::size_t i = 0; i < specials.size(); ++i) {
    EXPECT_EQ(bits(data.column("x")[i]), bits(specials[i]));
    EXPECT_EQ(bits(csv.values[0][i]), bits(specials[i]));
    EXPECT_EQ(bits(csv.time_s[i]), bits(specials[i]));
  }
  EXPECT_TRUE(std::isnan(data.values[0].back()));
  EXPECT_TRUE(std::isnan(csv.values[0].back()));
}

TEST(HistoryFile, StoresUnitsAndColumnOrder) {
  const std::string path = (scratch_folder() / "units.h5").string();
  const std::vector<Column> columns{
      {"zeta", "kg/m^3"}, {"alpha", "deg"}, {"mode 2", ""}, {"beta", "N m"}};
  History::create(path, columns).append(0, 0.5, std::vector<double>{1, 2, 3, 4});
  const HistoryData data = read_history(path);
  EXPECT_EQ(data.columns, columns);
  EXPECT_EQ(data.column("beta"), std::vector<double>{4.0});
  EXPECT_THROW(static_cast<void>(data.column("gamma")), std::out_of_range);
  EXPECT_EQ(read_text(history_csv_path(path)),
            "step,time_s,zeta [kg/m^3],alpha [deg],mode 2,beta [N m]\n0,0.5,1,2,3,4\n");
}

TEST(HistoryFile, NoColumnsIsAllowed) {
  const std::string path = (scratch_folder() / "empty.h5").string();
  {
    History history = History::create(path, {});
    history.append(3, 1.5, {});
  }
  const HistoryData data = read_history(path);
  EXPECT_TRUE(data.columns.empty());
  EXPECT_EQ(data.step, std::vector<std::int64_t>{3});
  EXPECT_EQ(read_text(history_csv_path(path)), "step,time_s\n3,1.5\n");
}

void expect_invalid_column(const std::vector<Column>& columns, const std::string& named) {
  const std::string path = (scratch_folder() / "bad.h5").string();
  try {
    History::create(path, columns);
    ADD_FAILURE() << "no exception for column '" << named << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
  }
}

TEST(HistoryFile, RejectsBadColumnNames) {
  expect_invalid_column({{"cl", ""}, {"cd", ""}, {"cl", "N"}}, "'cl' appears twice");
  expect_invalid_column({{"", "N"}}, "empty");
  expect_invalid_column({{"a/b", ""}}, "'a/b'");
  expect_invalid_column({{"a,b", ""}}, "'a,b'");
  expect_invalid_column({{"step", ""}}, "'step'");
  expect_invalid_column({{"x", "m\n"}}, "control character");
}

TEST(HistoryFile, AppendChecksItsArguments) {
  const std::string path = (scratch_folder() / "args.h5").string();
  History history = History::create(path, three_columns);
  try {
    history.append(0, 0.0, std::vector<double>{1.0, 2.0});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("expected 3 values, found 2"), std::string::npos)
        << error.what();
  }
  history.append(5, 0.0, std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_THROW(history.append(5, 0.1, std::vector<double>{1.0, 2.0, 3.0}), std::invalid_argument);
  history.append(6, 0.1, std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_EQ(history.rows(), 2u);
}

TEST(HistoryFile, UnwritableFolderIsRunErrorNamingTheFile) {
  const auto folder = scratch_folder();
  test::write_text(folder / "plain_file", "not a folder");
  const std::string path = (folder / "plain_file" / "history.h5").string();
  try {
    History::create(path, three_columns);
    ADD_FAILURE() << "no exception";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace mtsflow::io
