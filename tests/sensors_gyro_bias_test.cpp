// imu.gyro_bias_rad_s: a constant, uncalibrated gyro offset. With noise and random bias off
// the gyro reads exactly true + offset; with them on, the same seed gives the same noise and
// the output shifts by the offset; the flight software's calibration (gyro_bias()) does not
// see it; the model's value reaches the IMU.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/imu.h"
#include "sensors/sensor_config.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {
namespace {

constexpr double kGyroTrue[3] = {0.1, -0.2, 0.3};
constexpr double kAccelTrue[3] = {0.0, 0.5, -9.81};
constexpr double kOffset[3] = {0.01, -0.05, 0.1};

ImuParams with_offset(bool noise) {
  ImuParams p;
  if (!noise) {
    p.gyro_noise_density = p.accel_noise_density = 0;
    p.gyro_bias_sigma = p.accel_bias_sigma = 0;
    p.gyro_bias_walk = p.accel_bias_walk = 0;
  }
  for (int k = 0; k < 3; ++k) p.gyro_offset_rad_s[k] = kOffset[k];
  return p;
}

TEST(SensorsGyroBias, NoiseOffTheMeanShiftsByExactlyTheBias) {
  Imu imu(with_offset(false), 3);
  double sum[3] = {0, 0, 0};
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    const ImuSample s = imu.sample(kGyroTrue, kAccelTrue, k * 1e-3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(s.w_B_rad_s[i], kGyroTrue[i] + kOffset[i]) << i;
      EXPECT_EQ(s.a_B_m_s2[i], kAccelTrue[i]) << i;  // the accelerometer is untouched
      sum[i] += s.w_B_rad_s[i];
    }
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sum[i] / n - kGyroTrue[i], kOffset[i], 1e-12) << i;
  // Not part of the turn-on bias the flight software calibrates out.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(imu.gyro_bias()[i], 0.0);
}

TEST(SensorsGyroBias, WithNoiseTheSameSeedShiftsByTheBias) {
  ImuParams plain;
  Imu a(plain, 11), b(with_offset(true), 11);
  for (int k = 0; k < 1000; ++k) {
    const ImuSample sa = a.sample(kGyroTrue, kAccelTrue, k * 1e-3);
    const ImuSample sb = b.sample(kGyroTrue, kAccelTrue, k * 1e-3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(sb.w_B_rad_s[i] - sa.w_B_rad_s[i], kOffset[i], 1e-15) << i;
      EXPECT_EQ(sb.a_B_m_s2[i], sa.a_B_m_s2[i]);
    }
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.gyro_bias()[i], b.gyro_bias()[i]);
}

TEST(SensorsGyroBias, ReadFromTheModel) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  for (double o : imu_params_from_model(m.get()).gyro_offset_rad_s) EXPECT_EQ(o, 0.0);  // bundled: off
  set_param(m.get(), "imu.gyro_bias_rad_s", {kOffset[0], kOffset[1], kOffset[2]});
  const ImuParams p = imu_params_from_model(m.get());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.gyro_offset_rad_s[i], kOffset[i]);
  EXPECT_THROW(set_param(m.get(), "imu.gyro_bias_rad_s", {0.2, 0, 0}), std::exception);
}

}  // namespace
}  // namespace hongsim
