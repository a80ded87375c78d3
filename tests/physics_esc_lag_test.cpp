// esc_lag: the ESC's throttle filtering is a first-order lag after the command latency.
// Its step response reaches 1 - 1/e at tau (the applied duty on the stand, to one physics
// step), and tau = 0 is exactly the model without the lag.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "physics/blade_element_rotor.h"
#include "physics/esc_lag.h"
#include "physics/powertrain.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

constexpr double kOneMinusInvE = 0.63212055882855767;

TEST(PhysicsEscLag, StepResponseOfTheFilterIsExponential) {
  const double dt = 1e-4, tau = 0.02;
  EscLag lag(tau, dt);
  double y = 0;
  for (int k = 1; k <= 600; ++k) {
    const double mean = lag.step(y, 1.0);
    // State: the exact exponential at the end of the step; output: its mean over the step.
    EXPECT_NEAR(y, -std::expm1(-k * dt / tau), 1e-12) << k;
    const double expect_mean = 1 - tau / dt * (std::exp(-(k - 1) * dt / tau) - std::exp(-k * dt / tau));
    EXPECT_NEAR(mean, expect_mean, 1e-12) << k;
  }
  // Off: pass-through, state follows the command.
  EscLag off(0.0, dt);
  EXPECT_FALSE(off.on());
  double z = 0.3;
  EXPECT_EQ(off.step(z, 0.7), 0.7);
  EXPECT_EQ(z, 0.7);
  EXPECT_THROW(EscLag(-1e-3, dt), std::invalid_argument);
}

TEST(PhysicsEscLag, AppliedDutyOnTheStandReaches63PercentAtTau) {
  for (double tau : {0.005, 0.02, 0.06}) {
    ModelPtr m = load_model(bundled_model("test_stand.xml"));
    set_param(m.get(), "motor_esc.latency_s", {0.0});  // the lag alone
    set_param(m.get(), "esc_lag.tau_s", {tau});
    Simulation sim(std::move(m), "esc_lag");
    const double dt = sim.model()->opt.timestep;
    const double u = 0.5;
    sim.set_throttle(0, u);
    double t63 = -1;
    for (int k = 0; k < static_cast<int>(2 * tau / dt); ++k) {
      sim.step();
      // The applied duty is the mean over the step: it belongs to the step's midpoint.
      if (t63 < 0 && sim.powertrain().applied_throttle(sim.data(), 0) >= kOneMinusInvE * u)
        t63 = sim.data()->time - 0.5 * dt;
    }
    EXPECT_NEAR(t63, tau, dt) << "tau " << tau;
    EXPECT_NEAR(sim.powertrain().applied_throttle(sim.data(), 0), u * (1 - std::exp(-2.0)), 0.01 * u);
    // reset() puts the ESC back at rest.
    sim.reset();
    sim.set_throttle(0, u);
    sim.step();
    EXPECT_LT(sim.powertrain().applied_throttle(sim.data(), 0), 0.1 * u);
  }
}

TEST(PhysicsEscLag, TauZeroIsBitIdenticalToNoLag) {
  // The bundled stand (tau 0) against a copy without the esc_lag line, under a throttle
  // schedule with steps and a once-per-revolution-like modulation.
  test::TempMjcfDir dir("esc_lag_absent");
  dir.replace("powertrain.xml", "<numeric name=\"esc_lag.tau_s\" data=\"0\"/>", "");
  Simulation with(load_model(bundled_model("test_stand.xml")), "tau0");
  Simulation without(load_model(dir.path("test_stand.xml")), "none");
  ASSERT_FALSE(has_param(without.model(), "esc_lag.tau_s"));
  ASSERT_EQ(param(with.model(), "esc_lag.tau_s"), 0.0);
  for (int k = 0; k < 3000; ++k) {
    const double t = k * 1e-4;
    const double u = (t < 0.1 ? 0.3 : 0.55) + 0.05 * std::sin(2 * M_PI * 90 * t);
    with.set_throttle(0, u);
    without.set_throttle(0, u);
    with.step();
    without.step();
  }
  const mjModel* m = with.model();
  EXPECT_EQ(std::memcmp(with.data()->qpos, without.data()->qpos, sizeof(double) * m->nq), 0);
  EXPECT_EQ(std::memcmp(with.data()->qvel, without.data()->qvel, sizeof(double) * m->nv), 0);
  EXPECT_EQ(std::memcmp(with.data()->userdata, without.data()->userdata, sizeof(double) * m->nuserdata), 0);
  EXPECT_EQ(std::memcmp(with.data()->sensordata, without.data()->sensordata, sizeof(double) * m->nsensordata), 0);
  EXPECT_GT(with.data()->qvel[with.rotor_aero().rotors()[0].spin_dof], 300.0);  // it ran
}

}  // namespace
}  // namespace hongsim
