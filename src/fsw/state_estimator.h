#pragma once
// Vehicle state as the flight software sees it. The paper flew with Vicon motion capture
// and PX4's EKF2; we stand in for both with the truth seen through realistic imperfections
// (documented choice, allowed by the issue):
//   position  : motion capture at 100 Hz, 5 ms latency, 0.5 mm white noise (Vicon class)
//   velocity  : EKF-grade, truth delayed 5 ms + 2 cm/s white noise, updated with the mocap.
//               Optionally coloured (first-order Gauss-Markov, velocity_noise_tau_s; scenario
//               key estimator.velocity_noise_tau_s): EKF2's output velocity is the IMU
//               integrated forward and pulled to the filter's states by a complementary filter
//               of time constant EKF2_TAU_VEL (0.25 s), so its error is slow rather than white;
//               how large that slow error is with Vicon is not known here (docs/flight.md).
//   attitude  : EKF-grade, truth + 0.1 deg noise per axis, updated at 250 Hz
//   body rates: the IMU gyro at 1 kHz minus the bias estimate at reset (the EKF has converged
//               on the turn-on bias; the bias random walk since then remains)
// Deterministic for a seed.
#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <random>

namespace hongsim {

struct VehicleState {
  Eigen::Vector3d p_N{0, 0, 0}, v_N{0, 0, 0};
  Eigen::Quaterniond q_NB{1, 0, 0, 0};
  Eigen::Vector3d w_B{0, 0, 0};
};

struct EstimatorParams {
  double mocap_rate_hz = 100, mocap_latency_s = 0.005, mocap_noise_m = 0.0005;
  // velocity_noise_tau_s: 0 = white (default); > 0 = Gauss-Markov of that time constant.
  double velocity_noise_m_s = 0.02, velocity_noise_tau_s = 0;
  double attitude_rate_hz = 250, attitude_noise_rad = 0.1 * M_PI / 180;
};

class StateEstimator {
 public:
  StateEstimator(const EstimatorParams& p, std::uint64_t seed);
  void reset(std::uint64_t seed);
  // Every physics step: the true state (NED) at time t; the estimator keeps a short history.
  void record_truth(double t, const Eigen::Vector3d& p_N, const Eigen::Vector3d& v_N, const Eigen::Quaterniond& q_NB);
  // Gyro sample (bias-compensated by the caller's calibration).
  void on_gyro(const Eigen::Vector3d& w_B) { state_.w_B = w_B; }
  // Runs the 100 Hz mocap and 250 Hz attitude updates that are due at t.
  void update(double t);
  const VehicleState& state() const { return state_; }
  const EstimatorParams& params() const { return params_; }

 private:
  struct Sample { double t; Eigen::Vector3d p, v; Eigen::Quaterniond q; };
  const Sample& delayed(double t) const;
  double noise(double sigma);

  EstimatorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  static constexpr int kHistory = 64;  // >= latency / physics dt
  std::array<Sample, kHistory> history_{};
  int head_ = -1, count_ = 0;
  long mocap_ticks_ = 0, attitude_ticks_ = 0;
  Eigen::Vector3d velocity_error_N_{0, 0, 0};
  VehicleState state_;
};

}  // namespace hongsim
