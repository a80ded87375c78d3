#include "sensors/imu.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

void require(const char* name, double v, bool positive) {
  const bool ok = std::isfinite(v) && (positive ? v > 0.0 : v >= 0.0);
  if (ok) return;
  std::ostringstream msg;
  msg.precision(10);
  msg << "ImuParams: " << name << " = " << v << " is out of range; allowed "
      << (positive ? "(0, inf)" : "[0, inf)");
  throw std::invalid_argument(msg.str());
}

}  // namespace

void ImuParams::validate() const {
  require("rate_hz", rate_hz, true);
  require("gyro_noise_density", gyro_noise_density, false);
  require("accel_noise_density", accel_noise_density, false);
  require("gyro_bias_sigma", gyro_bias_sigma, false);
  require("accel_bias_sigma", accel_bias_sigma, false);
  require("gyro_bias_walk", gyro_bias_walk, false);
  require("accel_bias_walk", accel_bias_walk, false);
  for (double o : gyro_offset_rad_s)
    if (!std::isfinite(o)) require("gyro_offset_rad_s", o, false);
}

Imu::Imu(const ImuParams& params, std::uint64_t seed) : params_(params) {
  params_.validate();
  reset(seed);
}

void Imu::reset(std::uint64_t seed) {
  rng_.seed(seed);
  for (int k = 0; k < 3; ++k) gyro_bias_[k] = params_.gyro_bias_sigma * normal();
  for (int k = 0; k < 3; ++k) accel_bias_[k] = params_.accel_bias_sigma * normal();
  has_last_ = false;
  t_last_s_ = 0.0;
}

double Imu::normal() {
  // Uniforms in (0, 1] from the top 53 bits, so log() never sees 0.
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

ImuSample Imu::sample(const double gyro_true[3], const double accel_true[3], double t_s) {
  // Bias random walk over the time since the previous sample (none before the first).
  const double dt_s = has_last_ && t_s > t_last_s_ ? t_s - t_last_s_ : 0.0;
  has_last_ = true;
  t_last_s_ = t_s;
  const double sqrt_dt = std::sqrt(dt_s);
  const double sqrt_rate = std::sqrt(params_.rate_hz);
  const double gyro_white = params_.gyro_noise_density * sqrt_rate;
  const double accel_white = params_.accel_noise_density * sqrt_rate;

  ImuSample out{};
  out.t_s = t_s;
  // Fixed draw order (gyro walk, gyro noise, accel walk, accel noise; x, y, z) so a seed
  // always gives the same sequence.
  for (int k = 0; k < 3; ++k) {
    gyro_bias_[k] += params_.gyro_bias_walk * sqrt_dt * normal();
    out.w_B_rad_s[k] = gyro_true[k] + gyro_bias_[k] + gyro_white * normal();
    // Skipped at 0 so "off" is bit-identical (adding +0 would turn a -0 into +0).
    if (params_.gyro_offset_rad_s[k] != 0.0) out.w_B_rad_s[k] += params_.gyro_offset_rad_s[k];
  }
  for (int k = 0; k < 3; ++k) {
    accel_bias_[k] += params_.accel_bias_walk * sqrt_dt * normal();
    out.a_B_m_s2[k] = accel_true[k] + accel_bias_[k] + accel_white * normal();
  }
  return out;
}

}  // namespace hongsim
