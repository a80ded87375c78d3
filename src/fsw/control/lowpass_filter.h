#pragma once
// Low-pass filters for three-axis signals, designed for a fixed sample rate.
//   order 2: second-order Butterworth biquad, direct form II (PX4 math::LowPassFilter2p);
//   order 1: first-order exponential smoothing, alpha = dt / (dt + 1/(2 pi f_c)).
// A cutoff <= 0 (or, for the biquad, at or above Nyquist) disables the filter: output = input.
#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace hongsim::control {

class LowPassFilter3 {
 public:
  LowPassFilter3() = default;
  LowPassFilter3(double sample_rate_hz, double cutoff_hz, int order) { configure(sample_rate_hz, cutoff_hz, order); }

  void configure(double sample_rate_hz, double cutoff_hz, int order) {
    if (!(sample_rate_hz > 0.0))
      throw std::invalid_argument("LowPassFilter3: sample rate " + std::to_string(sample_rate_hz) + " Hz must be > 0");
    if (order != 1 && order != 2)
      throw std::invalid_argument("LowPassFilter3: order " + std::to_string(order) + " must be 1 or 2");
    order_ = order;
    enabled_ = cutoff_hz > 0.0 && (order == 1 || cutoff_hz < 0.5 * sample_rate_hz);
    if (!enabled_) return;
    if (order == 1) {
      const double dt = 1.0 / sample_rate_hz;
      alpha_ = dt / (dt + 1.0 / (2.0 * M_PI * cutoff_hz));
      return;
    }
    const double ohm = std::tan(M_PI * cutoff_hz / sample_rate_hz);
    const double k = 2.0 * std::cos(M_PI / 4.0) * ohm;
    const double c = 1.0 + k + ohm * ohm;
    b0_ = ohm * ohm / c;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (ohm * ohm - 1.0) / c;
    a2_ = (1.0 - k + ohm * ohm) / c;
  }

  // Sets the filter's state to the steady state of a constant input.
  void reset(const Eigen::Vector3d& value) {
    out_ = value;
    if (enabled_ && order_ == 2) d1_ = d2_ = value / (b0_ + b1_ + b2_);
  }

  const Eigen::Vector3d& apply(const Eigen::Vector3d& x) {
    if (!enabled_) {
      out_ = x;
    } else if (order_ == 1) {
      out_ += alpha_ * (x - out_);
    } else {
      const Eigen::Vector3d d0 = x - a1_ * d1_ - a2_ * d2_;
      out_ = b0_ * d0 + b1_ * d1_ + b2_ * d2_;
      d2_ = d1_;
      d1_ = d0;
    }
    return out_;
  }

  const Eigen::Vector3d& output() const { return out_; }
  bool enabled() const { return enabled_; }

 private:
  int order_ = 2;
  bool enabled_ = false;
  double alpha_ = 1.0;
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  Eigen::Vector3d d1_ = Eigen::Vector3d::Zero(), d2_ = Eigen::Vector3d::Zero(), out_ = Eigen::Vector3d::Zero();
};

}  // namespace hongsim::control
