#include "physics/flap_load_share.h"

#include <algorithm>
#include <cmath>

namespace hongsim {

double thin_airfoil_flap_load_share(double x_h) {
  // Lift aft of x_h: integral of (1 + cos theta) d theta from theta_h to pi, over pi.
  const double theta_h = std::acos(1 - 2 * x_h);
  return (M_PI - theta_h - std::sin(theta_h)) / (M_PI * (1 - x_h));
}

FlapLoadShareTable::FlapLoadShareTable(const AirfoilPolarParams& section, double x_h)
    : AngleTable([&section, x_h, attached = thin_airfoil_flap_load_share(x_h)](double a) {
        const double sigma = stall_weight(section, a);
        const double separated = std::max(0.0, 1 + 6 * x_h * (flat_plate_centre_of_pressure(a) - 0.5));
        return (1 - sigma) * attached + sigma * separated;
      }) {}

}  // namespace hongsim
