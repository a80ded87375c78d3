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
#include <ostream>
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

// Measured 2026-12-13 (session 6: the pod and the gear get their aerodynamics, body_aero;
// session 5: the figure of eight's heading follows the estimated velocity;
// session 4: elevon_ground_effect follows the stagnation-flow law,
// 6 % of the elevon moment left standing; session 3: the elevons carry the flap's share of the
// section load; the transition ends at 9.6 m/s; SEA's position gains 2.2 / 5.0).
// scripts/measure_regression.py re-measures this table.
const std::vector<ShortRun> kRuns = {
    {"takeoff_att_sea_ground", 4, {{"pitch_err_max_deg", 0.6056, 0.0061}}},
    {"takeoff_att_cea_ground", 4, {{"pitch_err_max_deg", 8.7260, 0.1217}}},
    {"takeoff_att_cea_pedestal", 4, {{"pitch_err_max_deg", 0.3567, 0.0071}}},
    {"takeoff_pos_sea", 5, {{"x_err_max_m", 0.0088, 0.0020}, {"pitch_err_max_deg", 1.8452, 0.2460}}},
    {"takeoff_pos_cea", 5, {{"x_err_max_m", 0.3029, 0.0315}, {"pitch_err_max_deg", 23.3646, 1.9661}}},
    {"figure8_sea", 12, {{"pos_err_median_cm", 4.9628, 0.1054}, {"yaw_err_median_deg", 7.1231, 0.2593}, {"yaw_err_max_deg", 64.2989, 0.8991}}},
    {"figure8_cea", 12, {{"pos_err_median_cm", 8.2965, 0.4424}, {"yaw_err_median_deg", 10.5606, 0.3941}, {"yaw_err_max_deg", 90.6741, 1.2848}}},
    {"wind_hover_sea", 10, {{"x_err_median_cm", 11.4146, 0.0626}, {"pitch_err_max_deg", 2.3488, 0.2740}}},
    {"wind_hover_cea", 10, {{"x_err_median_cm", 12.6589, 0.2290}, {"pitch_err_max_deg", 2.4424, 0.3119}}},
    {"wind_step_x_sea", 18, {{"yaw_err_max_deg", 4.0790, 0.1334}, {"roll_err_max_deg", 3.4132, 0.1206}}},
    {"wind_step_x_cea", 18, {{"yaw_err_max_deg", 125.6256, 10.5102}, {"roll_err_max_deg", 35.8922, 1.1910}}},
    {"wind_step_y_sea", 18, {{"yaw_err_max_deg", 8.0928, 0.3338}}},
    {"wind_step_y_cea", 18, {{"yaw_err_max_deg", 21.7077, 1.5257}}},
    {"cruise_sea", 12, {{"battery_a_mean", 18.9231, 0.0675}, {"pitch_mean_deg", -42.0881, 0.0341}}},
    {"transition_sea", 7, {{"pitch_min_deg", -67.3636, 0.0522}, {"speed_max_m_s", 9.6164, 0.0078}}},
};

// 4 standard deviations of the seed spread or 1 % of the value.
double tolerance(const Expected& e) { return std::max(4 * e.sd, 0.01 * std::fabs(e.value)); }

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

// gtest prints the parameter in test listings: the scenario, not its bytes.
void PrintTo(const ShortRun& r, std::ostream* os) { *os << r.scenario; }

class ShortScenario : public testing::TestWithParam<ShortRun> {};

TEST_P(ShortScenario, MatchesItsMeasuredValues) {
  const ShortRun& c = GetParam();
  const std::map<std::string, double> got = fly(c);
  for (const Expected& e : c.expected) {
    ASSERT_TRUE(got.count(e.metric)) << e.metric;
    EXPECT_NEAR(got.at(e.metric), e.value, tolerance(e)) << c.scenario << " " << e.metric;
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
          if (std::string(e.metric) == metric) return Band{e.value - tolerance(e), e.value + tolerance(e)};
    ADD_FAILURE() << scenario << " " << metric;
    return Band{0, 0};
  };
  // The required take-off ratios, over the bands: in attitude mode CEA on the ground
  // >= 2.5x SEA and >= 2.5x CEA on the pedestal (at seed 1 14x and 25x); in position mode
  // SEA's x error <= 15 % of CEA's (3 % at seed 1). Figure of eight and both wind steps: SEA's
  // yaw error below CEA's.
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_sea_ground", "pitch_err_max_deg").hi);
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_cea_pedestal", "pitch_err_max_deg").hi);
  EXPECT_LE(band("takeoff_pos_sea", "x_err_max_m").hi, 0.15 * band("takeoff_pos_cea", "x_err_max_m").lo);
  EXPECT_LT(band("wind_step_x_sea", "yaw_err_max_deg").hi, 0.5 * band("wind_step_x_cea", "yaw_err_max_deg").lo);
  EXPECT_LT(band("wind_step_y_sea", "yaw_err_max_deg").hi, band("wind_step_y_cea", "yaw_err_max_deg").lo);
  EXPECT_LT(band("figure8_sea", "yaw_err_median_deg").hi, band("figure8_cea", "yaw_err_median_deg").lo);
  EXPECT_LT(band("figure8_sea", "yaw_err_max_deg").hi, band("figure8_cea", "yaw_err_max_deg").lo);
  // Figure of eight: SEA tracks the path closer than CEA.
  EXPECT_LT(band("figure8_sea", "pos_err_median_cm").hi, band("figure8_cea", "pos_err_median_cm").lo);
}

}  // namespace
}  // namespace hongsim
