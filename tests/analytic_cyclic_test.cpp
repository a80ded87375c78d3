// The analytic rotor's response to the cyclic law (stand/analytic_cyclic.h) against the MuJoCo
// stand over rotor designs (issue 13 §2): the blades' mass, the bell's inertia, the hinges' skew,
// offset and damping, and the rotor speed. The stand flies the law at a small amplitude
// (A = 0.02: hinge swings of ~2.5 deg, far from the stops) with the hinges' dry friction off,
// the one effect the linear model leaves out on purpose; friction's share is printed next to it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "physics/rotor_geometry.h"
#include "sim/blade_flap_model.h"
#include "sim/model.h"
#include "sim/params.h"
#include "stand/analytic_cyclic.h"
#include "stand/rotor_design.h"
#include "stand/rotor_modes.h"
#include "stand/stand_rig.h"

namespace hongsim {
namespace {

constexpr double kAmplitude = 0.02;

struct Case {
  const char* name;
  RotorDesign design;
  double throttle = 0.56;
};

ModelPtr case_model(const Case& c, bool friction) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  apply_rotor_design(m.get(), c.design);
  if (!friction) set_param(m.get(), "blade_hinge.frictionloss_nm", {0});
  return m;
}

struct StandCyclic { double k_a, gamma0_deg; };

// The stand's K_a and gamma0 from one amplitude against the still rotor (stand_sweep's
// convention: the thrust excess at atan2(M_x, -M_y), gamma0 beyond phi = 0 in the spin sense).
StandCyclic stand_cyclic(ModelPtr m, double throttle) {
  const double s = find_rotors(m.get()).at(0).spin_sign;
  StandRig rig(std::move(m));
  const StandMeasurement still = rig.measure({throttle, 0, 0, 0, 0});
  const StandMeasurement on = rig.measure({throttle, kAmplitude, 0, 0, 0});
  const double mx = on.moment_R_n_m[0] - still.moment_R_n_m[0], my = on.moment_R_n_m[1] - still.moment_R_n_m[1];
  return {std::hypot(mx, my) / kAmplitude, std::remainder(s * std::atan2(mx, -my) * 180 / M_PI, 360.0)};
}

TEST(AnalyticCyclic, MatchesTheStandsKaAndGamma0OverRotorDesigns) {
  // The four rows (bundled, blades x2, bell x3, skew 30), then the rest of the grid.
  const std::vector<Case> cases = {
      {"bundled", {}},
      {"blades x2", {2.0}},
      {"bell x3", {1, 3.0}},
      {"skew 30", {1, 1, 30}},
      {"blades x0.5", {0.5}},
      {"bell x1.5", {1, 1.5}},
      {"skew 60", {1, 1, 60}},
      {"offset 25 mm", {1, 1, 45, 0.025}},
      {"offset 12 mm", {1, 1, 45, 0.012}},
      {"damping x30", {1, 1, 45, 0, 30}},
      {"C 0.35", {}, 0.35},
      {"C 0.85", {}, 0.85},
  };
  for (const Case& c : cases) {
    const AnalyticCyclic a = analytic_cyclic(case_model(c, false).get(), c.throttle);
    const StandCyclic sim = stand_cyclic(case_model(c, false), c.throttle);
    const StandCyclic rough = stand_cyclic(case_model(c, true), c.throttle);
    std::printf("[analytic cyclic] %-12s K_a %6.3f / %6.3f N m (%+5.1f %%), gamma0 %7.1f / %7.1f deg (%+5.1f); "
                "collective %.3f /rev; with friction %6.3f N m, %7.1f deg\n",
                c.name, a.k_a_n_m, sim.k_a, 100 * (a.k_a_n_m / sim.k_a - 1), a.gamma0_deg, sim.gamma0_deg,
                std::remainder(a.gamma0_deg - sim.gamma0_deg, 360.0), a.collective.per_rev, rough.k_a, rough.gamma0_deg);
    EXPECT_NEAR(a.k_a_n_m, sim.k_a, 0.15 * sim.k_a) << c.name;
    EXPECT_NEAR(std::remainder(a.gamma0_deg - sim.gamma0_deg, 360.0), 0.0, 10.0) << c.name;
  }
}

// Flap-compliant blades (issue 13 §4, physics/blade_flap.h) in both models: the analytic
// rotor's flap hinges against the MuJoCo stand's generated flap joints, at the same small
// amplitude. Measured (friction off): 50 N m/rad 5.28 / 5.53 N m, 52.6 / 54.9 deg; 100 N m/rad
// 5.19 / 5.71, 50.4 / 55.6. At 3000 N m/rad the analytic flap rotor is the rigid one, and its
// flap modes sit where stand/rotor_modes.h's linearization of the MuJoCo model puts them.
ModelPtr flap_model(double stiffness) {
  ModelPtr m = load_blade_flap_model(bundled_model("test_stand.xml"));
  set_param(m.get(), "blade_flap.stiffness_nm_rad", {stiffness});
  set_param(m.get(), "blade_hinge.frictionloss_nm", {0});
  return m;
}

TEST(AnalyticCyclic, FlapCompliantBladesMatchTheStandAtSmallAmplitude) {
  for (double stiffness : {50.0, 100.0}) {
    const AnalyticCyclic a = analytic_cyclic(flap_model(stiffness).get(), 0.56);
    const StandCyclic sim = stand_cyclic(flap_model(stiffness), 0.56);
    ASSERT_TRUE(a.flap);
    std::printf("[analytic cyclic] flap %5.0f N m/rad: K_a %6.3f / %6.3f N m, gamma0 %6.1f / %6.1f deg, flap modes %.3f / %.3f /rev\n",
                stiffness, a.k_a_n_m, sim.k_a, a.gamma0_deg, sim.gamma0_deg, a.flap_collective.per_rev, a.flap_differential.per_rev);
    EXPECT_NEAR(a.k_a_n_m, sim.k_a, 0.15 * sim.k_a) << stiffness;
    EXPECT_NEAR(std::remainder(a.gamma0_deg - sim.gamma0_deg, 360.0), 0.0, 10.0) << stiffness;
  }
  const AnalyticCyclic stiff = analytic_cyclic(flap_model(3000).get(), 0.56);
  ModelPtr rigid_model = load_model(bundled_model("test_stand.xml"));
  set_param(rigid_model.get(), "blade_hinge.frictionloss_nm", {0});
  const AnalyticCyclic rigid = analytic_cyclic(rigid_model.get(), 0.56);
  EXPECT_NEAR(stiff.k_a_n_m, rigid.k_a_n_m, 0.005 * rigid.k_a_n_m);
  EXPECT_NEAR(stiff.gamma0_deg, rigid.gamma0_deg, 0.5);
}

TEST(AnalyticCyclic, FlapModesAreWhereTheMujocoLinearizationPutsThem) {
  const AnalyticCyclic a = analytic_cyclic(flap_model(50).get(), 0.56);
  RotorModesOptions o;
  o.hinge_friction = false;
  const RotorModes sim = rotor_modes(flap_model(50), 0.56, 0, o);
  int flap_modes = 0;
  for (const RotorMode& m : sim.modes) {
    if (m.name.rfind("flap", 0) != 0) continue;
    ++flap_modes;
    std::printf("[analytic cyclic] MuJoCo %s %.3f /rev (damping %.3f); analytic %.3f / %.3f (%.3f / %.3f)\n", m.name.c_str(), m.per_rev,
                m.damping_ratio, a.flap_collective.per_rev, a.flap_differential.per_rev, a.flap_collective.damping_ratio,
                a.flap_differential.damping_ratio);
    EXPECT_NEAR(m.per_rev, a.flap_collective.per_rev, 0.03 * a.flap_collective.per_rev) << m.name;
  }
  EXPECT_GE(flap_modes, 1);
}

}  // namespace
}  // namespace hongsim
