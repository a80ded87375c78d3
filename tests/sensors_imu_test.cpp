// IMU: determinism per seed, white-noise level, constant and random-walk bias.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensors/imu.h"

namespace hongsim {
namespace {

constexpr double kGyroTrue[3] = {0.1, -0.2, 0.3};
constexpr double kAccelTrue[3] = {0.0, 0.5, -9.81};

TEST(SensorsImu, SameSeedSameSequence) {
  ImuParams p;
  Imu a(p, 42), b(p, 42), c(p, 43);
  bool any_difference = false;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-3;
    const ImuSample sa = a.sample(kGyroTrue, kAccelTrue, t);
    const ImuSample sb = b.sample(kGyroTrue, kAccelTrue, t);
    const ImuSample sc = c.sample(kGyroTrue, kAccelTrue, t);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(sa.w_B_rad_s[i], sb.w_B_rad_s[i]);
      ASSERT_EQ(sa.a_B_m_s2[i], sb.a_B_m_s2[i]);
      any_difference |= sa.w_B_rad_s[i] != sc.w_B_rad_s[i];
    }
  }
  EXPECT_TRUE(any_difference);
  // reset(seed) restarts the sequence bit for bit.
  Imu d(p, 7);
  const ImuSample first = d.sample(kGyroTrue, kAccelTrue, 0.0);
  d.sample(kGyroTrue, kAccelTrue, 1e-3);
  d.reset(7);
  const ImuSample again = d.sample(kGyroTrue, kAccelTrue, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(first.w_B_rad_s[i], again.w_B_rad_s[i]);
    EXPECT_EQ(first.a_B_m_s2[i], again.a_B_m_s2[i]);
  }
}

TEST(SensorsImu, WhiteNoiseStdIsDensityTimesSqrtRate) {
  ImuParams p;
  p.gyro_bias_sigma = p.accel_bias_sigma = 0.0;
  p.gyro_bias_walk = p.accel_bias_walk = 0.0;
  Imu imu(p, 1);
  const int n = 100000;
  double sum_g[3] = {}, sq_g[3] = {}, sum_a[3] = {}, sq_a[3] = {};
  for (int k = 0; k < n; ++k) {
    const ImuSample s = imu.sample(kGyroTrue, kAccelTrue, k / p.rate_hz);
    for (int i = 0; i < 3; ++i) {
      const double eg = s.w_B_rad_s[i] - kGyroTrue[i], ea = s.a_B_m_s2[i] - kAccelTrue[i];
      sum_g[i] += eg, sq_g[i] += eg * eg, sum_a[i] += ea, sq_a[i] += ea * ea;
    }
  }
  const double sigma_g = p.gyro_noise_density * std::sqrt(p.rate_hz);   // 6.3e-3 rad/s
  const double sigma_a = p.accel_noise_density * std::sqrt(p.rate_hz);  // 0.047 m/s²
  for (int i = 0; i < 3; ++i) {
    const double std_g = std::sqrt(sq_g[i] / n - (sum_g[i] / n) * (sum_g[i] / n));
    const double std_a = std::sqrt(sq_a[i] / n - (sum_a[i] / n) * (sum_a[i] / n));
    EXPECT_NEAR(std_g / sigma_g, 1.0, 0.05) << "gyro axis " << i;
    EXPECT_NEAR(std_a / sigma_a, 1.0, 0.05) << "accel axis " << i;
    EXPECT_NEAR(sum_g[i] / n, 0.0, 5.0 * sigma_g / std::sqrt(n));  // zero mean
  }
}

TEST(SensorsImu, TurnOnBiasStaysWithoutRandomWalk) {
  ImuParams p;
  p.gyro_bias_walk = p.accel_bias_walk = 0.0;
  Imu imu(p, 3);
  double bias0[3];
  for (int i = 0; i < 3; ++i) bias0[i] = imu.gyro_bias()[i];
  EXPECT_GT(std::abs(bias0[0]) + std::abs(bias0[1]) + std::abs(bias0[2]), 0.0);
  const int n = 100000;
  double early[3] = {}, late[3] = {};
  for (int k = 0; k < n; ++k) {
    const ImuSample s = imu.sample(kGyroTrue, kAccelTrue, k * 1e-3);
    for (int i = 0; i < 3; ++i) (k < n / 2 ? early : late)[i] += s.w_B_rad_s[i] - kGyroTrue[i];
  }
  const double tol = 5.0 * p.gyro_noise_density * std::sqrt(p.rate_hz) / std::sqrt(n / 2.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(imu.gyro_bias()[i], bias0[i]);
    EXPECT_NEAR(early[i] / (n / 2), bias0[i], tol) << "axis " << i;
    EXPECT_NEAR(late[i] / (n / 2), bias0[i], tol) << "axis " << i;
  }
}

TEST(SensorsImu, BiasRandomWalkGrowsAsSqrtTime) {
  // Over T the bias walks by bias_walk·sqrt(T) (std over many seeds), independent of the
  // sampling interval.
  ImuParams p;
  p.gyro_bias_sigma = p.accel_bias_sigma = 0.0;
  p.gyro_bias_walk = 1e-3;
  const double horizon_s = 10.0;
  double sq = 0.0;
  int count = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Imu imu(p, seed);
    for (int k = 0; k <= 1000; ++k) imu.sample(kGyroTrue, kAccelTrue, k * horizon_s / 1000);
    for (int i = 0; i < 3; ++i, ++count) sq += imu.gyro_bias()[i] * imu.gyro_bias()[i];
  }
  EXPECT_NEAR(std::sqrt(sq / count) / (p.gyro_bias_walk * std::sqrt(horizon_s)), 1.0, 0.12);
}

TEST(SensorsImu, ValidateRejectsBadParameters) {
  ImuParams p;
  p.rate_hz = -1.0;
  try {
    Imu imu(p, 0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rate_hz = -1"), std::string::npos) << e.what();
  }
  ImuParams q;
  q.accel_noise_density = -1e-3;
  EXPECT_THROW(q.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hongsim
