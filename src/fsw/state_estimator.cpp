#include "fsw/state_estimator.h"

#include <cmath>

namespace hongsim {

StateEstimator::StateEstimator(const EstimatorParams& p, std::uint64_t seed) : params_(p), rng_(seed) {}

void StateEstimator::reset(std::uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  head_ = -1;
  count_ = 0;
  mocap_ticks_ = attitude_ticks_ = 0;
  state_ = VehicleState{};
  velocity_error_N_.setZero();
  if (params_.velocity_noise_tau_s > 0)  // coloured: start in the stationary distribution
    for (int i = 0; i < 3; ++i) velocity_error_N_[i] = noise(params_.velocity_noise_m_s);
}

double StateEstimator::noise(double sigma) { return sigma * normal_(rng_); }

void StateEstimator::record_truth(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                  const Eigen::Quaterniond& q) {
  // Keep a sample every 1 ms or so: enough for the 5 ms latency at any physics dt.
  if (count_ > 0 && t - history_[head_].t < 0.001 - 1e-9) return;
  head_ = (head_ + 1) % kHistory;
  history_[head_] = {t, p, v, q};
  count_ = std::min(count_ + 1, kHistory);
  if (count_ == 1) {  // first sample: start from the truth
    state_.p_N = p;
    state_.v_N = v;
    state_.q_NB = q;
  }
}

const StateEstimator::Sample& StateEstimator::delayed(double t) const {
  int i = head_;
  for (int k = 0; k + 1 < count_; ++k) {
    if (history_[i].t <= t + 1e-12) break;
    i = (i - 1 + kHistory) % kHistory;
  }
  return history_[i];
}

void StateEstimator::update(double t) {
  if (count_ == 0) return;
  // Velocity error: exact discretisation of the Gauss-Markov process at the mocap rate,
  // stationary standard deviation velocity_noise_m_s.
  const double a = params_.velocity_noise_tau_s > 0 ? std::exp(-1.0 / (params_.mocap_rate_hz * params_.velocity_noise_tau_s)) : 0.0;
  const double drive = params_.velocity_noise_m_s * std::sqrt(1 - a * a);
  while (t + 1e-12 >= mocap_ticks_ / params_.mocap_rate_hz) {
    ++mocap_ticks_;
    const Sample& s = delayed(t - params_.mocap_latency_s);
    for (int i = 0; i < 3; ++i) {
      state_.p_N[i] = s.p[i] + noise(params_.mocap_noise_m);
      velocity_error_N_[i] = a * velocity_error_N_[i] + noise(drive);
      state_.v_N[i] = s.v[i] + velocity_error_N_[i];
    }
  }
  while (t + 1e-12 >= attitude_ticks_ / params_.attitude_rate_hz) {
    ++attitude_ticks_;
    const Sample& s = history_[head_];
    const Eigen::Vector3d e(noise(params_.attitude_noise_rad), noise(params_.attitude_noise_rad),
                            noise(params_.attitude_noise_rad));
    state_.q_NB = (s.q * Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.norm() > 0 ? e.normalized() : Eigen::Vector3d::UnitX())))
                      .normalized();
  }
}

}  // namespace hongsim
