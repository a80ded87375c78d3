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

// Measured 2026-12-13 (session 2, position gains tuned on scenarios/tuning/step_x, fans
// spinning up over 2 s).
const std::vector<ShortRun> kRuns = {
    {"takeoff_att_sea_ground", 4, {{"pitch_err_max_deg", 0.5865, 0.0073}}},
    {"takeoff_att_cea_ground", 4, {{"pitch_err_max_deg", 1.6245, 0.0191}}},
    {"takeoff_att_cea_pedestal", 4, {{"pitch_err_max_deg", 0.3896, 0.0096}}},
    {"takeoff_pos_sea", 5, {{"x_err_max_m", 0.0081, 0.0020}, {"pitch_err_max_deg", 2.3045, 0.2693}}},
    {"takeoff_pos_cea", 5, {{"x_err_max_m", 0.0597, 0.0048}, {"pitch_err_max_deg", 4.8483, 0.4301}}},
    {"figure8_sea", 12, {{"pos_err_median_cm", 4.6013, 0.0476}, {"yaw_err_median_deg", 4.5835, 0.0821}}},
    {"figure8_cea", 12, {{"pos_err_median_cm", 12.0607, 0.1427}, {"yaw_err_median_deg", 4.3250, 0.0445}}},
    {"wind_hover_sea", 10, {{"x_err_median_cm", 13.7774, 0.1499}, {"pitch_err_max_deg", 2.9862, 0.2573}}},
    {"wind_hover_cea", 10, {{"x_err_median_cm", 7.2536, 0.2551}, {"pitch_err_max_deg", 3.6773, 0.3781}}},
    {"wind_step_x_sea", 18, {{"yaw_err_max_deg", 6.3756, 0.2573}, {"roll_err_max_deg", 3.8286, 0.3899}}},
    {"wind_step_x_cea", 18, {{"yaw_err_max_deg", 99.5299, 18.8825}, {"roll_err_max_deg", 37.1028, 4.7646}}},
    {"wind_step_y_sea", 18, {{"yaw_err_max_deg", 11.2708, 1.3917}}},
    {"wind_step_y_cea", 18, {{"yaw_err_max_deg", 23.1863, 1.1653}}},
    {"transition_sea", 7, {{"pitch_min_deg", -89.9775, 0.0060}, {"speed_max_m_s", 21.2216, 0.0299}}},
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
  // Take-off in attitude mode: CEA on the ground >= 2.5x SEA and >= 2.5x CEA on the pedestal
  // (issue 3). Position-mode take-off: SEA well below CEA (measured 14 % at seed 1, the
  // issue's 15 %; over the bands only 0.5 can be guaranteed). Forward wind step: SEA's yaw
  // error below CEA's. (The lateral wind step holds at seed 1, 11 vs 22 deg, but its seed
  // spread is too wide for a 4 sd guarantee.)
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_sea_ground", "pitch_err_max_deg").hi);
  EXPECT_GE(band("takeoff_att_cea_ground", "pitch_err_max_deg").lo, 2.5 * band("takeoff_att_cea_pedestal", "pitch_err_max_deg").hi);
  EXPECT_LT(band("takeoff_pos_sea", "x_err_max_m").hi, 0.5 * band("takeoff_pos_cea", "x_err_max_m").lo);
  EXPECT_LT(band("wind_step_x_sea", "yaw_err_max_deg").hi, 0.5 * band("wind_step_x_cea", "yaw_err_max_deg").lo);
  // Figure of eight: SEA tracks the path closer than CEA.
  EXPECT_LT(band("figure8_sea", "pos_err_median_cm").hi, band("figure8_cea", "pos_err_median_cm").lo);
}

}  // namespace
}  // namespace hongsim
