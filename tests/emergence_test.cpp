// Honest emergence (issue 2): the swashplateless cyclic moment comes out of the jointed
// blades' dynamics and the per-blade aerodynamics, never from a formula. On the stand at
// hover throttle with A = 0.1: a clear moment with the real hub; none with the hinges
// locked, none with the skew set to 0 (pure lead-lag, no pitch coupling); and with a
// "symmetric" hub (both blades' hinge axis = blade 1's, so lag changes both pitches the
// same way) no steady moment but a once-per-revolution thrust oscillation instead.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "fsw/cyclic_throttle.h"
#include "physics/blade_element_rotor.h"
#include "sim/model.h"
#include "stand/stand_rig.h"
#include "stand/rotor_design.h"
#include "stand/stand_sweep.h"

namespace hongsim {
namespace {

// Hover throttle of the stand (11.0 N per rotor; hongsim stand finds C = 0.5596).
constexpr double kHoverThrottle = 0.56;
constexpr double kAmplitude = 0.1;

enum class Hub { kNominal, kLocked, kZeroSkew, kSymmetric };

ModelPtr stand_model(Hub hub) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  switch (hub) {
    case Hub::kNominal: break;
    case Hub::kLocked: lock_blade_hinges(m.get()); break;
    case Hub::kZeroSkew: set_hinge_skew(m.get(), 0); break;
    case Hub::kSymmetric: {
      const RotorRef r = find_rotors(m.get()).at(0);
      const double* a1 = m->jnt_axis + 3 * m->dof_jntid[r.blades[0].hinge_dof];
      double* a2 = m->jnt_axis + 3 * m->dof_jntid[r.blades[1].hinge_dof];
      mju_copy3(a2, a1);
      DataPtr d(mj_makeData(m.get()));
      mj_setConst(m.get(), d.get());
      break;
    }
  }
  return m;
}

struct Response {
  StandMeasurement m;
  double thrust_1p_rel;  // once-per-revolution thrust amplitude / mean thrust
};

// Measures the load-cell moment the way `hongsim stand` does, then keeps driving the same
// cyclic law (true rotor angle, every step) for 20 revolutions and takes the 1/rev Fourier
// component of the aerodynamic thrust against the rotor angle.
Response respond(Hub hub) {
  StandRig rig(stand_model(hub));
  Response out{};
  const StandPoint p{kHoverThrottle, kAmplitude, 0.0, 0.0, 0.0};
  out.m = rig.measure(p);
  Simulation& sim = rig.simulation();
  mjData* d = sim.data();
  const RotorRef& r = rig.rotor();
  const double theta0 = r.spin_sign * d->qpos[r.spin_qpos];
  std::complex<double> c1 = 0;
  double mean = 0;
  long n = 0;
  while (r.spin_sign * d->qpos[r.spin_qpos] - theta0 < 20 * 2 * M_PI) {
    sim.step1();
    const double theta = r.spin_sign * d->qpos[r.spin_qpos];
    sim.set_throttle(0, cyclic_throttle({p.throttle, p.amplitude, 0.0, 0.0}, theta, r.spin_sign));
    sim.apply_effects();
    const double thrust = sim.rotor_aero().telemetry(d, 0)[RotorAeroTelemetry::kThrust];
    sim.step2();
    c1 += thrust * std::exp(std::complex<double>(0, -theta));
    mean += thrust;
    ++n;
  }
  mean /= static_cast<double>(n);
  out.thrust_1p_rel = 2.0 * std::abs(c1) / static_cast<double>(n) / mean;
  return out;
}

// Measured (dt 1e-4, hover C 0.56, A 0.1, phi 0):
//   hub         |M| (N m)   thrust (N)  1/rev thrust / mean   blade-1 hinge swing (deg)
//   nominal     0.487       9.15        0.221                 13.3
//   locked      5.9e-6      11.02       0.005                 0
//   zero skew   7e-18       10.86       0.165                 9.2
//   symmetric   1e-15       10.55       0.492                 7.9
// The nominal and zero-skew hubs also show a 1/rev thrust oscillation: a torque-modulated
// light hub makes both blades lead and lag together, so their airspeed swings once per
// revolution (the speed modulation NTNU's "A" measures). The symmetric hub adds a collective
// pitch swing on top of it. Bounds: the brief's 0.3 N m, 1 % and 5 %; the oscillation
// bounds at about half the measured ratios (3.0x zero skew, 2.2x nominal).
TEST(Emergence, CyclicMomentComesFromTheSkewedMirroredHinges) {
  const Response nominal = respond(Hub::kNominal);
  EXPECT_GT(nominal.m.moment_n_m, 0.3);
  EXPECT_GT(nominal.m.hinge_swing_deg, 5.0);  // the blades really lead and lag

  const Response locked = respond(Hub::kLocked);
  EXPECT_LT(locked.m.moment_n_m, 0.01 * nominal.m.moment_n_m);
  EXPECT_LT(locked.m.hinge_swing_deg, 0.01);

  const Response zero_skew = respond(Hub::kZeroSkew);
  EXPECT_LT(zero_skew.m.moment_n_m, 0.01 * nominal.m.moment_n_m);
  EXPECT_GT(zero_skew.m.hinge_swing_deg, 5.0);  // lead-lag without pitch coupling

  const Response symmetric = respond(Hub::kSymmetric);
  EXPECT_LT(symmetric.m.moment_n_m, 0.05 * nominal.m.moment_n_m);
  EXPECT_GT(symmetric.m.hinge_swing_deg, 5.0);
  EXPECT_GT(symmetric.thrust_1p_rel, 1.5 * zero_skew.thrust_1p_rel);
  EXPECT_GT(symmetric.thrust_1p_rel, 1.5 * nominal.thrust_1p_rel);
  EXPECT_GT(symmetric.thrust_1p_rel, 0.3);
}

TEST(Emergence, MomentDirectionFollowsTheCommandedPhase) {
  // The emergent moment is a real vector quantity of the hub, not a scalar: turning phi by
  // 90 deg turns the measured thrust azimuth by 90 deg in the rotor's sense of rotation.
  StandRig rig(load_model(bundled_model("test_stand.xml")));
  const double s = rig.rotor().spin_sign;
  const StandMeasurement at0 = rig.measure({kHoverThrottle, 0.05, 0.0, 0.0, 0.0});
  const StandMeasurement at90 = rig.measure({kHoverThrottle, 0.05, 90.0, 0.0, 0.0});
  const double turned = std::remainder(s * (at90.thrust_azimuth_deg - at0.thrust_azimuth_deg), 360.0);
  // The stand sweep's phase-tracking RMS is 0.14 deg: 2 deg is generous and still rules out
  // anything but one-for-one tracking.
  EXPECT_NEAR(turned, 90.0, 2.0);
  EXPECT_NEAR(at90.moment_n_m, at0.moment_n_m, 0.02 * at0.moment_n_m);
}

}  // namespace
}  // namespace hongsim
