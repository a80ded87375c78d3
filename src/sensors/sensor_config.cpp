#include "sensors/sensor_config.h"

#include <cmath>
#include <vector>

#include "sim/params.h"

namespace hongsim {

EncoderParams encoder_params_from_model(const mjModel* m) {
  EncoderParams p;
  p.rate_hz = param(m, "encoder.rate_hz");
  p.bits = static_cast<int>(param(m, "encoder.bits"));
  p.offset_residual_rad = param(m, "encoder.offset_residual_deg") * M_PI / 180;
  p.pwm_latency = param(m, "encoder.pwm_latency") != 0;
  p.filter_delay_s = param(m, "encoder.filter_delay_s");
  p.validate();
  return p;
}

ImuParams imu_params_from_model(const mjModel* m) {
  ImuParams p;
  p.rate_hz = param(m, "imu.rate_hz");
  p.gyro_noise_density = param(m, "imu.gyro_noise_density");
  p.accel_noise_density = param(m, "imu.accel_noise_density");
  p.gyro_bias_sigma = param(m, "imu.gyro_bias_sigma");
  p.accel_bias_sigma = param(m, "imu.accel_bias_sigma");
  p.gyro_bias_walk = param(m, "imu.gyro_bias_walk");
  p.accel_bias_walk = param(m, "imu.accel_bias_walk");
  const std::vector<double> offset = param_vector(m, "imu.gyro_bias_rad_s");
  for (int k = 0; k < 3; ++k) p.gyro_offset_rad_s[k] = offset.at(k);
  p.validate();
  return p;
}

}  // namespace hongsim
