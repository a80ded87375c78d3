// rotor_thrust_loss.fraction: rotor i's blade-element lift is scaled by (1 - fraction[i]).
// Both Hong He rotors held at one fixed speed on the held airframe: rotor 1 loses thrust,
// rotor 2 keeps its own. With the induced inflow off the drop is the fraction (the lift
// alone; the profile drag is kept); with it on, the smaller induced velocity of the weaker
// rotor gives part of it back, so the drop is smaller than the fraction.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "physics/blade_element_rotor.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

// Mean thrust of each rotor over the last 0.1 s of 0.4 s at a fixed speed (the hubs'
// speed reset every step, motors off), the airframe held 1.5 m up in hover attitude.
std::array<double, 2> thrust_at_fixed_speed(double loss1, double loss2, bool inflow) {
  ModelPtr model = load_model(bundled_model("hong_he.xml"));
  set_param(model.get(), "rotor_thrust_loss.fraction", {loss1, loss2});
  set_param(model.get(), "motor_esc.enabled", {0});
  set_param(model.get(), "induced_inflow.enabled", {inflow ? 1.0 : 0.0});
  Simulation sim(std::move(model), "thrust_loss");
  const double p[3] = {0, 0, 1.5}, q[4] = {0, 1, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  const auto& rotors = sim.rotor_aero().rotors();
  std::array<double, 2> sum{0, 0};
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    for (const auto& r : rotors) sim.data()->qvel[r.spin_dof] = 550.0;
    sim.step();
    if (k >= 3000) {
      for (int i = 0; i < 2; ++i) sum[i] += sim.rotor_aero().telemetry(sim.data(), i)[RotorAeroTelemetry::kThrust];
      ++n;
    }
  }
  return {sum[0] / n, sum[1] / n};
}

TEST(PhysicsRotorThrustLoss, Rotor1LosesTheFractionOfItsThrustRotor2KeepsIts) {
  const double f = 0.3;
  const auto intact = thrust_at_fixed_speed(0, 0, false);
  const auto damaged = thrust_at_fixed_speed(f, 0, false);
  EXPECT_GT(intact[0], 5.0);  // ~hover thrust at 550 rad/s
  const double drop = 1 - damaged[0] / intact[0];
  std::printf("  thrust loss 0.3, inflow off: rotor 1 %.3f -> %.3f N (drop %.3f), rotor 2 %.3f -> %.3f N\n",
              intact[0], damaged[0], drop, intact[1], damaged[1]);
  EXPECT_NEAR(drop, f, 0.1 * f) << "rotor 1 " << intact[0] << " -> " << damaged[0] << " N";
  EXPECT_NEAR(damaged[1] / intact[1], 1.0, 0.005) << "rotor 2 " << intact[1] << " -> " << damaged[1] << " N";
  // The second value acts on rotor 2 only.
  const auto damaged2 = thrust_at_fixed_speed(0, f, false);
  EXPECT_NEAR(1 - damaged2[1] / intact[1], f, 0.1 * f);
  EXPECT_NEAR(damaged2[0] / intact[0], 1.0, 0.005);
}

TEST(PhysicsRotorThrustLoss, InflowReliefMakesTheDropSmallerThanTheFraction) {
  const double f = 0.3;
  const auto intact = thrust_at_fixed_speed(0, 0, true);
  const auto damaged = thrust_at_fixed_speed(f, 0, true);
  const double drop = 1 - damaged[0] / intact[0];
  std::printf("  thrust loss 0.3 with inflow: rotor 1 %.3f -> %.3f N (drop %.3f), rotor 2 %.3f -> %.3f N\n",
              intact[0], damaged[0], drop, intact[1], damaged[1]);
  EXPECT_GT(drop, 0.5 * f) << intact[0] << " -> " << damaged[0] << " N";
  EXPECT_LT(drop, f);
  EXPECT_NEAR(damaged[1] / intact[1], 1.0, 0.005);
}

TEST(PhysicsRotorThrustLoss, BundledValueIsOffAndExactlyOne) {
  // The stand has one rotor: it takes the first value.
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  EXPECT_EQ(param_vector(m.get(), "rotor_thrust_loss.fraction"), (std::vector<double>{0, 0}));
  EXPECT_THROW(set_param(m.get(), "rotor_thrust_loss.fraction", {0.6, 0}), std::exception);
  EXPECT_THROW(set_param(m.get(), "rotor_thrust_loss.fraction", {0.1}), std::exception);
}

}  // namespace
}  // namespace hongsim
