// Hinge stops act as stops (issue 2): driven hard enough that the blades slam into their
// +-20 deg stops every revolution, a hinge never passes a stop by more than 1 deg. MuJoCo's
// default soft limits would let it through by several degrees; rotor.xml's solreflimit /
// solimplimit make the stop stiff. Checked at every physics step of the whole run,
// including the step change from steady spin to full modulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fsw/cyclic_throttle.h"
#include "physics/blade_element_rotor.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "stand/stand_rig.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kStopDeg = 20.0;
constexpr double kAllowedOvershootDeg = 1.0;

// Spins up at throttle C, then applies U = C + A cos(theta - phi) from the true rotor angle
// at the 1 kHz mixer rate; returns the largest |hinge angle| of any blade of any rotor over
// every step of the run (deg).
double max_hinge_deg(Simulation& sim, double throttle, double amplitude, double spin_up_s, double drive_s) {
  mjData* d = sim.data();
  const auto& rotors = sim.rotor_aero().rotors();
  const double dt = sim.model()->opt.timestep;
  const int mixer_every = static_cast<int>(std::lround(1e-3 / dt));
  const int n_spin = static_cast<int>(std::lround(spin_up_s / dt));
  const int n_total = n_spin + static_cast<int>(std::lround(drive_s / dt));
  double peak = 0;
  for (int k = 0; k < n_total; ++k) {
    sim.step1();
    if (k % mixer_every == 0)
      for (std::size_t i = 0; i < rotors.size(); ++i) {
        const double theta = rotors[i].spin_sign * d->qpos[rotors[i].spin_qpos];
        const double a = k < n_spin ? 0.0 : amplitude;
        sim.set_throttle(static_cast<int>(i), cyclic_throttle({throttle, a, 0.0, 0.0}, theta, rotors[i].spin_sign));
      }
    sim.apply_effects();
    sim.step2();
    for (const auto& r : rotors)
      for (const auto& b : r.blades) peak = std::max(peak, std::fabs(d->qpos[b.hinge_qpos]));
  }
  return peak / kDeg;
}

TEST(HingeStop, StandAtLargeAmplitudeNeverPassesTheStops) {
  // 70 %, 100 %, 125 % and ~200 % of hover thrust (C = 0.46, 0.56, 0.64, 0.8), A = 0.3.
  for (double c : {0.46, 0.56, 0.64, 0.80}) {
    Simulation sim(load_model(bundled_model("test_stand.xml")), "stand");
    const double peak = max_hinge_deg(sim, c, 0.3, 0.5, 0.4);
    EXPECT_LE(peak, kStopDeg + kAllowedOvershootDeg) << "C = " << c;
    EXPECT_GE(peak, kStopDeg - 0.5) << "C = " << c << ": the stops were not reached, the test proves nothing";
  }
}

TEST(HingeStop, StandRigMeasurementWindowAtA03) {
  // The same through the stand rig's own encoder-driven law and averaging window.
  StandRig rig(load_model(bundled_model("test_stand.xml")));
  const StandMeasurement m = rig.measure({0.56, 0.3, 0.0, 0.0, 0.0});
  EXPECT_LE(m.hinge_peak_deg, kStopDeg + kAllowedOvershootDeg);
  EXPECT_GE(m.hinge_peak_deg, kStopDeg - 0.5);
}

TEST(HingeStop, AircraftRotorsNeverPassTheStops) {
  // Both Hong He rotors (rotor 2 mirrored: its hinge angles have the opposite sign for the
  // same physical lag), held in the air, driven at A = 0.3.
  Simulation sim(load_model(bundled_model("hong_he.xml")), "hong_he");
  const double p[3] = {0, 0, 1.5}, q[4] = {0, 1, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  const double peak = max_hinge_deg(sim, 0.56, 0.3, 0.5, 0.3);
  EXPECT_LE(peak, kStopDeg + kAllowedOvershootDeg);
  EXPECT_GE(peak, kStopDeg - 0.5);
}

}  // namespace
}  // namespace hongsim
