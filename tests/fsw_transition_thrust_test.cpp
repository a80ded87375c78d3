// Transition thrust law (fsw/control/transition_thrust.h): the altitude loop of the
// tail-sitter's transition and fixed-wing flight.
#include <gtest/gtest.h>

#include <cmath>

#include "fsw/control/transition_thrust.h"

namespace hongsim::control {
namespace {

constexpr double kMass = 2.25;

ThrustScale scale() {
  ThrustScale s;
  s.mass_kg = kMass;
  s.thr_hover = 0.4;
  return s;
}

TEST(TransitionThrust, HoverThrustWithoutErrorAndFeedbackOverTheVerticalShare) {
  PositionControlParams p;
  TransitionThrust law(p);
  EXPECT_NEAR(law.update(0, 1, scale(), 0.01), kMass * kOneG, 1e-12);
  law.reset();
  // Sinking at 0.5 m/s: e_vz = -0.5 (NED, v_z = +0.5 down), first update (no integral yet).
  const double e = -0.5, cos_tilt = std::cos(65 * M_PI / 180);
  const double f = law.update(e, cos_tilt, scale(), 0.01);
  EXPECT_NEAR(f, kMass * kOneG - kMass * p.MPC_Z_VEL_P_ACC * e / cos_tilt, 1e-9);
  // The tilt's share is floored at 0.3 (the thrust axis near horizontal).
  law.reset();
  EXPECT_NEAR(law.update(e, 0.0, scale(), 0.01), kMass * kOneG - kMass * p.MPC_Z_VEL_P_ACC * e / 0.3, 1e-9);
}

TEST(TransitionThrust, IntegratorTrimsASteadyLoadAndDoesNotWindUpAtTheLimit) {
  PositionControlParams p;
  TransitionThrust law(p);
  // A vehicle whose wing carries a third of the weight: thrust settles at 2/3 m g.
  double vz = 0, f = 0;
  const double dt = 0.01;
  for (int k = 0; k < 3000; ++k) {
    f = law.update(-vz, 1, scale(), dt);
    vz += (kOneG - (f + kMass * kOneG / 3) / kMass) * dt;  // NED: + down
  }
  EXPECT_NEAR(f, 2.0 / 3.0 * kMass * kOneG, 1e-3);
  EXPECT_NEAR(vz, 0, 1e-4);
  // Held sinking for 10 s at full thrust: the integrator stops, so the thrust comes off the
  // limit as soon as the vehicle stops sinking.
  law.reset();
  const double f_max = scale().newtons(p.MPC_THR_MAX);
  for (int k = 0; k < 1000; ++k) EXPECT_NEAR(law.update(-10.0, 1, scale(), dt), f_max, 1e-9);
  EXPECT_LT(law.update(0.0, 1, scale(), dt), f_max);
}

}  // namespace
}  // namespace hongsim::control
