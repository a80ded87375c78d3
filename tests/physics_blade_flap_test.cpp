// Flap-compliant blades (issue 13 §4): the generated variant, the switch, and its limit of
// infinite stiffness, the bundled rigid rotor.
#include <gtest/gtest.h>

#include <filesystem>

#include "physics/blade_flap.h"
#include "physics/rotor_geometry.h"
#include "sim/blade_flap_model.h"
#include "sim/flight_rig.h"
#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "stand/quasi_steady_calibration.h"
#include "stand/stand_rig.h"
#include "support/error_of.h"
#include "support/expect_contains.h"

namespace hongsim {
namespace {

using testing_support::error_of;

TEST(BladeFlapModel, AddsOneSpringHingePerBladeAndKeepsTheRest) {
  ModelPtr rigid = load_model(bundled_model("hong_he.xml"));
  ModelPtr flap = load_blade_flap_model(bundled_model("hong_he.xml"));
  EXPECT_EQ(flap->nq, rigid->nq + 4);
  EXPECT_EQ(flap->nv, rigid->nv + 4);
  EXPECT_EQ(flap->nbody, rigid->nbody);
  EXPECT_EQ(flap->nkey, rigid->nkey);
  EXPECT_NEAR(mj_getTotalmass(flap.get()), mj_getTotalmass(rigid.get()), 1e-12);
  EXPECT_EQ(param(flap.get(), "blade_flap.enabled"), 1);
  for (const RotorRef& r : find_rotors(flap.get()))
    for (int k = 0; k < 2; ++k) {
      const int j = blade_flap_joint(flap.get(), r.index, k);
      ASSERT_GE(j, 0);
      EXPECT_EQ(flap->jnt_bodyid[j], r.blades[k].body);  // on the blade, after its lead-lag hinge
      EXPECT_EQ(flap->jnt_qposadr[j], r.blades[k].hinge_qpos + 1);
      EXPECT_EQ(flap->jnt_stiffness[j], param(flap.get(), "blade_flap.stiffness_nm_rad"));
    }
  // Keyframes: every joint of the rigid model keeps its value, the flap hinges are at 0.
  const int key = mj_name2id(flap.get(), mjOBJ_KEY, "pedestal");
  for (int i = 0; i < 7; ++i) EXPECT_EQ(flap->key_qpos[flap->nq * key + i], rigid->key_qpos[rigid->nq * key + i]);
}

TEST(BladeFlap, TheSwitchIsReadWhereTheModelIsLoaded) {
  // From a scenario's inline overlay: the flight flies the variant, with the overlay's stiffness.
  const Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml",
                                   {"effects.blade_flap.enabled=1", "effects.blade_flap.stiffness_nm_rad=80"});
  ModelPtr m = scenario_model(s);
  const int j = blade_flap_joint(m.get(), 1, 0);
  ASSERT_GE(j, 0);
  Simulation sim(std::move(m));
  EXPECT_EQ(sim.model()->jnt_stiffness[j], 80);
  // Switched on in a compiled model without the joints: refused, saying where to set it.
  ModelPtr rigid = load_model(bundled_model("test_stand.xml"));
  set_param(rigid.get(), "blade_flap.enabled", {1});
  EXPECT_CONTAINS(error_of([&] { Simulation bad(std::move(rigid)); }), "read when the MJCF is loaded");
}

// The stiff limit is the rigid rotor: at 2000 N m/rad (flap at 8/rev) the stand's K_a and
// gamma0 at hover are the rigid ones within 1.5 % and 1 deg (measured: 4.99 vs 4.93 N m,
// 49.5 vs 49.3 deg on the quick sweep). At the bundled estimate, 50 N m/rad, they are not:
// 3.8-4.0 N m and 50 deg (docs/hinge_dynamics.md §4).
TEST(BladeFlap, StiffBladesAreTheRigidRotor) {
  auto measure = [](ModelPtr m) {
    StandRig rig(std::move(m));
    return measure_stand_cyclic(rig, 0.56, 0, rig.spin_sign());
  };
  const StandCyclic rigid = measure(load_model(bundled_model("test_stand.xml")));
  ModelPtr stiff = load_blade_flap_model(bundled_model("test_stand.xml"));
  set_param(stiff.get(), "blade_flap.stiffness_nm_rad", {2000});
  set_param(stiff.get(), "blade_flap.damping_nms_rad", {0.016});  // 2 % of critical
  const StandCyclic got = measure(std::move(stiff));
  EXPECT_NEAR(got.k_a, rigid.k_a, 0.015 * rigid.k_a);
  EXPECT_NEAR(got.gamma0_deg, rigid.gamma0_deg, 1.0);
  EXPECT_NEAR(got.still.thrust_n, rigid.still.thrust_n, 0.005 * rigid.still.thrust_n);
  const StandCyclic soft = measure(load_blade_flap_model(bundled_model("test_stand.xml")));
  EXPECT_LT(soft.k_a, 0.9 * rigid.k_a);  // the bundled estimate's compliance is not negligible
}

}  // namespace
}  // namespace hongsim
