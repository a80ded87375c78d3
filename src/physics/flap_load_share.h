#pragma once
// How a wing section's angle-of-attack load divides between the wing ahead of a plain
// trailing-edge flap (the elevon) and the flap itself, over the full angle-of-attack circle.
//
// The elevon is the aft 21 % of the 0.28 m wing-plus-elevon section, not a plate of its own:
// in attached flow the thin-airfoil load  dp ~ cot(theta/2)  puts only a small share of the
// lift from the section's angle of attack on the flap (4.5 % of it on the aft 21 %), the
// section's centre of pressure staying at its quarter chord. After stall the load flattens
// out towards a plate's (centre of pressure 0.325 c ... 0.5 c at 90 deg). Returned is the
// flap's load per unit chord relative to the section mean, k(alpha):
//   attached   k = (pi - theta_h - sin theta_h) / (pi (1 - x_h)),  cos theta_h = 1 - 2 x_h
//   separated  k = 1 + 6 x_h (x_cp,plate(alpha) - 0.5)   (a load linear along the chord with the
//              plate's centre of pressure; k = 1 at 90 deg, > 1 in reversed flow, where the
//              flap leads)
// blended with the section polar's stall weight; x_h = hinge position / section chord.
// The flap's own deflection is not part of this: its load is the flap carry-over's
// (physics/wing_aero.h).
#include "physics/airfoil_polar.h"

namespace hongsim {

// Thin-airfoil share of the angle-of-attack lift on the flap behind x_h, per unit chord
// relative to the section mean (0.21 for x_h = 0.786).
double thin_airfoil_flap_load_share(double hinge_fraction);

class FlapLoadShareTable : public AngleTable {
 public:
  // `section` is the wing's polar (its stall weight), hinge_fraction = wing chord / section chord.
  FlapLoadShareTable(const AirfoilPolarParams& section, double hinge_fraction);
};

}  // namespace hongsim
