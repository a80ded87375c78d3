#pragma once
// Effect "elevon_ground_effect" (DESIGN §4.5; paper §I, after Baker et al. 1970): standing on
// its short landing gear, the aircraft's elevons sit inside the region where the rotor
// slipstream is stopped and turned outwards by the floor, so the slipstream dynamic pressure
// they deflect - and with it their moment - drops near the ground. Modelled as a factor on
// the slipstream dynamic pressure at the elevon strips (and on the flap carry-over lift it
// induces on the wing ahead of them):
//     k(h) = 1 - k0 exp(-(h/D) / h0),
// h = distance from the elevon trailing edge to the solid surface below, measured along the
// slipstream (the jet-to-wall distance), D = prop diameter. Parameters `k` (= k0, the loss
// at h = 0) and `h0` (decay height in prop diameters); their estimate is in
// mjcf/airframe_aero.xml.
#include <cmath>

namespace hongsim {

// h_over_d < 0 means no surface below: no loss.
inline double elevon_ground_factor(double h_over_d, double k0, double h0) {
  if (h_over_d < 0) return 1.0;
  return 1.0 - k0 * std::exp(-h_over_d / h0);
}

}  // namespace hongsim
