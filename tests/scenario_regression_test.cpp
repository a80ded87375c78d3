// Short versions of every experiment of the paper (scenarios/*.yaml, duration shortened),
// flown with seed 1, against the values this code measured. The tolerance of each metric
// is 4 standard deviations of its seed-to-seed spread (seeds 1-5: sensor and mocap noise,
// the run-to-run residual of a real experiment) or 1 % of the value, whichever is larger;
// the spread is listed with each case. A physics or controller change that moves a result
// by more fails here and must update the table on purpose (with the paper report).
// Also checked: the paper's directions that the simulation reproduces (scenarios/paper.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

struct Expected {
  const char* metric;
  double value;  // seed 1
  double sd;     // seed-to-seed standard deviation, seeds 1-5
};

struct ShortRun {
  const char* scenario;
  double duration_s;
  std::vector<Expected> expected;
};

// Measured 2026-12-13 (session 2).
const std::vector<ShortRun> kRuns = {
    {"takeoff_att_sea_ground", 4, {{"pitch_err_max_deg", 0.5865, 0.0073}}},
    {"takeoff_att_cea_ground", 4, {{"pitch_err_max_deg", 1.6245, 0.0191}}},
    {"takeoff_att_cea_pedestal", 4, {{"pitch_err_max_deg", 0.3896, 0.0096}}},
    {"takeoff_pos_sea", 5, {{"x_err_max_m", 0.0135, 0.0019}, {"pitch_err_max_deg", 1.3258, 0.1052}}},
    {"takeoff_pos_cea", 5, {{"x_err_max_m", 0.0700, 0.0043}, {"pitch_err_max_deg", 3.9136, 0.2309}}},
    {"figure8_sea", 12, {{"pos_err_median_cm", 14.1409, 0.1284}, {"yaw_err_median_deg", 4.4515, 0.0165}}},
    {"figure8_cea", 12, {{"pos_err_median_cm", 16.8273, 0.2071}, {"yaw_err_median_deg", 4.0412, 0.0421}}},
    {"wind_hover_sea", 10, {{"x_err_median_cm", 39.3012, 0.1175}, {"pitch_err_max_deg", 2.1310, 0.1533}}},
    {"wind_hover_cea", 10, {{"x_err_median_cm", 12.5418, 0.3398}, {"pitch_err_max_deg", 6.7323, 0.2207}}},
    {"wind_step_x_sea", 18, {{"yaw_err_max_deg", 5.6839, 0.0562}, {"roll_err_max_deg", 1.9968, 0.1032}}},
    {"wind_step_x_cea", 18, {{"yaw_err_max_deg", 36.0340, 1.7337}, {"roll_err_max_deg", 4.7881, 0.1556}}},
    {"wind_step_y_sea", 18, {{"yaw_err_max_deg", 10.1360, 0.0784}}},
    {"wind_step_y_cea", 18, {{"yaw_err_max_deg", 17.1880, 0.8858}}},
    {"transition_sea", 7, {{"pitch_min_deg", -89.9812, 0.0029}, {"speed_max_m_s", 21.1754, 0.0522}}},
};

std::map<std::string, double> fly(const ShortRun& c) {
  Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / (std::string(c.scenario) + ".yaml"),
                             {"duration=" + std::to_string(c.duration_s)});
  testing_support::ScratchDir dir(std::string("regression_") + c.scenario);
  RunOptions o;
  o.out_dir = dir.path;
  o.quiet = true;
  o.plots = false;
  o.seed = 1;
  std::map<std::string, double> out;
  for (const MetricResult& m : run_scenario(s, o).metrics) out[m.id] = m.value;
  return out;
}

class ShortScenario : public testing::TestWithParam<ShortRun> {};

TEST_P(ShortScenario, MatchesItsMeasuredValues) {
  const ShortRun& c = GetParam();
  const std::map<std::string, double> got = fly(c);
  for (const Expected& e : c.expected) {
    ASSERT_TRUE(got.count(e.metric)) << e.metric;
    const double tol = std::max(4 * e.sd, 0.01 * std::fabs(e.value));
    EXPECT_NEAR(got.at(e.metric), e.value, tol) << c.scenario << " " << e.metric;
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, ShortScenario, testing::ValuesIn(kRuns),
                         [](const testing::TestParamInfo<ShortRun>& i) { return std::string(i.param.scenario); });

// The paper's directions that the simulation reproduces hold for every value inside the
// tolerance bands above: so whenever all ShortScenario cases pass, they hold for the runs.
TEST(ShortScenarioDirections, SeaBeatsCeaWhereThePaperSaysAndTheSimulationAgrees) {
  struct Band { double lo, hi; };
  auto band = [](const char* scenario, const char* metric) {
    for (const ShortRun& r : kRuns)
      if (std::string(r.scenario) == scenario)
        for (const Expected& e : r.expected)
          if (std::string(e.metric) == metric) {
            const double tol = std::max(4 * e.sd, 0.01 * std::fabs(e.value));
            return Band{e.value - tol, e.value + tol};
          }
    ADD_FAILURE() << scenario << " " << metric;
    return Band{0, 0};
  };
  // Take-off in attitude mode: CEA on the ground >= 2.5x SEA and >= 2.5x CEA on the pedestal
  // (issue 3). Position-mode take-off: SEA well below CEA (the paper's 15 % is not reached:
  // report). Wind steps: SEA's yaw error well below CEA's.
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_sea_ground", "pitch_err_max_deg").hi);
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_cea_pedestal", "pitch_err_max_deg").hi);
  EXPECT_LT(band("takeoff_pos_sea", "x_err_max_m").hi, 0.5 * band("takeoff_pos_cea", "x_err_max_m").lo);
  EXPECT_LT(band("wind_step_x_sea", "yaw_err_max_deg").hi, 0.5 * band("wind_step_x_cea", "yaw_err_max_deg").lo);
  EXPECT_LT(band("wind_step_y_sea", "yaw_err_max_deg").hi, band("wind_step_y_cea", "yaw_err_max_deg").lo);
}

}  // namespace
}  // namespace hongsim
