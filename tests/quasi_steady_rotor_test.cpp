// The quasi_steady rotor (issue 15 §2): its model generated from the bundled MJCF, its
// calibration against the blade-resolved stand, and closed-loop hover with it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/json_file.h"
#include "physics/rotor_aero.h"
#include "sim/flight_rig.h"
#include "sim/quasi_steady_model.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "stand/quasi_steady_calibration.h"
#include "stand/stand_rig.h"
#include "support/alloc_counter.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

using testing_support::error_of;

const nlohmann::json& bundled_stand() {
  static const nlohmann::json j = io::read_json(bundled_stand_result());
  return j;
}

QuasiSteadyRotorParams bundled_params() {
  return quasi_steady_params_from_stand(bundled_stand(), bundled_stand_result().string());
}

const nlohmann::json& stand_throttle(double thrust_fraction) {
  for (const auto& t : bundled_stand()["throttles"])
    if (std::fabs(t["thrust_fraction_of_hover"].get<double>() - thrust_fraction) < 1e-9) return t;
  throw std::logic_error("no such throttle in mjcf/stand.json");
}

TEST(QuasiSteadyModel, IsTheSameAircraftWithTheBladesLumpedIntoTheHubs) {
  ModelPtr full = load_model(bundled_model("hong_he.xml"));
  ModelPtr qs = load_quasi_steady_model(bundled_model("hong_he.xml"), bundled_params());
  EXPECT_EQ(qs->nbody, full->nbody - 4);  // two blades per rotor
  EXPECT_EQ(qs->nq, full->nq - 4);
  EXPECT_EQ(qs->nsensor, full->nsensor - 4);  // the hinge-angle sensors
  EXPECT_EQ(qs->nkey, full->nkey);
  EXPECT_DOUBLE_EQ(qs->opt.timestep, kQuasiSteadyTimestep_s);
  EXPECT_NEAR(mj_getTotalmass(qs.get()), mj_getTotalmass(full.get()), 1e-12);
  // Spin inertia (armature + the hub's subtree about the axis) and the whole aircraft's
  // inertia about its free joint: the same rigid bodies at zero hinge angles.
  for (const char* joint : {"rotor1_spin", "rotor2_spin"}) {
    const int f = full->jnt_dofadr[mj_name2id(full.get(), mjOBJ_JOINT, joint)];
    const int q = qs->jnt_dofadr[mj_name2id(qs.get(), mjOBJ_JOINT, joint)];
    EXPECT_NEAR(qs->dof_M0[q], full->dof_M0[f], 1e-12 * full->dof_M0[f]) << joint;
  }
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(qs->dof_M0[i], full->dof_M0[i], 1e-9 * full->dof_M0[i]) << i;
  // The keyframes keep every remaining joint's value.
  const int key = mj_name2id(qs.get(), mjOBJ_KEY, "pedestal");
  ASSERT_GE(key, 0);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(qs->key_qpos[qs->nq * key + i], full->key_qpos[full->nq * key + i]);
  // No blade is left for anything to refer to.
  EXPECT_LT(mj_name2id(qs.get(), mjOBJ_BODY, "rotor1_blade1"), 0);
  EXPECT_LT(mj_name2id(qs.get(), mjOBJ_SENSOR, "rotor1_blade1_hinge_angle"), 0);
}

TEST(QuasiSteadyModel, RejectsAModelWithoutBladesOrAsset) {
  test::TempMjcfDir dir("qs_reject");
  const auto bare = dir.write("bare.xml", "<mujoco><worldbody><body name=\"b\"><freejoint/><geom size=\".1\"/></body>"
                                          "</worldbody></mujoco>");
  EXPECT_CONTAINS(error_of([&] { load_quasi_steady_model(bare, bundled_params()); }), "no rotor1_hub");
  nlohmann::json no_block = bundled_stand();
  no_block.erase("quasi_steady");
  EXPECT_CONTAINS(error_of([&] { quasi_steady_params_from_stand(no_block, "x.json"); }), "x.json: no quasi_steady");
}

// Measured on the bundled calibration (mjcf/stand.json "check"): still air matches to 0.3 %
// in thrust, 0.5 % in K_a and 0.1 deg in gamma0; the inflow terms are linear in J and leave
// up to 11 % in K_a and 1.4 deg where the blade-resolved K_a is not monotonic in the inflow.
TEST(QuasiSteadyRotor, ReproducesTheBladeResolvedStandAtTheCalibratedPoints) {
  for (double fraction : {0.4, 1.0, 1.5}) {
    const nlohmann::json& t = stand_throttle(fraction);
    StandRig rig(load_quasi_steady_model(bundled_model("test_stand.xml"), bundled_params()));
    const StandCyclic got = measure_stand_cyclic(rig, t["throttle"], 0, rig.spin_sign());
    EXPECT_NEAR(got.still.thrust_n, t["thrust_N"].get<double>(), 0.01 * t["thrust_N"].get<double>()) << fraction;
    EXPECT_NEAR(got.still.speed_rad_s, t["speed_rad_s"].get<double>(), 0.005 * t["speed_rad_s"].get<double>());
    EXPECT_NEAR(got.k_a, t["K_a_Nm"].get<double>(), 0.02 * t["K_a_Nm"].get<double>()) << fraction;
    EXPECT_NEAR(got.gamma0_deg, t["gamma0_deg"].get<double>(), 1.0) << fraction;
  }
  const nlohmann::json& hover = stand_throttle(1.0);
  for (const auto& f : hover["inflow"]) {
    if (f["v_axial"].get<double>() == 0) continue;
    StandRig rig(load_quasi_steady_model(bundled_model("test_stand.xml"), bundled_params()));
    const StandCyclic got = measure_stand_cyclic(rig, hover["throttle"], f["v_axial"], rig.spin_sign());
    EXPECT_NEAR(got.still.thrust_n, f["thrust_N"].get<double>(), 0.02 * f["thrust_N"].get<double>()) << f["v_axial"];
    EXPECT_NEAR(got.k_a, f["K_a_Nm"].get<double>(), 0.12 * f["K_a_Nm"].get<double>()) << f["v_axial"];
    EXPECT_NEAR(got.gamma0_deg, f["gamma0_deg"].get<double>(), 2.0) << f["v_axial"];
  }
}

// The bundled calibration must belong to the bundled rotor: the blade-resolved stand, now,
// at the hover throttle of mjcf/stand.json (regenerate it with `hongsim stand` if the rotor
// changed). The sweep fits K_a over six amplitudes and twelve phases, this over two and four:
// 1 % and 0.5 deg apart on the bundled rotor.
TEST(QuasiSteadyRotor, BundledStandResultIsTheBundledRotorsOwn) {
  const nlohmann::json& hover = stand_throttle(1.0);
  StandRig rig(load_model(bundled_model("test_stand.xml")));
  const StandCyclic got = measure_stand_cyclic(rig, hover["throttle"], 0, rig.spin_sign());
  EXPECT_NEAR(got.still.thrust_n, hover["thrust_N"].get<double>(), 1e-3 * hover["thrust_N"].get<double>());
  EXPECT_NEAR(got.still.speed_rad_s, hover["speed_rad_s"].get<double>(), 1e-3 * hover["speed_rad_s"].get<double>());
  EXPECT_NEAR(got.k_a, hover["K_a_Nm"].get<double>(), 0.03 * hover["K_a_Nm"].get<double>());
  EXPECT_NEAR(got.gamma0_deg, hover["gamma0_deg"].get<double>(), 1.5);
}

// Closed-loop hover, SEA: both rotor models hold position within the same band. Measured:
// position error max 4.9 mm blade-resolved, 4.6 mm quasi-steady; pitch error max 1.96 and
// 2.04 deg.
TEST(QuasiSteadyFlight, HoversInTheSameBandAsTheBladeResolvedRotor) {
  auto fly = [](const std::string& rotor_model) {
    const Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml",
                                     {"rotor_model=" + rotor_model});
    RunOptions o;
    o.out_dir = std::filesystem::temp_directory_path() / ("hongsim_qs_hover_" + rotor_model);
    o.quiet = true;
    o.plots = false;
    const RunResult r = run_scenario(s, o);
    std::map<std::string, double> m;
    for (const auto& x : r.metrics) m[x.id] = x.value;
    return m;
  };
  auto blade = fly("blade_resolved"), reduced = fly("quasi_steady");
  for (const char* id : {"pos_err_max_m", "pitch_err_max_deg"}) {
    EXPECT_GT(reduced[id], 0.5 * blade[id]) << id;
    EXPECT_LT(reduced[id], 2.0 * blade[id]) << id;
  }
  EXPECT_LT(reduced["pos_err_max_m"], 0.01);
}

// The closed loop with the reduced rotor allocates nothing per step, as the blade-resolved
// one (alloc_guard_test.cpp): flight software, mixer plugin, every effect.
TEST(QuasiSteadyFlight, StepLoopDoesNotAllocate) {
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  const Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "figure8_sea.yaml",
                                   {"rotor_model=quasi_steady"});
  FlightRig rig(s, 1);
  while (rig.flight_time() < 1.0) rig.step();  // on the path, every rate group has run
  test::CountAllocations count;
  for (int k = 0; k < 3000; ++k) rig.step();
  count.stop();
  EXPECT_EQ(count.counts().total(), 0u);
  EXPECT_NEAR(rig.flight_time(), 4.0, 1e-6);
}

TEST(QuasiSteadyScenario, KeysAreCheckedAtLoad) {
  const auto file = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml";
  EXPECT_CONTAINS(error_of([&] { load_scenario(file, {"rotor_model=lumped"}); }), "rotor_model");
  EXPECT_CONTAINS(error_of([&] { load_scenario(file, {"rotor_from_stand=" + bundled_stand_result().string()}); }),
                  "needs rotor_model: quasi_steady");
  EXPECT_EQ(load_scenario(file, {"rotor_model=quasi_steady"}).rotor_model, "quasi_steady");
}

}  // namespace
}  // namespace hongsim
