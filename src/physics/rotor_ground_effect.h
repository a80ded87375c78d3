#pragma once
// Rotor ground effect (Cheeseman & Bennett 1955): T_IGE/T_OGE = 1 / (1 - (R/4z)^2) at
// constant power, applied as the equivalent reduction of the induced velocity at the disc,
// v_IGE = (1 - (R/4z)^2) v_OGE. z is the hub height along the shaft axis, clamped below at
// min_height_ratio * R where the image-vortex model stops being meaningful.
#include <algorithm>

namespace hongsim {

inline double ground_effect_inflow_factor(double height_m, double radius_m,
                                          double min_height_ratio) {
  const double z = std::max(height_m, min_height_ratio * radius_m);
  const double q = radius_m / (4 * z);
  return 1.0 - q * q;
}

}  // namespace hongsim
