// Closed-loop flight: the runner, the flight-software host and both mixers on the full model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>

#include "io/flight_log.h"
#include "io/json_file.h"
#include "render/scenario_video.h"
#include "sim/metrics.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace hongsim {
namespace {

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / name;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hongsim_flight_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A bundled scenario run into a fresh temp dir, quietly, without plots (and, by default,
// without its metrics, whose windows may lie beyond a shortened duration).
// Run options for a test: a fresh temp dir, quiet, no plots.
RunOptions test_options(const std::string& tag) {
  RunOptions o;
  o.out_dir = temp_dir(tag);
  o.quiet = true;
  o.plots = false;
  return o;
}

RunResult quick_run(const std::string& file, const std::vector<std::string>& overrides, const std::string& tag,
                    std::optional<std::uint64_t> seed = std::nullopt, bool metrics = false) {
  Scenario s = load_scenario(scenario_file(file), overrides);
  if (!metrics) s.metrics.clear();
  RunOptions o = test_options(tag);
  o.seed = seed;
  return run_scenario(s, o);
}

double metric(const RunResult& r, const std::string& id) {
  for (const auto& m : r.metrics)
    if (m.id == id) return m.value;
  ADD_FAILURE() << "no metric " << id;
  return 1e9;
}

// Issue 3: closed-loop hover holds +-2 cm for 10 s in still air, for SEA and CEA. Measured
// (seed 1, session 2, with the 2 mm centre-of-mass offset the integrators trim): 0.6 cm max
// for SEA, 1.5 cm for CEA, whose elevons carry the trim and the pitch loop.
class HoverHolds : public testing::TestWithParam<const char*> {};

TEST_P(HoverHolds, WithinTwoCentimetres) {
  const std::string name = std::string("hover_") + GetParam();
  const RunResult r = quick_run(name + ".yaml", {}, name, std::nullopt, true);
  EXPECT_LT(metric(r, "pos_err_max_m"), 0.02);
  EXPECT_EQ(r.elevon_saturated_fraction, 0.0);
  const io::FlightLog log = io::read_flight_log(r.log_csv);
  EXPECT_NEAR(log.column("t").back(), 10.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Actuations, HoverHolds, testing::Values("sea", "cea"));

TEST(FlightRun, SameSeedGivesTheSameLogBitForBit) {
  const auto a = quick_run("hover_sea.yaml", {"duration=3"}, "det_a").log_csv;
  const auto b = quick_run("hover_sea.yaml", {"duration=3"}, "det_b").log_csv;
  EXPECT_EQ(read(a), read(b));
}

TEST(FlightRun, OtherSeedChangesTheSensorNoise) {
  const auto a = quick_run("hover_sea.yaml", {"duration=1"}, "seed_a").log_csv;
  const auto b = quick_run("hover_sea.yaml", {"duration=1"}, "seed_b", 7).log_csv;
  EXPECT_NE(read(a), read(b));
}

TEST(FlightRun, LogHasTheDesignColumnsAndASidecar) {
  const RunResult r = quick_run("hover_cea.yaml", {"duration=0.5"}, "columns");
  const io::FlightLog log = io::read_flight_log(r.log_csv);  // throws if a required column is missing
  EXPECT_EQ(log.rows(), 101u);  // 200 Hz over 0.5 s, both ends
  const nlohmann::json side = io::read_json(r.log_csv.parent_path() / "log.json");
  EXPECT_EQ(side["status"], "ok");
  EXPECT_DOUBLE_EQ(side["estimator"]["velocity_noise_m_s"].get<double>(), EstimatorParams{}.velocity_noise_m_s);
  EXPECT_TRUE(std::filesystem::exists(r.log_csv.parent_path() / "metrics.json"));
}

TEST(FlightRun, StopAtSpeedEndsTheFlightAtTheFirstRowAtThatSpeed) {
  // The transition ends when the aircraft reaches the paper's 9.6 m/s, long before its
  // duration; the row before is still slower.
  const RunResult r = quick_run("transition_sea.yaml", {}, "stop_at_speed");
  const io::FlightLog log = io::read_flight_log(r.log_csv);
  const auto& vx = log.column("vel_x");
  const auto& vy = log.column("vel_y");
  const auto& vz = log.column("vel_z");
  auto speed = [&](std::size_t i) { return std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]); };
  const std::size_t last = log.rows() - 1;
  EXPECT_GE(speed(last), 9.6);
  EXPECT_LT(speed(last - 1), 9.6);
  EXPECT_NEAR(r.flight_time_s, log.column("t").back(), 1e-9);
  EXPECT_LT(r.flight_time_s, 16.0);
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  const auto dir = temp_dir("bad_key");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "duration: 5\ntrajectroy:\n  type: hold\n";
  try {
    load_scenario(dir / "bad.yaml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml:2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("trajectroy"), std::string::npos) << msg;
  }
}

TEST(Scenario, OutOfRangeAndWrongTypeAreErrors) {
  EXPECT_THROW(load_scenario(scenario_file("hover_sea.yaml"), {"duration=-1"}), std::runtime_error);
  EXPECT_THROW(load_scenario(scenario_file("hover_sea.yaml"), {"duration=abc"}), std::runtime_error);
  EXPECT_THROW(load_scenario(scenario_file("hover_sea.yaml"), {"start.on=roof"}), std::runtime_error);
}

TEST(Scenario, EstimatorNoiseIsAScenarioChoiceWithCheckedKeys) {
  const Scenario s = load_scenario(scenario_file("hover_sea.yaml"),
                                   {"estimator.velocity_noise_tau_s=0.25", "estimator.attitude_noise_deg=0.2"});
  EXPECT_DOUBLE_EQ(s.estimator.velocity_noise_tau_s, 0.25);
  EXPECT_NEAR(s.estimator.attitude_noise_rad, 0.2 * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(s.estimator.velocity_noise_m_s, EstimatorParams{}.velocity_noise_m_s);
  EXPECT_THROW(load_scenario(scenario_file("hover_sea.yaml"), {"estimator.velocity_noise=1"}), std::runtime_error);
  EXPECT_THROW(load_scenario(scenario_file("hover_sea.yaml"), {"estimator.mocap_latency_s=0.2"}), std::runtime_error);
}

TEST(Scenario, SetReachesEffectParametersWhoseNamesHoldDots) {
  const Scenario s = load_scenario(scenario_file("hover_sea.yaml"),
                                   {"effects.wing_aero.wing.post_stall=1", "effects.elevon_ground_effect.h0=0.6"});
  EXPECT_EQ(s.effects.at("wing_aero").at("wing.post_stall"), std::vector<double>{1.0});
  EXPECT_EQ(s.effects.at("elevon_ground_effect").at("h0"), std::vector<double>{0.6});
}

TEST(Scenario, UnknownControllerParameterIsAnError) {
  try {
    quick_run("hover_sea.yaml", {"control.MC_ROLRATE_P=1", "duration=0.1"}, "bad_param");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("MC_ROLLRATE_P"), std::string::npos) << e.what();
  }
}

TEST(Scenario, UnknownMixerNameListsTheAvailableOnes) {
  try {
    quick_run("hover_sea.yaml", {"actuation=swash", "duration=0.1"}, "bad_mixer");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cea"), std::string::npos) << msg;
    EXPECT_NE(msg.find("sea"), std::string::npos) << msg;
  }
}

TEST(Scenario, EveryBundledScenarioLoads) {
  // Experiments and the tuning tasks; common/ holds fragments that only load as bases.
  int loaded = 0;
  for (const char* folder : {"scenarios", "scenarios/tuning"})
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(HONGSIM_SOURCE_DIR) / folder)) {
      if (entry.path().extension() != ".yaml" || entry.path().filename() == "paper.yaml") continue;
      EXPECT_NO_THROW(load_scenario(entry.path())) << entry.path();
      ++loaded;
    }
  EXPECT_GE(loaded, 26);
}

}  // namespace
}  // namespace hongsim

namespace hongsim {
namespace {

// Issue 4: rendering never changes the physics - the log with and without --video is
// identical, byte for byte.
TEST(FlightVideo, LogIsIdenticalWithAndWithoutVideo) {
  Scenario s = load_scenario(scenario_file("hover_sea.yaml"), {"duration=0.5"});
  s.metrics.clear();
  RunOptions o = test_options("video_on");
  render::ScenarioVideoOptions v;
  v.video = o.out_dir / "hover.mp4";
  v.width = 320;
  v.height = 240;
  render::ScenarioVideo video(s, v);
  o.observer = video.observer();
  const auto with_video = run_scenario(s, o).log_csv;
  video.finish();
  EXPECT_TRUE(std::filesystem::exists(v.video));
  const auto without = quick_run("hover_sea.yaml", {"duration=0.5"}, "video_off").log_csv;
  EXPECT_EQ(read(with_video), read(without));
}

// A flight its scenario ends early (the transition at 9.6 m/s) still gets its video and
// strobe still, ending where the flight ends.
TEST(FlightVideo, EndsWithAFlightItsScenarioStopsEarly) {
  Scenario s = load_scenario(scenario_file("transition_sea.yaml"));
  s.metrics.clear();
  RunOptions o = test_options("video_stop");
  render::ScenarioVideoOptions v;
  v.video = o.out_dir / "transition.mp4";
  v.strobe = o.out_dir / "transition.png";
  v.width = 160;
  v.height = 120;
  render::ScenarioVideo video(s, v);
  o.observer = video.observer();
  const RunResult r = run_scenario(s, o);
  EXPECT_LT(r.flight_time_s, s.duration_s);
  EXPECT_TRUE(std::filesystem::exists(v.video));
  EXPECT_TRUE(std::filesystem::exists(v.strobe));
}

}  // namespace
}  // namespace hongsim
