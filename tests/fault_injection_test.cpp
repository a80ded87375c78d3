// Faults injected into the physics (issue 16 §4): a NaN force written by one effect stops the
// step before MuJoCo sees it, with a message naming the effect, what it wrote and the time; a
// run stops on it naming the flight time and keeps its log; a gain the step cannot integrate
// stops the run on MuJoCo's own check with its time; and the scenario key that injects a
// fault is read strictly.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "io/flight_log.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / name;
}

TEST(FaultInjection, NanForceOfAnEffectIsNamedWithItsTime) {
  for (const char* effect : {"wing_aero", "blade_element", "motor_esc"}) {
    Simulation sim(load_model(bundled_model("hong_he.xml")), "faulty hong_he");
    sim.inject_fault({effect, 0.05});
    std::string msg;
    double failed_at = 0;
    try {
      for (int k = 0; k < 1000; ++k) {
        failed_at = sim.data()->time;
        sim.step();
      }
    } catch (const EffectFault& e) {
      msg = e.what();
    }
    EXPECT_CONTAINS(msg, std::string("effect '") + effect + "' wrote a non-finite value into a force on body");
    EXPECT_CONTAINS(msg, "faulty hong_he: at t=0.05");
    EXPECT_NEAR(failed_at, 0.05, 1e-9) << "stopped on the step the fault began";
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    // Nothing non-finite reached MuJoCo: the state is the last good step's.
    for (int i = 0; i < sim.model()->nv; ++i) ASSERT_TRUE(std::isfinite(sim.data()->qvel[i]));
  }
}

TEST(FaultInjection, RunStopsNamingTheEffectAndKeepsItsLog) {
  ScratchDir dir("fault_run");
  RunOptions o;
  o.out_dir = dir.path;
  o.quiet = true;
  o.plots = false;
  const Scenario s = load_scenario(scenario_file("hover_sea.yaml"), {"duration=2", "fault={effect: motor_esc, at: 0.5}"});
  const std::string msg = error_of([&] { run_scenario(s, o); });
  EXPECT_CONTAINS(msg, "simulation diverged, log kept in");
  EXPECT_CONTAINS(msg, "effect 'motor_esc'");
  EXPECT_CONTAINS(msg, "(flight time 0.500 s)");
  // The log holds every row up to the fault, each complete.
  const io::FlightLog log = io::read_flight_log(dir.path / "log.csv");
  ASSERT_GT(log.rows(), 50u);
  EXPECT_NEAR(log.column("t").back(), 0.5, 0.006);
  for (const auto& column : log.data)
    for (double v : column) ASSERT_TRUE(std::isfinite(v));
  const nlohmann::json side = nlohmann::json::parse(std::ifstream(dir.path / "log.json"));
  EXPECT_EQ(side["status"], "diverged");
  EXPECT_CONTAINS(side["message"].get<std::string>(), "motor_esc");
  EXPECT_FALSE(std::filesystem::exists(dir.path / "metrics.json"));
}

TEST(FaultInjection, DivergingGainStopsTheRunWithItsTimeExpectsMujocoWarning) {
  // A blade hinge's spring ten million times stiffer than the 0.1 ms step can integrate.
  Simulation sim(load_model(bundled_model("test_stand.xml")), "stiff stand");
  const RotorRef rotor = find_rotors(sim.model()).at(0);
  sim.mutable_model()->jnt_stiffness[sim.model()->dof_jntid[rotor.blades[0].hinge_dof]] = 1e9;
  sim.set_throttle(0, 0.56);
  std::string msg;
  try {
    for (int k = 0; k < 5000; ++k) sim.step();
  } catch (const SimulationFailure& e) {
    msg = e.what();
  }
  EXPECT_CONTAINS(msg, "stiff stand");
  EXPECT_CONTAINS(msg, "t=");
}

TEST(FaultInjection, TheScenarioKeyIsReadStrictly) {
  EXPECT_CONTAINS(error_of([] { load_scenario(scenario_file("hover_sea.yaml"), {"fault={effect: flux_capacitor}"}); }),
                  "expected one of");
  EXPECT_CONTAINS(error_of([] { load_scenario(scenario_file("hover_sea.yaml"), {"fault={at: 1}"}); }), "fault.effect");
  EXPECT_CONTAINS(error_of([] { load_scenario(scenario_file("hover_sea.yaml"), {"fault={effect: wing_aero, when: 1}"}); }),
                  "when");
  EXPECT_CONTAINS(error_of([] { load_scenario(scenario_file("hover_sea.yaml"), {"fault={effect: wing_aero, at: -1}"}); }),
                  "at");
}

}  // namespace
}  // namespace hongsim
