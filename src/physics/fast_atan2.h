#pragma once
// atan2 from the 9th-order polynomial of Abramowitz & Stegun 4.4.49 on [0, 1] (|error| ~
// 1e-5 rad = 0.0006 deg, well below the 0.125 deg spacing of the airfoil polar tables) and
// octant symmetry: ~4x cheaper than libm's, and the strip loop calls it twice per strip.
#include <cmath>

namespace hongsim {

inline double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0.0) return 0.0;
  const double a = mn / mx, s = a * a;
  double r = a * (0.9998660 + s * (-0.3302995 + s * (0.1801410 + s * (-0.0851330 + s * 0.0208351))));
  if (ay > ax) r = 0.5 * M_PI - r;
  if (x < 0) r = M_PI - r;
  return y < 0 ? -r : r;
}

}  // namespace hongsim
