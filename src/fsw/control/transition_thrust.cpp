#include "fsw/control/transition_thrust.h"

#include <algorithm>

namespace hongsim::control {

double TransitionThrust::update(double e_vz, double cos_tilt, const ThrustScale& scale, double dt) {
  const double m = scale.mass_kg, f_min = 0.1 * m * kOneG, f_max = scale.newtons(p_.MPC_THR_MAX);
  const double f = m * kOneG - m * (p_.MPC_Z_VEL_P_ACC * e_vz + integral_) / std::max(0.3, cos_tilt);
  // Integrate only while the thrust is inside its limits, or when it brings it back in.
  const double di = p_.MPC_Z_VEL_I_ACC * e_vz * dt;
  if ((f < f_max || di > 0) && (f > f_min || di < 0)) integral_ += di;
  return std::clamp(f, f_min, f_max);
}

}  // namespace hongsim::control
