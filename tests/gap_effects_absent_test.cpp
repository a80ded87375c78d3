// The named effects added for the gap workflow (esc_lag, blade_hinge, blade_mass_imbalance,
// rotor_thrust_loss, wind, mass_error, encoder.filter_delay_s, imu.gyro_bias_rad_s) are off
// at the values the bundled MJCF gives them: a short closed-loop hover logs the same bytes
// as with their lines removed from a copy of the model, and so does the stand. (The two
// that belong to the encoder and imu groups cannot be removed alone; their zero values are
// exact pass-throughs, tests/sensors_encoder_delay_test.cpp and sensors_gyro_bias_test.cpp.)
// With all of them on, the step loop still does not allocate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "physics/blade_element_rotor.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "support/alloc_counter.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

// A copy of the bundled MJCF without the parameters of the effects that are groups of
// their own.
void remove_own_group_lines(const test::TempMjcfDir& dir) {
  dir.replace("powertrain.xml", "<numeric name=\"esc_lag.tau_s\" data=\"0\"/>", "");
  dir.replace("rotor.xml", "<numeric name=\"blade_hinge.frictionloss_nm\" data=\"1.5e-3\"/>", "");
  dir.replace("rotor.xml", "<numeric name=\"blade_mass_imbalance.delta_kg\" data=\"0\"/>", "");
  dir.replace("rotor.xml", "<numeric name=\"rotor_thrust_loss.fraction\" data=\"0 0\"/>", "");
  dir.replace("environment.xml", "<numeric name=\"wind.steady_m_s\" data=\"0 0 0\"/>", "");
  dir.replace("hong_he.xml", "<numeric name=\"mass_error.delta_kg\" data=\"0\"/>", "");
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string hover_log(const std::filesystem::path& model, const std::string& tag) {
  Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml",
                             {"duration=0.5"});
  s.model = model;
  s.metrics.clear();
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / ("hongsim_absent_" + tag + std::to_string(::getpid()));
  std::filesystem::remove_all(o.out_dir);
  o.quiet = true;
  o.plots = false;
  const RunResult r = run_scenario(s, o);
  const std::string log = read(r.log_csv);
  std::filesystem::remove_all(o.out_dir);
  return log;
}

TEST(GapEffectsAbsent, HoverLogIsBitIdenticalWithoutTheirLines) {
  test::TempMjcfDir dir("absent");
  remove_own_group_lines(dir);
  ModelPtr stripped = load_model(dir.path("hong_he.xml"));
  for (const char* effect : {"esc_lag", "blade_hinge", "blade_mass_imbalance", "rotor_thrust_loss", "wind", "mass_error"})
    ASSERT_FALSE(has_effect_params(stripped.get(), effect)) << effect;
  const std::string a = hover_log(bundled_model("hong_he.xml"), "bundled");
  const std::string b = hover_log(dir.path("hong_he.xml"), "stripped");
  EXPECT_GT(a.size(), 10000u);  // 0.5 s at 200 Hz plus the header
  EXPECT_TRUE(a == b) << "hover logs differ";
}

TEST(GapEffectsAbsent, StandIsBitIdenticalWithoutTheirLines) {
  test::TempMjcfDir dir("absent_stand");
  remove_own_group_lines(dir);
  Simulation a(load_model(bundled_model("test_stand.xml")), "bundled");
  Simulation b(load_model(dir.path("test_stand.xml")), "stripped");
  UniformWind inflow({0, 0, -2.0});
  a.set_wind(&inflow);
  b.set_wind(&inflow);
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 1e-4;
    const double u = std::min(0.55, 2.0 * t) + 0.05 * std::sin(2 * M_PI * 90 * t);
    a.set_throttle(0, u);
    b.set_throttle(0, u);
    a.step();
    b.step();
  }
  const mjModel* m = a.model();
  EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(double) * m->nq), 0);
  EXPECT_EQ(std::memcmp(a.data()->qvel, b.data()->qvel, sizeof(double) * m->nv), 0);
  EXPECT_EQ(std::memcmp(a.data()->userdata, b.data()->userdata, sizeof(double) * m->nuserdata), 0);
  EXPECT_EQ(std::memcmp(a.data()->sensordata, b.data()->sensordata, sizeof(double) * m->nsensordata), 0);
}

TEST(GapEffectsAbsent, AllOnTheStepLoopDoesNotAllocate) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  set_param(m.get(), "esc_lag.tau_s", {0.02});
  set_param(m.get(), "blade_hinge.frictionloss_nm", {0.004});
  set_param(m.get(), "blade_mass_imbalance.delta_kg", {0.001});
  set_param(m.get(), "rotor_thrust_loss.fraction", {0.1, 0.05});
  set_param(m.get(), "wind.steady_m_s", {1, 0.5, 0});
  set_param(m.get(), "mass_error.delta_kg", {0.2});
  Simulation sim(std::move(m), "all_on");
  const double p[3] = {0, 0, 1.5}, q[4] = {0, 1, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, 0.56);
  for (int k = 0; k < 2000; ++k) sim.step();
  test::CountAllocations count;
  for (int k = 0; k < 5000; ++k) sim.step();
  count.stop();
  EXPECT_EQ(count.counts().total(), 0u);
  for (const auto& r : sim.rotor_aero().rotors()) EXPECT_GT(sim.data()->qvel[r.spin_dof], 300.0);
}

}  // namespace
}  // namespace hongsim
