// The full `hongsim paper` suite (label "long": ~2-3 min on 2 cores, not in CI's fast set;
// run it with `ctest --test-dir build -L long`). It must fly every experiment without a
// failed run and keep the comparisons that go the paper's way (13 of 15, session 5), and check
// the model against Table I's hover current (session 6).
#include <gtest/gtest.h>

#include "experiments/paper_suite.h"
#include "io/json_file.h"
#include "io/read_file.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

TEST(PaperSuiteLong, EveryExperimentFliesAndTheRecordedDirectionsHold) {
  testing_support::ScratchDir dir("paper_long");
  PaperOptions o;
  o.out_dir = dir.path;
  o.quiet = true;
  run_paper_suite(o);
  const nlohmann::json j = io::read_json(dir.path / "paper.json");
  EXPECT_TRUE(j["failed_runs"].empty()) << j["failed_runs"].dump();
  int matches = 0, counted = 0;
  for (const auto& c : j["comparisons"]) {
    if (c["direction_matches"].is_boolean()) {
      ++counted;
      matches += c["direction_matches"].get<bool>();
    }
    // The required outcomes that the simulation meets (session 5; not: the transition's
    // pitch overshoot, 2.3 deg against <= 2).
    for (const char* id : {"takeoff_att.pitch_err_max_deg", "takeoff_att.pitch_err_max_deg_cea_pedestal",
                           "takeoff_pos.x_err_max_m", "figure8.yaw_err_median_deg", "figure8.yaw_err_max_deg",
                           "wind_step_x.yaw_err_max_deg", "wind_step_y.yaw_err_max_deg", "transition.speed_max_m_s"})
      if (c["id"] == id) {
        EXPECT_TRUE(c["requirement_met"].get<bool>()) << id;
      }
  }
  EXPECT_EQ(counted, 15);
  // Elevon commands per run: never past the mixers' 30 deg limit; the 95th percentile below
  // the largest.
  ASSERT_EQ(j["elevon_command_max_deg"].size(), 15u);
  for (const auto& [run, peak] : j["elevon_command_max_deg"].items()) {
    EXPECT_LE(peak.get<double>(), 30.0 + 1e-9) << run;
    EXPECT_LE(j["elevon_command_p95_deg"][run].get<double>(), peak.get<double>()) << run;
  }
  EXPECT_GE(matches, 13);  // 13 of 15 (session 5)
  // The report lists each recorded reason once: under the disagreements or under what an
  // agreement hangs on (the figure of eight's yaw: whose velocity the heading follows).
  const std::string report = io::read_file(dir.path / "report.md");
  const auto agreements = report.find("## What the agreements hang on");
  ASSERT_NE(agreements, std::string::npos);
  EXPECT_LT(report.find("**transition.pitch_min_deg**"), agreements);
  EXPECT_GT(report.find("**figure8.yaw_err_median_deg**"), agreements);
  // Table I's currents as model checks: the hover current agrees (powertrain and rotors), the
  // cruise current's reason sits where its agreement puts it.
  for (const auto& c : j["comparisons"]) {
    if (c["id"] == "cruise.hover_battery_a_mean") {
      EXPECT_TRUE(c["agrees"].get<bool>()) << c.dump();
    }
    if (c["id"] == "cruise.battery_a_mean") {
      const bool agrees = c["agrees"].get<bool>();
      EXPECT_EQ(report.find("**cruise.battery_a_mean**") > agreements, agrees);
    }
  }
}

}  // namespace
}  // namespace hongsim
