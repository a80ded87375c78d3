// Reading measured data (src/gap/measured_log.h): the checks a flight-test engineer's tools
// make before trusting a log, each failure one line naming the column and the row (1-based
// data row): a missing required column, time that does not increase, a NaN, a column in
// degrees, a log shorter than the scenario. Extra columns are fine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "gap/measured_log.h"
#include "gap/measurement.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;

std::vector<double>& col(io::FlightLog& log, const std::string& name) {
  const auto it = std::find(log.columns.begin(), log.columns.end(), name);
  if (it == log.columns.end()) throw std::runtime_error("no column " + name);
  return log.data[it - log.columns.begin()];
}

// A valid measured log: 2 s at 200 Hz (last row t = 1.995), hovering, level.
io::FlightLog valid_log() {
  io::FlightLog log;
  log.columns = measured_columns();
  const std::size_t n = 400;
  log.data.assign(log.columns.size(), std::vector<double>(n, 0.0));
  for (std::size_t r = 0; r < n; ++r) {
    col(log, "t")[r] = r / 200.0;
    col(log, "pos_z")[r] = 1.0;
    col(log, "quat_w")[r] = 1.0;
    col(log, "pitch")[r] = 0.02;
    col(log, "rotor_angle1")[r] = std::fmod(0.5 * r, 2 * M_PI);
    col(log, "rotor_angle2")[r] = std::fmod(0.5 * r + 1, 2 * M_PI);
    col(log, "battery_v")[r] = 24;
  }
  return log;
}

void erase_column(io::FlightLog& log, const std::string& name) {
  const auto it = std::find(log.columns.begin(), log.columns.end(), name);
  log.data.erase(log.data.begin() + (it - log.columns.begin()));
  log.columns.erase(it);
}

struct GapMeasuredLog : ::testing::Test {
  ScratchDir dir{"gap_measured_log"};
  std::filesystem::path write(const io::FlightLog& log, const std::string& name = "log.csv") {
    const auto p = dir.path / name;
    write_measured_log(p, log);
    return p;
  }
  std::string error(const io::FlightLog& log, double duration = 2.0) {
    const auto p = write(log);
    const std::string e = error_of([&] { read_measured_log(p, duration); });
    EXPECT_EQ(e.find('\n'), std::string::npos) << "not one line: " << e;
    if (!e.empty()) {
      EXPECT_CONTAINS(e, "log.csv");  // names the file
    }
    return e;
  }
};

TEST_F(GapMeasuredLog, AcceptsAValidLogWithExtraColumns) {
  io::FlightLog log = valid_log();
  ASSERT_EQ(error(log), "");
  log.columns.push_back("px4_vibration_metric");
  log.data.push_back(std::vector<double>(log.rows(), 0.25));
  log.columns.insert(log.columns.begin() + 3, "my_notes");  // in the middle, too
  log.data.insert(log.data.begin() + 3, std::vector<double>(log.rows(), -7.0));
  const auto p = write(log);
  io::FlightLog read;
  ASSERT_NO_THROW(read = read_measured_log(p, 2.0));
  EXPECT_EQ(read.rows(), 400u);
  EXPECT_TRUE(read.has_column("px4_vibration_metric"));
  EXPECT_EQ(read.column("pos_z"), log.column("pos_z"));
  // Degree-like values in an extra column are none of its business.
  col(log, "my_notes")[5] = 720;
  EXPECT_EQ(error(log), "");
}

TEST_F(GapMeasuredLog, RejectsAMissingRequiredColumnByName) {
  for (const char* name : {"quat_w", "battery_a", "rotor_angle2"}) {
    io::FlightLog log = valid_log();
    erase_column(log, name);
    const std::string e = error(log);
    ASSERT_NE(e, "") << name;
    EXPECT_CONTAINS(e, name);
  }
}

TEST_F(GapMeasuredLog, RejectsTimeThatDoesNotIncreaseNamingTheRow) {
  io::FlightLog log = valid_log();
  col(log, "t")[10] = col(log, "t")[9];  // data row 11 repeats row 10's time
  std::string e = error(log);
  EXPECT_CONTAINS(e, "'t'");
  EXPECT_CONTAINS(e, "row 11");
  log = valid_log();
  col(log, "t")[200] = 0.5;  // backwards
  e = error(log);
  EXPECT_CONTAINS(e, "'t'");
  EXPECT_CONTAINS(e, "row 201");
}

TEST_F(GapMeasuredLog, RejectsANanNamingTheColumnAndRow) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    io::FlightLog log = valid_log();
    col(log, "vel_y")[7] = bad;  // data row 8
    const std::string e = error(log);
    EXPECT_CONTAINS(e, "'vel_y'");
    EXPECT_CONTAINS(e, "row 8");
  }
}

TEST_F(GapMeasuredLog, RejectsAnAngleColumnInDegrees) {
  io::FlightLog log = valid_log();
  for (double& p : col(log, "pitch")) p = 30;  // logged in degrees
  std::string e = error(log);
  EXPECT_CONTAINS(e, "'pitch'");
  EXPECT_CONTAINS(e, "row 1");
  EXPECT_CONTAINS(e, "degrees");
  log = valid_log();
  col(log, "pitch")[41] = 30;  // one row in degrees
  e = error(log);
  EXPECT_CONTAINS(e, "'pitch'");
  EXPECT_CONTAINS(e, "row 42");
  EXPECT_CONTAINS(e, "degrees");
  log = valid_log();
  col(log, "rotor_angle1")[3] = 200;  // encoder angle in degrees
  e = error(log);
  EXPECT_CONTAINS(e, "'rotor_angle1'");
  EXPECT_CONTAINS(e, "degrees");
  // A pitch of 3 rad (a tail-sitter on its back) is still radians.
  log = valid_log();
  col(log, "pitch")[3] = -3.0;
  EXPECT_EQ(error(log), "");
}

TEST_F(GapMeasuredLog, RejectsALogShorterThanTheScenario) {
  const io::FlightLog log = valid_log();  // ends at 1.995 s
  EXPECT_EQ(error(log, 2.0), "");
  const std::string e = error(log, 5.0);
  ASSERT_NE(e, "");
  EXPECT_CONTAINS(e, "1.995");
  EXPECT_CONTAINS(e, "5");
  EXPECT_CONTAINS(e, "duration");
}

TEST_F(GapMeasuredLog, RejectsANonNumericField) {
  write(valid_log());
  std::ifstream in(dir.path / "log.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::ofstream(dir.path / "bad.csv") << header << "\n" << "x" << first.substr(first.find(',')) << "\n";
  const std::string e = error_of([&] { read_measured_log(dir.path / "bad.csv", 0.0); });
  EXPECT_CONTAINS(e, "bad.csv");
}

}  // namespace
}  // namespace hongsim::gap
