// History files across restarts and crashes: open_append truncation, rows surviving a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "csv_parse.hpp"
#include "engine/core/error.hpp"
#include "io/hdf5/history.hpp"
#include "scratch.hpp"

namespace mtsflow::io {
namespace {

using test::parse_csv;
using test::read_text;
using test::scratch_folder;

const std::vector<Column> columns{{"cl", ""}, {"h", "m"}};

void append_rows(History& history, std::int64_t first, std::int64_t last, double offset) {
  for (std::int64_t step = first; step <= last; ++step) {
    const double s = static_cast<double>(step);
    history.append(step, 0.01 * s, std::vector<double>{offset + s, offset - s});
  }
}

TEST(HistoryRestart, OpenAppendDropsRowsAfterTheCheckpointStep) {
  const std::string path = (scratch_folder() / "restart.h5").string();
  {
    History history = History::create(path, columns);
    append_rows(history, 1, 100, 0.0);
  }
  {
    History history = History::open_append(path, columns, 60);
    EXPECT_EQ(history.rows(), 60u);
    EXPECT_THROW(append_rows(history, 60, 60, 0.0), std::invalid_argument);
    append_rows(history, 61, 80, 1000.0);
  }
  const HistoryData data = read_history(path);
  const test::CsvTable csv = parse_csv(read_text(history_csv_path(path)));
  ASSERT_EQ(data.rows(), 80u);
  ASSERT_EQ(csv.step.size(), 80u);
  EXPECT_EQ(data.columns, columns);
  for (std::size_t r = 0; r < 80; ++r) {
    const std::int64_t step = static_cast<std::int64_t>(r) + 1;
    const double offset = step <= 60 ? 0.0 : 1000.0;
    EXPECT_EQ(data.step[r], step);
    EXPECT_EQ(csv.step[r], step);
    EXPECT_EQ(data.values[0][r], offset + static_cast<double>(step));
    EXPECT_EQ(csv.values[1][r], offset - static_cast<double>(step));
    EXPECT_EQ(csv.time_s[r], data.time_s[r]);
  }
}

TEST(HistoryRestart, TruncatingBeforeTheFirstRowLeavesOnlyTheHeader) {
  const std::string path = (scratch_folder() / "restart.h5").string();
  {
    History history = History::create(path, columns);
    append_rows(history, 1, 10, 0.0);
  }
  History::open_append(path, 0).close();
  EXPECT_EQ(read_history(path).rows(), 0u);
  EXPECT_EQ(read_text(history_csv_path(path)), "step,time_s,cl,h [m]\n");
}

TEST(HistoryRestart, OpenAppendChecksTheColumns) {
  const std::string path = (scratch_folder() / "restart.h5").string();
  History::create(path, columns).close();
  try {
    History::open_append(path, {{"cl", ""}, {"h", "ft"}}, 0);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("column 2 is 'h' [m], expected 'h' [ft]"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(History::open_append(path, {{"cl", ""}}, 0), InputError);
  EXPECT_THROW(History::open_append(path + ".missing", 0), InputError);
}

// A process that dies without closing anything (no destructors, no HDF5 shutdown) keeps every
// row it appended, in both files.
TEST(HistoryRestart, RowsSurviveACrash) {
  const std::string path = (scratch_folder() / "crash.h5").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    History history = History::create(path, columns);
    append_rows(history, 1, 37, 0.0);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  const HistoryData data = read_history(path);
  ASSERT_EQ(data.rows(), 37u);
  EXPECT_EQ(data.values[1].back(), -37.0);
  EXPECT_EQ(parse_csv(read_text(history_csv_path(path))).step.size(), 37u);
  History history = History::open_append(path, columns, 37);
  append_rows(history, 38, 40, 0.0);
  history.close();
  EXPECT_EQ(read_history(path).rows(), 40u);
}

}  // namespace
}  // namespace mtsflow::io
