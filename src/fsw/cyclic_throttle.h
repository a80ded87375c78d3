#pragma once
// The swashplateless cyclic throttle law, eq. (1) of the paper:
//   U_i = C_i + A_i cos(theta_i - phi_i + s_i gamma0)
// theta_i is the rotor angle in the common motor frame (angle of the positive blade from
// the frame's x axis, about the thrust axis), phi_i the commanded moment direction and
// gamma0 the lag compensation; its sign s_i is the rotor's spin direction about the thrust
// axis (+1 counter-clockwise), since the delay is opposite to the rotation.
#include <algorithm>
#include <cmath>

namespace hongsim {

struct CyclicCommand {
  double nominal;        // C, throttle 0..1
  double amplitude;      // A, throttle 0..1
  double phase_rad;      // phi
  double gamma0_rad;     // lag compensation
};

inline double cyclic_throttle(const CyclicCommand& c, double theta_rad, double spin_sign) {
  const double u = c.nominal + c.amplitude * std::cos(theta_rad - c.phase_rad + spin_sign * c.gamma0_rad);
  return std::clamp(u, 0.0, 1.0);
}

}  // namespace hongsim
