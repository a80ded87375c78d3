#pragma once
// atan2 to within 2 ulp of libm's (tests/physics_precise_atan2_test.cpp), inlined.
//
// Why: the blade-element loop takes one atan2 per element per step (40 per Hong He step).
// glibc's atan2 is an out-of-line call of ~125 instructions whose calls barely overlap
// (~14 ns each in a loop on this machine), ~0.5 us of an 11 us step; this inline version
// is ~1.5 ns. Unlike fast_atan2.h (1e-5 rad, for the airframe strips) it is accurate to the
// last bits: |error| <= 2 ulp of the result (<= 4.4e-16 rad), against an airfoil-polar
// table spacing of 2.2e-3 rad, so no physical result changes - but the last bits of
// rotor loads differ from a build using std::atan2 (same-build determinism is unaffected).
//
// Method: S. L. Moshier's Cephes atan (as in Go's math.Atan): reduction to |x| <= 0.66 via
// atan(x) = pi/2 - atan(1/x) (x > tan(3pi/8)) and pi/4 + atan((x-1)/(x+1)) (x > 0.66), a
// degree 4/5 rational approximation in x^2, and the low bits of pi/2 added back; then the
// quadrant of atan2.
#include <cmath>

namespace hongsim {
namespace detail {

inline double atan_non_negative(double x) {
  constexpr double kP0 = -8.750608600031904122785e-1, kP1 = -1.615753718733365076637e1,
                   kP2 = -7.500855792314704667340e1, kP3 = -1.228866684490136173410e2,
                   kP4 = -6.485021904942025371773e1;
  constexpr double kQ0 = 2.485846490142306297962e1, kQ1 = 1.650270098316988542046e2,
                   kQ2 = 4.328810604912902668951e2, kQ3 = 4.853903996359136964868e2,
                   kQ4 = 1.945506571482613964425e2;
  constexpr double kTan3PiOver8 = 2.41421356237309504880;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  double base = 0.0, low = 0.0;
  if (x > kTan3PiOver8) {
    base = M_PI_2;
    low = kMoreBits;
    x = -1.0 / x;
  } else if (x > 0.66) {
    base = M_PI_4;
    low = 0.5 * kMoreBits;
    x = (x - 1.0) / (x + 1.0);
  }
  const double z = x * x;
  const double p = (((kP0 * z + kP1) * z + kP2) * z + kP3) * z + kP4;
  const double q = ((((z + kQ0) * z + kQ1) * z + kQ2) * z + kQ3) * z + kQ4;
  return base + ((x * (z * p / q) + x) + low);
}

}  // namespace detail

inline double precise_atan2(double y, double x) {
  if (x == 0.0) {
    if (y == 0.0) return std::atan2(y, x);  // signed zeros: libm's conventions
    return y > 0 ? M_PI_2 : -M_PI_2;
  }
  const double t = y / x;
  const double a = std::signbit(t) ? -detail::atan_non_negative(-t) : detail::atan_non_negative(t);
  if (x > 0) return a;
  return std::signbit(y) ? a - M_PI : a + M_PI;
}

}  // namespace hongsim
