#pragma once
// IMU model (Pixhawk 4 mini: ICM-20689 primary, BMI055 secondary), sampled at 1 kHz.
//
// measured = true + bias + white noise (+ a constant gyro offset), with
//   white noise std  = noise_density · sqrt(rate_hz)   (the sample is a 1/rate average),
//   bias             = turn-on residual ~ N(0, bias_sigma) drawn at reset, then a random
//                      walk of bias_walk · sqrt(Δt) per sample (Δt = time since the last one),
//   gyro offset      = a constant, uncalibrated offset (named effect "gyro_bias",
//                      imu.gyro_bias_rad_s): unlike the turn-on bias, which gyro_bias()
//                      reports to the flight software's calibration, nothing knows it.
// Inputs are MuJoCo's gyro and accelerometer (specific force) sensors in the body frame.
// Scale factor, misalignment, g-sensitivity, saturation and the sensor's internal low-pass
// are not modelled.
//
// Default values (datasheet-class estimates, then margin for airframe vibration):
//  - gyro noise: ICM-20689 0.008 °/s/√Hz = 1.40e-4 rad/s/√Hz; +40 % => 2.0e-4.
//  - accel noise: ICM-20689 100 µg/√Hz = 9.8e-4 m/s²/√Hz; +50 % => 1.5e-3.
//  - turn-on bias after PX4 calibration (residual, estimate): gyro 0.1 °/s = 1.75e-3 rad/s,
//    accel 2 mg ≈ 0.02 m/s².
//  - bias random walk (RotorS/PX4-Gazebo IMU defaults, ADIS16448 class): gyro 3.9e-5
//    rad/s²/√Hz, accel 6e-3 m/s³/√Hz.
//
// Flight-side sensor: the RNG lives in the object (std::mt19937_64, fully specified by the
// standard), and normals are drawn with an in-house Box–Muller so the sequence is the same
// for a seed on every standard library.
#include <cstdint>
#include <random>

namespace hongsim {

struct ImuParams {
  double rate_hz = 1000.0;
  double gyro_noise_density = 2.0e-4;     // rad/s/√Hz
  double accel_noise_density = 1.5e-3;    // m/s²/√Hz
  double gyro_bias_sigma = 1.75e-3;       // rad/s, turn-on
  double accel_bias_sigma = 0.02;         // m/s², turn-on
  double gyro_bias_walk = 3.9e-5;         // rad/s/√s
  double accel_bias_walk = 6.0e-3;        // m/s²/√s
  double gyro_offset_rad_s[3] = {0, 0, 0};  // constant, uncalibrated; 0 = off

  // Throws std::invalid_argument naming the first out-of-range parameter.
  void validate() const;
};

struct ImuSample {
  double t_s;
  double w_B_rad_s[3];   // measured angular velocity, body frame
  double a_B_m_s2[3];    // measured specific force, body frame
};

class Imu {
 public:
  // Validates params; draws the turn-on biases from seed.
  Imu(const ImuParams& params, std::uint64_t seed);

  // Reseeds and redraws the turn-on biases; the next sample starts a new sequence.
  void reset(std::uint64_t seed);

  // One measurement at time t_s from the true body rates and specific force. No allocation.
  ImuSample sample(const double gyro_true[3], const double accel_true[3], double t_s);

  const ImuParams& params() const { return params_; }
  const double* gyro_bias() const { return gyro_bias_; }    // rad/s, current
  const double* accel_bias() const { return accel_bias_; }  // m/s², current

 private:
  double normal();  // standard normal

  ImuParams params_;
  std::mt19937_64 rng_;
  double gyro_bias_[3] = {0, 0, 0};
  double accel_bias_[3] = {0, 0, 0};
  double t_last_s_ = 0.0;
  bool has_last_ = false;
};

}  // namespace hongsim
