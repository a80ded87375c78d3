// NaN and divergence stop the run with a message (issue 2): MuJoCo 2.2.2 only counts an
// unstable step in d->warning and silently resets mjData, so Simulation::step turns any
// warning into a MujocoWarning naming the simulation, the time and MuJoCo's own text. These
// tests provoke warnings on purpose, hence "ExpectsMujocoWarning" in their names (see
// tests/test_main.cpp). And a model whose <size nuserdata> is too small for hongsim's
// state is rejected when the Simulation is built.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/simulation.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

// Evaluates `haystack` once (it may run a simulation or a loader).
#define EXPECT_CONTAINS(haystack, needle)                                              \
  do {                                                                                 \
    const std::string haystack_ = (haystack);                                          \
    EXPECT_NE(haystack_.find(needle), std::string::npos) << "message: " << haystack_; \
  } while (0)

// Steps until a MujocoWarning (at most `max_steps`); returns its message, or "" if none.
std::string warning_of(Simulation& sim, int max_steps = 10) {
  try {
    for (int k = 0; k < max_steps; ++k) sim.step();
  } catch (const SimulationFailure& w) {
    return w.what();
  }
  return "";
}

// A stand spun up towards hover, so a fault hits a running simulation.
void spin_up(Simulation& sim, int steps) {
  sim.set_throttle(0, 0.56);
  for (int k = 0; k < steps; ++k) sim.step();
}

void expect_recovers_after_reset(Simulation& sim) {
  sim.reset();
  sim.set_throttle(0, 0.56);
  EXPECT_EQ(warning_of(sim, 200), "") << "the warning leaked into the next run";
}

TEST(Divergence, NanInQvelStopsTheRunExpectsMujocoWarning) {
  Simulation sim(load_model(bundled_model("test_stand.xml")), "divergence stand");
  spin_up(sim, 2000);
  const int dof = find_rotors(sim.model()).at(0).blades[0].hinge_dof;
  sim.data()->qvel[dof] = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = warning_of(sim, 1);  // stopped on the very step
  EXPECT_CONTAINS(msg, "divergence stand");
  EXPECT_CONTAINS(msg, "MuJoCo warning at t=");
  EXPECT_CONTAINS(msg, "QVEL");  // MuJoCo's "Nan, Inf or huge value in QVEL at DOF ..."
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  expect_recovers_after_reset(sim);
}

// For QPOS/QVEL/QACC warnings MuJoCo 2.2.2 resets mjData (time too) before hongsim sees the
// warning; the message must still name the time of the failure, which Simulation keeps.
TEST(Divergence, NanReportsTheTimeOfTheFailureExpectsMujocoWarning) {
  Simulation sim(load_model(bundled_model("test_stand.xml")), "divergence stand");
  spin_up(sim, 2000);  // t = 0.2 s
  sim.data()->qvel[find_rotors(sim.model()).at(0).spin_dof] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(warning_of(sim, 1), "MuJoCo warning at t=0.2");
}

TEST(Divergence, AbsurdTorqueStopsTheRunExpectsMujocoWarning) {
  Simulation sim(load_model(bundled_model("test_stand.xml")), "divergence stand");
  spin_up(sim, 2000);
  // 1e12 N m on the spin joint: qacc ~ 1e16 rad/s^2, beyond MuJoCo's "huge value" bound.
  const int dof = find_rotors(sim.model()).at(0).spin_dof;
  sim.data()->qfrc_applied[dof] = 1e12;
  const std::string msg = warning_of(sim, 5);
  sim.data()->qfrc_applied[dof] = 0;
  ASSERT_FALSE(msg.empty()) << "an absurd torque did not stop the run";
  EXPECT_CONTAINS(msg, "divergence stand");
  EXPECT_CONTAINS(msg, "Nan, Inf or huge value");
  expect_recovers_after_reset(sim);
}

TEST(Divergence, NanThrottleStopsTheRunExpectsMujocoWarning) {
  // A flight-software bug (NaN command) is stopped before the motor passes it to MuJoCo, and
  // named as the flight software's.
  Simulation sim(load_model(bundled_model("test_stand.xml")), "divergence stand");
  spin_up(sim, 500);
  sim.set_throttle(0, std::numeric_limits<double>::quiet_NaN());
  const std::string msg = warning_of(sim, 5);
  ASSERT_FALSE(msg.empty()) << "a NaN throttle went unnoticed";
  EXPECT_CONTAINS(msg, "divergence stand");
  EXPECT_CONTAINS(msg, "the flight software's throttle command of rotor 1 is nan");
  expect_recovers_after_reset(sim);
}

TEST(Divergence, AircraftNanStateStopsTheRunExpectsMujocoWarning) {
  Simulation sim(load_model(bundled_model("hong_he.xml")), "divergence hong_he");
  for (int k = 0; k < 100; ++k) sim.step();
  sim.data()->qvel[2] = std::numeric_limits<double>::infinity();  // free joint, vertical
  const std::string msg = warning_of(sim, 1);
  EXPECT_CONTAINS(msg, "divergence hong_he");
  EXPECT_CONTAINS(msg, "QVEL");
}

TEST(Divergence, HealthyRunRaisesNothing) {
  // The counterpart: a normal run never throws (the check has no false alarms).
  Simulation sim(load_model(bundled_model("test_stand.xml")), "healthy");
  sim.set_throttle(0, 1.0);
  EXPECT_EQ(warning_of(sim, 5000), "");
}

TEST(Divergence, TooSmallUserdataIsRejected) {
  test::TempMjcfDir dir("nuserdata");
  const auto file = dir.replace("test_stand.xml", "<size nuserdata=\"512\"/>", "<size nuserdata=\"8\"/>");
  ModelPtr m = load_model(file);
  std::string msg;
  try {
    Simulation sim(std::move(m));
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_CONTAINS(msg, "<size nuserdata=\"8\">");
  EXPECT_CONTAINS(msg, "hongsim needs");
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

}  // namespace
}  // namespace hongsim
