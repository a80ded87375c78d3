// The stand rotor's modes (stand/rotor_modes.h) against a second method on the same MuJoCo
// model: a ring-down, pulsed and timed by its zero crossings. Mechanics alone (no aerodynamics,
// no motor, no hinge friction), where the spinning hub is an exact equilibrium and each mode can
// be excited alone: a hub pulse drives only the collective lag mode (the differential one leaves
// the hub still, so the hub cannot excite it), and with the hub held both modes have the
// centrifugal frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/rotor_geometry.h"
#include "sim/blade_flap_model.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "stand/analytic_rotor.h"
#include "stand/rotor_modes.h"
#include "stand/rotor_design.h"
#include "stand/stand_sweep.h"

namespace hongsim {
namespace {

constexpr double kSpeed = 552.0;  // rad/s, the stand's hover speed

ModelPtr mechanics_model(double hub_armature = -1) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  set_param(m.get(), "blade_element.enabled", {0});
  set_param(m.get(), "motor_esc.enabled", {0});
  set_param(m.get(), "blade_hinge.frictionloss_nm", {0});
  if (hub_armature > 0) m->dof_armature[find_rotors(m.get()).at(0).spin_dof] = hub_armature;
  return m;
}

// Blade 1's hinge angle after a 0.5 ms generalized-force pulse on `dof`: frequency per rev from
// its zero crossings over 0.3 s.
double ring_down_per_rev(Simulation& sim, int dof, double pulse) {
  const RotorRef rotor = find_rotors(sim.model()).at(0);
  mjData* d = sim.data();
  d->qvel[rotor.spin_dof] = rotor.spin_sign * kSpeed;
  const double dt = sim.model()->opt.timestep;
  std::vector<double> t, hinge;
  for (int k = 0, n = static_cast<int>(0.3 / dt); k < n; ++k) {
    sim.step1();
    sim.apply_effects();
    d->qfrc_applied[dof] = k * dt < 5e-4 ? pulse : 0.0;
    sim.step2();
    t.push_back(d->time);
    hinge.push_back(d->qpos[rotor.blades[0].hinge_qpos]);
  }
  double mean = 0;
  for (double h : hinge) mean += h;
  mean /= hinge.size();
  std::vector<double> crossings;
  for (std::size_t k = 1; k < hinge.size(); ++k) {
    const double a = hinge[k - 1] - mean, b = hinge[k] - mean;
    if (a * b < 0) crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  EXPECT_GE(crossings.size(), 10u);
  const double f_hz = (crossings.size() - 1) / 2.0 / (crossings.back() - crossings.front());
  return f_hz / (std::fabs(d->qvel[rotor.spin_dof]) / (2 * M_PI));
}

RotorModes mechanics_modes() {
  RotorModesOptions o;
  o.aerodynamics = o.motor = o.hinge_friction = false;
  return rotor_modes(load_model(bundled_model("test_stand.xml")), 0, kSpeed, o);
}

TEST(RotorModes, MechanicsAloneIsAnEquilibriumWithTwoLightlyDampedLagModes) {
  const RotorModes r = mechanics_modes();
  EXPECT_NEAR(r.speed_rad_s, kSpeed, 0.01 * kSpeed);
  EXPECT_LT(r.equilibrium_drift, 1e-8);
  const RotorMode* c = find_mode(r, "lag_collective");
  const RotorMode* d = find_mode(r, "lag_differential");
  ASSERT_TRUE(c && d);
  // Measured: collective 1.0514 /rev, differential 0.4371 /rev, damping ratios 1e-3 and 5e-4
  // (the hinges' own damping).
  EXPECT_GT(c->per_rev, d->per_rev);
  EXPECT_GT(c->damping_ratio, 0);
  EXPECT_LT(c->damping_ratio, 0.01);
  EXPECT_GT(d->damping_ratio, 0);
  EXPECT_LT(d->damping_ratio, 0.01);
}

// With flap-compliant blades the differential lag mode moves the hub a little, through the
// flap; it is still the differential one (the blades swing against each other), and the
// collective stays where the rigid rotor has it (until session 13 both were "lag_collective").
TEST(RotorModes, FlapCompliantBladesKeepOneCollectiveAndOneDifferentialLagMode) {
  RotorModesOptions o;
  o.aerodynamics = o.motor = o.hinge_friction = false;
  const RotorModes flap = rotor_modes(load_blade_flap_model(bundled_model("test_stand.xml")), 0, kSpeed, o);
  const RotorModes rigid = mechanics_modes();
  int collective = 0, differential = 0;
  for (const RotorMode& m : flap.modes) {
    collective += m.name == "lag_collective";
    differential += m.name == "lag_differential";
  }
  EXPECT_EQ(collective, 1);
  EXPECT_EQ(differential, 1);
  ASSERT_TRUE(find_mode(flap, "lag_collective") && find_mode(rigid, "lag_collective"));
  EXPECT_NEAR(find_mode(flap, "lag_collective")->per_rev, find_mode(rigid, "lag_collective")->per_rev, 0.05);
  EXPECT_NEAR(find_mode(flap, "lag_differential")->per_rev, find_mode(rigid, "lag_differential")->per_rev, 0.05);
}

TEST(RotorModes, CollectiveModeIsTheHubPulsesRingDown) {
  Simulation sim(mechanics_model(), "ring-down");
  const double ring = ring_down_per_rev(sim, find_rotors(sim.model()).at(0).spin_dof, 0.2);
  const double lin = find_mode(mechanics_modes(), "lag_collective")->per_rev;
  std::printf("[rotor modes] collective: ring-down %.4f /rev, linearization %.4f /rev\n", ring, lin);
  // Measured 1.0519 against 1.0514. The pulse is small: the 2 N m pulse swings the
  // blades far enough that the ring-down reads 1.0348 (0.5 N m: 1.0525), the lag's
  // centrifugal stiffness softening with amplitude.
  EXPECT_NEAR(ring, lin, 0.005 * lin);
}

TEST(RotorModes, DifferentialModeIsTheHeldHubsRingDown) {
  Simulation sim(mechanics_model(1e3), "ring-down, hub held");
  const double ring = ring_down_per_rev(sim, find_rotors(sim.model()).at(0).blades[0].hinge_dof, 0.5);
  const double lin = find_mode(mechanics_modes(), "lag_differential")->per_rev;
  std::printf("[rotor modes] differential: ring-down (hub held) %.4f /rev, linearization %.4f /rev\n", ring, lin);
  EXPECT_NEAR(ring, lin, 0.005 * lin);  // measured 0.4371 both
}

// A heavier hub holds it stiller against the blades: the collective mode falls towards the
// differential one (the ring-downs: 1.035 / 0.746 / 0.555 / 0.438 /rev at armature x1 /
// x3 / x10 / held).
TEST(RotorModes, CollectiveModeFallsTowardsTheCentrifugalOneAsTheHubGetsHeavier) {
  std::vector<double> per_rev;
  for (double scale : {1.0, 3.0, 10.0}) {
    Simulation sim(mechanics_model(scale * 3.7e-5), "ring-down");
    per_rev.push_back(ring_down_per_rev(sim, find_rotors(sim.model()).at(0).spin_dof, 2.0));
  }
  const double centrifugal = find_mode(mechanics_modes(), "lag_differential")->per_rev;
  EXPECT_GT(per_rev[0], per_rev[1]);
  EXPECT_GT(per_rev[1], per_rev[2]);
  EXPECT_GT(per_rev[2], centrifugal);
}

// ---------------------------------------------------------------------------------------------
// The analytic model's mechanics (stand/analytic_rotor.h) against the MuJoCo linearization, over
// rotor designs: the blades' mass, the bell's inertia, the hinges' skew, offset and damping.

struct Design {
  const char* name;
  RotorDesign design;
};

ModelPtr design_model(const Design& d) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  apply_rotor_design(m.get(), d.design);
  return m;
}

TEST(AnalyticRotor, MechanicsMatchesTheLinearizedSimulatorOverRotorDesigns) {
  const std::vector<Design> designs = {
      {"bundled", {}}, {"blades x2", {2.0}}, {"blades x0.5", {0.5}}, {"bell x3", {1, 3.0}}, {"bell x10", {1, 10.0}},
      {"skew 30", {1, 1, 30}}, {"skew 60", {1, 1, 60}}, {"offset 25 mm", {1, 1, 45, 0.025}},
      {"offset 10 mm", {1, 1, 45, 0.010}}, {"damping x100", {1, 1, 45, 0, 100}}};
  RotorModesOptions mechanics;
  mechanics.aerodynamics = mechanics.motor = mechanics.hinge_friction = false;
  for (const Design& d : designs) {
    ModelPtr m = design_model(d);
    const AnalyticLagModes a = analytic_lag_modes(analytic_rotor_from_model(m.get(), find_rotors(m.get()).at(0)), kSpeed);
    const RotorModes sim = rotor_modes(design_model(d), 0, kSpeed, mechanics);
    const RotorMode* c = find_mode(sim, "lag_collective");
    const RotorMode* df = find_mode(sim, "lag_differential");
    ASSERT_TRUE(c && df) << d.name;
    std::printf("[analytic rotor] %-13s collective %.4f / %.4f /rev (damping %.4f / %.4f), differential %.4f / %.4f /rev\n",
                d.name, a.collective.per_rev, c->per_rev, a.collective.damping_ratio, c->damping_ratio,
                a.differential.per_rev, df->per_rev);
    EXPECT_NEAR(a.collective.per_rev, c->per_rev, 0.005 * c->per_rev) << d.name;
    EXPECT_NEAR(a.differential.per_rev, df->per_rev, 0.005 * df->per_rev) << d.name;
    EXPECT_NEAR(a.collective.damping_ratio, c->damping_ratio, 0.05 * c->damping_ratio + 1e-4) << d.name;
    EXPECT_NEAR(a.differential.damping_ratio, df->damping_ratio, 0.05 * df->damping_ratio + 1e-4) << d.name;
    EXPECT_NEAR(a.equilibrium_angle[0], 0, 1e-9) << d.name;
  }
}
// The motor's back-EMF as a damper on the hub, k_e^2 / (R + u^2 R_pack), against the simulator's
// motor (winding inductance, ESC duty, the pack's sag) spinning the rotor in vacuum to its
// no-load speed. Measured: damping 0.0675 / 0.0677 at u = 0.3, 0.0341 / 0.0337 at 0.56;
// frequency 1.0469 / 1.0531 and 1.0501 / 1.0557 /rev.
TEST(AnalyticRotor, MotorBackEmfDampsTheCollectiveModeAsTheSimulatorsMotorDoes) {
  for (double u : {0.3, 0.56}) {
    RotorModesOptions vacuum;
    vacuum.aerodynamics = vacuum.hinge_friction = false;
    vacuum.settle_s = 3;  // the no-load speed's time constant is 0.1 s
    const RotorModes sim = rotor_modes(load_model(bundled_model("test_stand.xml")), u, 0, vacuum);
    ModelPtr m = load_model(bundled_model("test_stand.xml"));
    AnalyticRotor a = analytic_rotor_from_model(m.get(), find_rotors(m.get()).at(0));
    a.hub_damping = motor_hub_damping(m.get(), u);
    const AnalyticLagModes modes = analytic_lag_modes(a, sim.speed_rad_s);
    const RotorMode* c = find_mode(sim, "lag_collective");
    ASSERT_TRUE(c) << u;
    EXPECT_NEAR(modes.collective.damping_ratio, c->damping_ratio, 0.03 * c->damping_ratio) << u;
    EXPECT_NEAR(modes.collective.per_rev, c->per_rev, 0.01 * c->per_rev) << u;
  }
}

}  // namespace
}  // namespace hongsim
