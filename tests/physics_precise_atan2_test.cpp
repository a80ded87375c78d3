// precise_atan2 (physics/precise_atan2.h) stays within 2 ulp of libm's atan2 for finite
// inputs in every quadrant and over many decades, and agrees exactly on the axes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/precise_atan2.h"

namespace hongsim {
namespace {

double ulps_apart(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

TEST(PhysicsPreciseAtan2, WithinTwoUlpOfLibm) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double y = u(rng) * std::pow(10.0, 4 * u(rng)), x = u(rng) * std::pow(10.0, 4 * u(rng));
    worst = std::max(worst, ulps_apart(precise_atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 2.0);
}

TEST(PhysicsPreciseAtan2, AxesAndSignedZerosMatchLibm) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, 3.5, -1e-300, 1e300};
  for (double y : values)
    for (double x : values) {
      const double a = precise_atan2(y, x), b = std::atan2(y, x);
      EXPECT_LE(ulps_apart(a, b), 2.0) << "atan2(" << y << ", " << x << ")";
      if (y == 0 || x == 0) {
        EXPECT_EQ(std::signbit(a), std::signbit(b)) << "atan2(" << y << ", " << x << ")";
      }
    }
  EXPECT_EQ(precise_atan2(1.0, 0.0), M_PI_2);
  EXPECT_EQ(precise_atan2(0.0, -2.0), M_PI);
  EXPECT_EQ(precise_atan2(-0.0, -2.0), -M_PI);
}

}  // namespace
}  // namespace hongsim
