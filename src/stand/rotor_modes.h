#pragma once
// The stand rotor's modes (issue 13 §1): the linearization of the spinning rotor about its
// steady state, by finite differences of the simulator's own step map.
//
// In axial flow with no cyclic (A = 0) nothing in the stand depends on the hub's azimuth: the
// two blades are alike, the blade-element loads and the inflow are azimuth-independent, gravity
// lies along the shaft and the law's throttle is constant. In the rotating frame the system is
// time-invariant, the hub angle is a cyclic coordinate, and the map over a short time h has
// eigenvalues mu = exp(lambda h). h is a twelfth of a revolution, so frequencies up to 6 /rev
// are read without the aliasing a one-revolution (Floquet) map has: a lag mode at 1.04 /rev and
// one at 0.04 /rev have the same one-revolution multiplier.
//
// State: every hinge angle, every joint rate (the hub's speed among them) and the effects'
// continuous states in mjData::userdata (motor currents, dynamic inflow, ESC lag, the battery);
// not the hub angle, the command delay line (the command is constant) or telemetry.
#include <string>
#include <vector>

#include "sim/model.h"

namespace hongsim {

struct RotorModesOptions {
  bool aerodynamics = true;    // blade-element loads and inflow; off: in vacuum
  bool motor = true;           // motor, ESC and battery; off: the hub spun to the speed and
                               // driven by drive_torque_n_m (an ideal torque source: no back-EMF)
  double drive_torque_n_m = 0;
  bool hinge_friction = true;  // the hinges' dry friction (MuJoCo frictionloss); off: none
  double settle_s = 1.5;       // spin-up and settling before the linearization
};

struct RotorMode {
  // lag_collective | lag_differential (the oscillatory lag modes) | hinge_stuck (a hinge held by
  // its dry friction) | lag_overdamped | hub_speed | motor_current | inflow | battery | esc_lag
  std::string name;
  double per_rev;          // damped frequency over the rotor's speed (0: a real mode)
  double damping_ratio;    // -Re(lambda) / |lambda|
  double time_constant_s;  // 1 / -Re(lambda) (inf for a neutral mode)
  double lambda_re, lambda_im;  // 1/s
};

struct RotorModes {
  double throttle, speed_rad_s, h_s;
  double drive_torque_n_m;        // the motor's shaft torque at the steady state
  std::vector<std::string> with;  // the physics included
  std::vector<RotorMode> modes;   // oscillatory ones first, by frequency
  // The steady state's own drift over h (largest hinge-rate change, rad/s): the lag motion
  // must have died out for the linearization to be about an equilibrium.
  double equilibrium_drift;
};

// `throttle` is the law's C; without the motor the hub is spun to `speed_rad_s` (> 0) instead.
// The options' switches are applied to `model` (a stand model, test_stand.xml or a variant).
RotorModes rotor_modes(ModelPtr model, double throttle, double speed_rad_s, const RotorModesOptions& options);

}  // namespace hongsim
