#pragma once
// Collective thrust in transition and fixed-wing flight, where the attitude is commanded and
// the thrust axis lies far from vertical (the paper's -65 deg): a vertical-velocity PI (the
// position controller's MPC_Z_* gains) around the hover thrust, its feedback divided by the
// thrust axis' vertical share. Not the hover law m (g - a_z) / cos(tilt): that makes the
// thrust carry the whole weight while the wing takes it over as the speed builds.
//
// Tried and left out (session 3): an airspeed loop taking the thrust down above a trim
// airspeed (PX4 TECS-like, FW_AIRSPD_TRIM 9 m/s, the paper's cruise). Held at -65 deg the
// aircraft has no level flight at that speed: with the thrust cut it sank at 2-4 m/s, the
// angle of attack grew and it lost pitch within 1-2 s. The paper's aircraft too "accelerated
// continuously" at -65 deg.
#include "fsw/control/control_math.h"
#include "fsw/control/control_params.h"

namespace hongsim::control {

class TransitionThrust {
 public:
  explicit TransitionThrust(const PositionControlParams& params) : p_(params) {}
  void reset() { integral_ = 0; }
  // e_vz: vertical-velocity error (NED, + down, m/s), including the altitude P term;
  // cos_tilt: vertical share of the thrust axis; `scale` gives the mass and the thrust limits
  // (0.1 m g and MPC_THR_MAX). Returns the thrust, N.
  double update(double e_vz, double cos_tilt, const ThrustScale& scale, double dt);

 private:
  PositionControlParams p_;
  double integral_ = 0;  // m/s^2
};

}  // namespace hongsim::control
