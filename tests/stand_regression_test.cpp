// The virtual test stand against the paper and issue 2's bands, plus tight regression
// values, on a reduced sweep (3 throttles, 7 amplitudes, 4 phases, 2 inflows, 3 dts; ~7 s
// on 2 cores). The sweep is deterministic (tests/determinism_test.cpp), so run-to-run
// noise is zero; the regression tolerances come from the discretisation instead: each is
// ~2x the change of that quantity when the physics dt is halved from 1e-4 s (the models'
// dt) to 5e-5 s, measured with this same reduced sweep (values in the table below), with a
// floor of 0.1 % for quantities set by the hover-throttle search (it stops within 1e-3 of
// the target thrust).
//
//   quantity (dt 1e-4 -> 5e-5)          value 1e-4    value 5e-5    change     tolerance
//   hover throttle                      0.559646      0.559643      -5e-6      0.1 %
//   hover speed (rad/s)                 551.848       551.844       -6e-6      0.1 %
//   hover battery current, 2 rotors (A) 12.0185       12.0185       -5e-6      0.2 % (~C^3)
//   full-throttle thrust (N)            28.4242       28.4245       +1.3e-5    0.1 %
//   K_a at 70 / 100 / 125 % (N m)       3.830/5.004/5.118   3.884/5.007/5.121
//                                                     +1.4 %/+0.065 %/+0.058 %   3 %/0.2 %/0.2 %
//   K_a at hover, 6 m/s inflow (N m)    5.5425        5.5507        +0.15 %    0.3 %
//   gamma0 at 70/100/125 % (deg)        53.20/49.34/47.80   54.48/50.92/49.61
//                                                     +1.3/+1.6/+1.8 deg       2.6/3.2/3.6 deg
//   R^2 at hover (A <= 0.1)             0.99720       0.99727       +7e-5      0.001
//   thrust change at A = 0.2, hover     -0.2220       -0.2316       -0.0096    0.02
//   lag mode, coupled / hub held (/rev) 0.6705/0.4314 0.6658/0.4314 -0.7 %/0   2 %/1 %
// (The lag-mode row was measured after fixing the ring-down pulse to 0.5 ms at any dt; see
// LagModeConvergesWithDt.) gamma0 changes by ~omega*dt/2 per halving: the law's effective
// timing is first order in dt. Its 1e-4 s value is within the study's 2 deg of the 5e-5 s one,
// but by Richardson extrapolation ~3 deg below the dt -> 0 limit (~52.5 deg at hover).
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>

#include "stand/stand_sweep.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

const StandSweepResult& reduced_sweep() {
  static StandSweepResult result;
  static std::once_flag once;
  std::call_once(once, [] {
    StandSweepOptions o;
    o.thrust_fractions = {0.7, 1.0, 1.25};
    o.amplitudes = {0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.2};
    o.n_phases = 4;
    o.inflows_m_s = {0, 6};
    o.convergence_dts = {2e-4, 1e-4, 5e-5};
    o.quiet = true;
    result = run_stand_sweep(o);
  });
  return result;
}

const ThrottleResult& at_fraction(const StandSweepResult& r, double fraction) {
  for (const auto& t : r.throttles)
    if (std::fabs(t.thrust_fraction - fraction) < 1e-9) return t;
  throw std::runtime_error("fraction not swept");
}

const InflowResult& at_inflow(const ThrottleResult& t, double v) {
  for (const auto& f : t.inflow)
    if (std::fabs(f.v_axial - v) < 1e-9) return f;
  throw std::runtime_error("inflow not swept");
}

#define EXPECT_REL(actual, expected, rel) EXPECT_NEAR(actual, expected, (rel) * std::fabs(expected))

TEST(StandRegression, MeetsThePaperAndIssueBands) {
  const StandSweepResult& r = reduced_sweep();
  const ThrottleResult& hover = at_fraction(r, 1.0);
  // Calibration (paper Table I): 11.0 N per rotor in hover, 12 A for two rotors, 27.6 N max.
  EXPECT_NEAR(r.hover.thrust_n, 11.0, 0.01 * 11.0);
  EXPECT_NEAR(2 * r.hover.battery_current_a, 12.0, 0.25 * 12.0);
  EXPECT_NEAR(r.full_throttle.thrust_n, 27.6, 0.10 * 27.6);
  // Hinge dynamics: K_a near hover in the band around PULSAR's ~6 N m, linear in A over the
  // mixer's working range, the moment direction following phi one-for-one.
  EXPECT_GE(hover.k_a.slope, 3.0);
  EXPECT_LE(hover.k_a.slope, 10.0);
  EXPECT_GE(hover.k_a.r2, 0.98);
  EXPECT_LT(hover.phase.rms_deg, 2.0);
  // Lead-lag modes: the differential one at the centrifugal frequency these geometries give
  // (DESIGN 4.2: 0.4-0.5/rev), the collective one, coupled to the free hub, above it; both
  // damped. (Session 10's linearization put the collective mode at 1.07/rev, on the 1/rev
  // resonance the design brief meant to keep clear of: a finding of issue 13, not a bound.)
  const RotorMode* collective = find_mode(hover_modes(r), "lag_collective");
  const RotorMode* differential = find_mode(hover_modes(r), "lag_differential");
  ASSERT_TRUE(collective && differential);
  EXPECT_GE(differential->per_rev, 0.35);
  EXPECT_LE(differential->per_rev, 0.55);
  EXPECT_GT(collective->per_rev, differential->per_rev);
  EXPECT_GT(collective->damping_ratio, 0);
  EXPECT_GT(differential->damping_ratio, 0);
  // The convergence study accepts the models' dt.
  EXPECT_GE(r.converged_dt, 1e-4);
  EXPECT_DOUBLE_EQ(r.dt, 1e-4);
  // Honest emergence inside the sweep as well.
  EXPECT_LT(r.locked_hinges.moment_n_m, 0.01 * hover.at_amplitude(0.1).moment_n_m);
  EXPECT_LT(r.zero_skew.moment_n_m, 0.01 * hover.at_amplitude(0.1).moment_n_m);
  // Saturation beyond the working range: at A = 0.2 the hinges reach their stops and the
  // moment falls below the linear extrapolation, with thrust loss and speed droop.
  const StandMeasurement& a02 = hover.at_amplitude(0.2);
  EXPECT_LT(a02.moment_n_m, 0.9 * 0.2 * hover.k_a.slope);
  EXPECT_LT(a02.thrust_n, hover.at_amplitude(0).thrust_n);
  EXPECT_LT(a02.speed_rad_s, hover.at_amplitude(0).speed_rad_s);
  // Thrust and K_a grow with throttle; inflow lowers the thrust at a given throttle.
  EXPECT_LT(at_fraction(r, 0.7).at_amplitude(0).thrust_n, hover.at_amplitude(0).thrust_n);
  EXPECT_LT(hover.at_amplitude(0).thrust_n, at_fraction(r, 1.25).at_amplitude(0).thrust_n);
  EXPECT_LT(at_inflow(hover, 6).thrust_n, at_inflow(hover, 0).thrust_n);
}

TEST(StandRegression, MatchesTheRecordedValues) {
  const StandSweepResult& r = reduced_sweep();
  const ThrottleResult& low = at_fraction(r, 0.7);
  const ThrottleResult& hover = at_fraction(r, 1.0);
  const ThrottleResult& high = at_fraction(r, 1.25);
  EXPECT_REL(r.hover_throttle, 0.559646, 0.001);
  EXPECT_REL(r.hover.speed_rad_s, 551.848, 0.001);
  EXPECT_REL(2 * r.hover.battery_current_a, 12.0185, 0.002);
  EXPECT_REL(r.full_throttle.thrust_n, 28.4242, 0.001);
  EXPECT_REL(low.k_a.slope, 3.830, 0.03);
  EXPECT_REL(hover.k_a.slope, 5.004, 0.002);
  EXPECT_REL(high.k_a.slope, 5.118, 0.002);
  EXPECT_REL(at_inflow(hover, 6).k_a, 5.5425, 0.003);
  EXPECT_NEAR(low.phase.gamma0_deg, 53.20, 2.6);
  EXPECT_NEAR(hover.phase.gamma0_deg, 49.34, 3.2);
  EXPECT_NEAR(high.phase.gamma0_deg, 47.80, 3.6);
  EXPECT_NEAR(hover.k_a.r2, 0.99720, 0.001);
  EXPECT_NEAR(hover.at_amplitude(0.2).thrust_n / hover.at_amplitude(0).thrust_n - 1, -0.2220, 0.02);
  EXPECT_REL(find_mode(hover_modes(r), "lag_collective")->per_rev, 1.0692, 0.005);
  EXPECT_REL(find_mode(hover_modes(r), "lag_differential")->per_rev, 0.4418, 0.005);
}

TEST(StandRegression, InPlaneFlowAtTheTransitionsIncidenceLeavesTheCyclicAlone) {
  // 9.6 m/s at 25 deg to the shaft (the transition's -65 deg), at the highest thrust swept:
  // against the axial component alone, and the hub's uncommanded moment (counter-rotating
  // rotors cancel it on the aircraft).
  const IncidenceResult& inc = reduced_sweep().incidence;
  EXPECT_NEAR(inc.throttle, at_fraction(reduced_sweep(), 1.25).throttle, 1e-12);
  EXPECT_NEAR(inc.k_a / inc.k_a_axial, 1.0, 0.05);
  EXPECT_NEAR(std::remainder(inc.gamma0_deg - inc.gamma0_axial_deg, 360.0), 0.0, 3.0);
  const double hub = std::hypot(inc.hub_moment_R_n_m[0], inc.hub_moment_R_n_m[1]);
  EXPECT_GT(hub, 0.02);  // edgewise flow loads the advancing blade: not zero
  EXPECT_LT(hub, 0.2 * inc.k_a * 0.1);
}

TEST(StandRegression, TheAnalyticModesMatchTheSweepsMechanicsAlone) {
  const StandSweepResult& r = reduced_sweep();
  int found = 0;
  for (const RotorModes& lin : r.modes) {
    if (lin.with != std::vector<std::string>{"mechanics", "free_hub"}) continue;
    ++found;
    EXPECT_REL(r.analytic_modes.collective.per_rev, find_mode(lin, "lag_collective")->per_rev, 0.005);
    EXPECT_REL(r.analytic_modes.differential.per_rev, find_mode(lin, "lag_differential")->per_rev, 0.005);
  }
  EXPECT_EQ(found, 1);
}

TEST(StandRegression, LagModesConvergeWithDt) {
  // The lead-lag modes must not depend on the physics dt. Measured (dt 1e-4 / 5e-5): collective
  // 1.0692 / 1.0690, differential 0.4418 / 0.4418 per rev: bounds 1 %.
  const double c = 0.559646;
  RotorModesOptions smooth;
  smooth.hinge_friction = false;
  const RotorModes base = rotor_modes(load_model(bundled_model("test_stand.xml")), c, 0, smooth);
  test::TempMjcfDir dir("lag_dt");
  dir.replace("environment.xml", "timestep=\"0.0001\"", "timestep=\"0.00005\"");
  const RotorModes half = rotor_modes(load_model(dir.path("test_stand.xml")), c, 0, smooth);
  for (const char* name : {"lag_collective", "lag_differential"}) {
    ASSERT_TRUE(find_mode(base, name) && find_mode(half, name)) << name;
    std::printf("[lag dt] %s %.4f / %.4f /rev\n", name, find_mode(base, name)->per_rev, find_mode(half, name)->per_rev);
    EXPECT_REL(find_mode(half, name)->per_rev, find_mode(base, name)->per_rev, 0.01) << name;
  }
}

}  // namespace
}  // namespace hongsim
