#include "io/flight_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/alloc_counter.h"
#include "support/scratch_dir.h"
#include "support/error_of.h"

namespace fs = std::filesystem;
using hongsim::io::CsvLogWriter;
using hongsim::io::flight_log_columns;
using hongsim::io::flight_log_required_columns;
using hongsim::io::FlightLog;
using hongsim::io::read_flight_log;
using hongsim::io::require_columns;

namespace {

using hongsim::testing_support::error_of;

using hongsim::testing_support::ScratchDir;
using hongsim::testing_support::slurp;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

TEST(IoFlightLog, RequiredColumnsAreTheDesignList) {
  const auto& cols = flight_log_required_columns();
  ASSERT_EQ(cols.size(), 48u);
  EXPECT_EQ(cols.front(), "t");
  EXPECT_EQ(cols[1], "pos_x");
  EXPECT_EQ(cols[4], "quat_w");
  EXPECT_EQ(cols[26], "thrust_cmd");
  EXPECT_EQ(cols[30], "C1");
  EXPECT_EQ(cols.back(), "battery_a");
  EXPECT_EQ(std::set<std::string>(cols.begin(), cols.end()).size(), cols.size());

  const auto with_extra = flight_log_columns({"ge_k"});
  ASSERT_EQ(with_extra.size(), 49u);
  EXPECT_EQ(with_extra.back(), "ge_k");
}

TEST(IoFlightLog, RoundTripIsBitExact) {
  ScratchDir dir("roundtrip");
  const fs::path file = dir.path / "runs" / "log.csv";  // parent created by the writer
  const auto columns = flight_log_columns({"extra_1", "extra_2"});
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> specials = {
      0.1 + 0.2, 1e-300, -0.0, 0.0, std::numeric_limits<double>::denorm_min(),
      -2.2250738585072014e-308,  // the longest shortest-round-trip text
      std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1e22,
      123456789012345678.0, 2.0 / 3.0, -1.0, 42.0, inf, -inf};

  std::vector<std::vector<double>> rows;
  for (std::size_t r = 0; r < 40; ++r) {
    std::vector<double> row(columns.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      row[c] = specials[(r * 7 + c) % specials.size()] * ((r % 3 == 0) ? 1.0 : -1.0);
    }
    rows.push_back(row);
  }
  rows[5][3] = std::nan("");
  rows[6][3] = -std::nan("");

  {
    CsvLogWriter writer(file, columns);
    for (const auto& row : rows) writer.write_row(row.data());
    EXPECT_EQ(writer.rows_written(), rows.size());
    writer.close();
  }

  const FlightLog log = read_flight_log(file);
  EXPECT_EQ(log.columns, columns);
  ASSERT_EQ(log.rows(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double got = log.data[c][r];
      if (std::isnan(rows[r][c])) {
        EXPECT_TRUE(std::isnan(got)) << "row " << r << " col " << columns[c];
      } else {
        EXPECT_TRUE(same_bits(got, rows[r][c]))
            << "row " << r << " col " << columns[c] << ": " << got << " vs " << rows[r][c];
      }
    }
  }
  EXPECT_EQ(&log.column("pos_x"), &log.data[1]);
}

TEST(IoFlightLog, MissingColumnsErrorNamesAllOfThem) {
  ScratchDir dir("missing");
  std::vector<std::string> cols = flight_log_required_columns();
  cols.erase(cols.begin() + 4);  // quat_w
  cols.erase(cols.begin() + 1);  // pos_x
  const fs::path file = dir.path / "log.csv";
  write_text(file, join(cols) + "\n");
  EXPECT_EQ(error_of([&] { read_flight_log(file); }),
            file.string() + ": missing required columns: pos_x, quat_w");

  const FlightLog log = read_flight_log(file, {});
  EXPECT_EQ(error_of([&] { require_columns(log, {"t", "yaw", "nope", "pos_x"}, "other.csv"); }),
            "other.csv: missing required columns: nope, pos_x");
  EXPECT_EQ(error_of([&] { require_columns(log, {"pos_x"}); }),
            file.string() + ": missing required columns: pos_x");
  EXPECT_NO_THROW(require_columns(log, {"t", "yaw"}));
}

TEST(IoFlightLog, AcceptsExtraColumnsInAnyOrder) {
  ScratchDir dir("extra");
  std::vector<std::string> cols = flight_log_required_columns();
  std::reverse(cols.begin(), cols.end());
  cols.insert(cols.begin() + 10, "vicon_marker_err");
  cols.push_back("note_id");
  std::string row;
  for (std::size_t c = 0; c < cols.size(); ++c) row += (c ? "," : "") + std::to_string(c);
  const fs::path file = dir.path / "measured.csv";
  write_text(file, join(cols) + "\n" + row + "\n");

  const FlightLog log = read_flight_log(file);
  ASSERT_EQ(log.rows(), 1u);
  EXPECT_EQ(log.column("battery_a")[0], 0.0);
  EXPECT_EQ(log.column("vicon_marker_err")[0], 10.0);
  EXPECT_EQ(log.column("t")[0], static_cast<double>(cols.size() - 2));
  EXPECT_EQ(log.column("note_id")[0], static_cast<double>(cols.size() - 1));
  EXPECT_EQ(error_of([&] { log.column("nope"); }), file.string() + ": no column 'nope'");
}

TEST(IoFlightLog, ReadsAnyCsvWithLenientSpellings) {
  ScratchDir dir("any");
  const fs::path file = dir.path / "stand.csv";
  // CRLF, blanks around fields, NaN/inf spellings, a leading '+', blank lines, no final EOL.
  write_text(file,
             " t , thrust \r\n0, nan\r\n\r\n0.5 ,NaN\r\n1,-nan\n2,+1.5e3\n3,-Infinity\n\n4,1");
  const FlightLog log = read_flight_log(file, {});
  ASSERT_EQ(log.columns, (std::vector<std::string>{"t", "thrust"}));
  ASSERT_EQ(log.rows(), 6u);
  EXPECT_EQ(log.column("t"), (std::vector<double>{0, 0.5, 1, 2, 3, 4}));
  const auto& thrust = log.column("thrust");
  EXPECT_TRUE(std::isnan(thrust[0]) && std::isnan(thrust[1]) && std::isnan(thrust[2]));
  EXPECT_EQ(thrust[3], 1500.0);
  EXPECT_EQ(thrust[4], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(thrust[5], 1.0);
}

TEST(IoFlightLog, MalformedLinesReportFileAndLineNumber) {
  ScratchDir dir("malformed");
  const fs::path file = dir.path / "bad.csv";
  const auto read = [&] { read_flight_log(file, {}); };

  write_text(file, "t,x\n0,1\n\n1,2,3\n");
  EXPECT_EQ(error_of(read), file.string() + ":4: expected 2 fields, got 3");

  write_text(file, "t,x\n0,1\n1,abc\n");
  EXPECT_EQ(error_of(read), file.string() + ":3: column x: not a number: 'abc'");

  write_text(file, "t,x\n0,1.5abc\n");
  EXPECT_EQ(error_of(read), file.string() + ":2: column x: not a number: '1.5abc'");

  write_text(file, "t,x\n0,\n");
  EXPECT_EQ(error_of(read), file.string() + ":2: column x: not a number: ''");

  write_text(file, "t,x,t\n");
  EXPECT_EQ(error_of(read), file.string() + ":1: duplicate column 't'");

  write_text(file, "");
  EXPECT_EQ(error_of(read), file.string() + ": empty file (no header row)");

  const fs::path none = dir.path / "none.csv";
  EXPECT_EQ(error_of([&] { read_flight_log(none); }).rfind(none.string() + ": cannot open", 0), 0u);
  const std::string dir_msg = error_of([&] { read_flight_log(dir.path); });
  EXPECT_EQ(dir_msg.rfind(dir.path.string() + ": cannot open", 0), 0u) << dir_msg;
}

TEST(IoFlightLog, RowsReachTheFileAsTheyAreWritten) {
  ScratchDir dir("flush");
  const fs::path file = dir.path / "live.csv";
  CsvLogWriter writer(file, {"t", "x"});
  EXPECT_EQ(read_flight_log(file, {}).rows(), 0u);  // header already on disk
  const double row0[] = {0.0, 1.25};
  const double row1[] = {0.005, -3.5};
  writer.write_row(row0);
  writer.write_row(row1);
  // Read by another reader while the writer is still open and never flushed explicitly.
  const FlightLog log = read_flight_log(file, {});
  ASSERT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.column("x"), (std::vector<double>{1.25, -3.5}));
}

TEST(IoFlightLogDeathTest, RowsSurviveACrashOfTheWriter) {
  ScratchDir dir("crash");
  const fs::path file = dir.path / "crash.csv";
  const auto write_three_rows_and_crash = [&file] {
    CsvLogWriter writer(file, {"t", "x"});
    for (int i = 0; i < 3; ++i) {
      const double row[] = {i * 0.01, i * 1.0};
      writer.write_row(row);
    }
    std::abort();  // no destructor, no close
  };
  EXPECT_EXIT(write_three_rows_and_crash(), testing::KilledBySignal(SIGABRT), "");
  const FlightLog log = read_flight_log(file, {});
  EXPECT_EQ(log.column("x"), (std::vector<double>{0.0, 1.0, 2.0}));
}

TEST(IoFlightLog, WriteRowDoesNotAllocate) {
  ScratchDir dir("noalloc");
  CsvLogWriter writer(dir.path / "log.csv", flight_log_columns({"extra"}));
  std::vector<double> row(writer.column_count(), -2.2250738585072014e-308);
  row[0] = std::nan("");

  // The binary's one counting allocator (tests/support/alloc_counter.h) must be live.
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  hongsim::test::CountAllocations count;
  for (int i = 0; i < 1000; ++i) writer.write_row(row.data());
  count.stop();
  EXPECT_EQ(count.counts().operator_new, 0u);
  EXPECT_EQ(count.counts().malloc, 0u);
  EXPECT_EQ(writer.rows_written(), 1000u);
}

TEST(IoFlightLog, WriterRejectsBadColumnsAndRows) {
  ScratchDir dir("writer_errors");
  const fs::path file = dir.path / "w.csv";
  EXPECT_EQ(error_of([&] { CsvLogWriter w(file, {}); }), file.string() + ": no columns");
  EXPECT_EQ(error_of([&] { CsvLogWriter w(file, {"t", "x", "t"}); }),
            file.string() + ": duplicate column 't'");
  EXPECT_EQ(error_of([&] { CsvLogWriter w(file, {"t", "a,b"}); }),
            file.string() + ": invalid column name 'a,b'");
  EXPECT_EQ(error_of([&] { CsvLogWriter w(file, {"t", " x"}); }),
            file.string() + ": invalid column name ' x'");

  CsvLogWriter w(file, {"t", "x"});
  EXPECT_EQ(error_of([&] { w.write_row(std::vector<double>{1.0}); }),
            file.string() + ": row has 1 values, expected 2");
  w.close();
  const double row[] = {0.0, 0.0};
  EXPECT_EQ(error_of([&] { w.write_row(row); }), file.string() + ": write after close");

  const fs::path blocked = file / "sub.csv";  // file is a regular file, not a directory
  EXPECT_EQ(error_of([&] { CsvLogWriter x(blocked, {"t"}); }).rfind(blocked.string() + ": ", 0),
            0u);
}
