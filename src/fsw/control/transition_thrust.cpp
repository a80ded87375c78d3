#include "fsw/control/transition_thrust.h"

#include <algorithm>

namespace hongsim::control {

TransitionThrust::TransitionThrust(const PositionControlParams& params, const ThrustScale& scale)
    : p_(params),
      mass_(scale.mass_kg),
      f_min_(0.1 * scale.mass_kg * kOneG),
      f_max_(scale.newtons(params.MPC_THR_MAX)) {}

double TransitionThrust::update(double e_vz, double cos_tilt, double dt) {
  const double f = mass_ * kOneG - mass_ * (p_.MPC_Z_VEL_P_ACC * e_vz + integral_) / std::max(0.3, cos_tilt);
  // Integrate only while the thrust is inside its limits, or when it brings it back in.
  const double di = p_.MPC_Z_VEL_I_ACC * e_vz * dt;
  if ((f < f_max_ || di > 0) && (f > f_min_ || di < 0)) integral_ += di;
  return std::clamp(f, f_min_, f_max_);
}

}  // namespace hongsim::control
