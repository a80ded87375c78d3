#include "sensors/encoder.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hongsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// AS5600 PWM frame (datasheet): 128 clocks header, 4095 data, 128 tail.
constexpr double kPwmHeaderClocks = 128.0;
constexpr double kPwmDataClocks = 4095.0;
constexpr double kPwmFrameClocks = 4351.0;
// Physics time is accumulated by repeated addition; tolerate a few ulps when comparing
// it with exact frame times.
constexpr double kTimeTolerance_s = 1e-9;

double wrap_two_pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

double wrap_pi(double a) { return wrap_two_pi(a + kPi) - kPi; }

}  // namespace

void EncoderParams::validate() const {
  std::ostringstream msg;
  msg.precision(10);
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    msg << "EncoderParams: rate_hz = " << rate_hz << " is out of range; allowed (0, inf)";
  } else if (bits < 1 || bits > 24) {
    msg << "EncoderParams: bits = " << bits << " is out of range; allowed [1, 24]";
  } else if (!std::isfinite(offset_residual_rad) || std::abs(offset_residual_rad) > kPi) {
    msg << "EncoderParams: offset_residual_rad = " << offset_residual_rad
        << " is out of range; allowed [-pi, pi]";
  } else if (!std::isfinite(filter_delay_s) || filter_delay_s < 0.0) {
    msg << "EncoderParams: filter_delay_s = " << filter_delay_s << " is out of range; allowed [0, inf)";
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

Encoder::Encoder(const EncoderParams& params)
    : params_(params), counts_per_rev_(std::ldexp(1.0, params.bits)) {
  params_.validate();
  reset();
}

void Encoder::reset() {
  next_frame_ = 0;
  has_prev_ = false;
  prev_angle_rad_ = 0.0;
  prev_t_s_ = 0.0;
  pending_ = false;
  pending_reading_ = EncoderReading{};
  hist_newest_ = -1;
  hist_count_ = 0;
}

void Encoder::remember(double angle_rad, double t_s) {
  hist_newest_ = (hist_newest_ + 1) % kHistory;
  hist_t_[hist_newest_] = t_s;
  hist_angle_[hist_newest_] = angle_rad;
  if (hist_count_ < kHistory) ++hist_count_;
}

double Encoder::angle_at(double t_s) const {
  int newer = hist_newest_;
  for (int n = 1; n < hist_count_; ++n) {
    const int older = (hist_newest_ - n + kHistory) % kHistory;
    if (hist_t_[older] <= t_s) {
      const double span = hist_t_[newer] - hist_t_[older];
      if (!(span > 0.0)) return hist_angle_[newer];
      const double w = (t_s - hist_t_[older]) / span;
      return hist_angle_[older] + w * wrap_pi(hist_angle_[newer] - hist_angle_[older]);
    }
    newer = older;
  }
  if (hist_count_ < kHistory) return hist_angle_[newer];  // before the first step: at rest there
  throw std::runtime_error("Encoder: filter_delay_s = " + std::to_string(params_.filter_delay_s) +
                           " s spans more than " + std::to_string(kHistory) + " physics steps");
}

std::uint32_t Encoder::quantise(double angle_rad) const {
  const double a = wrap_two_pi(wrap_two_pi(angle_rad) + params_.offset_residual_rad);
  const double c = std::floor(a / kTwoPi * counts_per_rev_);
  // fmod can return a value a hair below 2π that rounds up to a full revolution.
  return c >= counts_per_rev_ ? 0u : static_cast<std::uint32_t>(c);
}

double Encoder::latency_s(std::uint32_t count) const {
  if (!params_.pwm_latency) return 0.0;
  const double data_clocks = kPwmDataClocks * count / (counts_per_rev_ - 1.0);
  return (kPwmHeaderClocks + data_clocks) / kPwmFrameClocks / params_.rate_hz;
}

bool Encoder::update(double true_angle_rad, double t_s, EncoderReading& out) {
  bool ready = false;
  const bool delayed = params_.filter_delay_s > 0.0;
  if (delayed) remember(true_angle_rad, t_s);
  // A reading sampled on an earlier step reaches the flight controller.
  if (pending_ && t_s + kTimeTolerance_s >= pending_reading_.t_available_s) {
    out = pending_reading_;
    pending_ = false;
    ready = true;
  }

  const double t_frame_s = static_cast<double>(next_frame_) / params_.rate_hz;
  if (t_s + kTimeTolerance_s >= t_frame_s) {
    // Latest frame at or before t_s (skips frames only if a step is longer than a frame).
    std::int64_t k = static_cast<std::int64_t>(std::floor((t_s + kTimeTolerance_s) * params_.rate_hz));
    if (k < next_frame_) k = next_frame_;
    const double t_k_s = static_cast<double>(k) / params_.rate_hz;

    double angle_rad = true_angle_rad;
    if (delayed) {
      angle_rad = angle_at(t_k_s - params_.filter_delay_s);
    } else if (has_prev_ && t_s > prev_t_s_ && t_k_s > prev_t_s_ && t_k_s < t_s) {
      const double w = (t_k_s - prev_t_s_) / (t_s - prev_t_s_);
      angle_rad = prev_angle_rad_ + w * wrap_pi(true_angle_rad - prev_angle_rad_);
    }

    EncoderReading r;
    r.count = quantise(angle_rad);
    r.angle_rad = r.count * (kTwoPi / counts_per_rev_);
    r.t_sample_s = t_k_s;
    r.t_available_s = t_k_s + latency_s(r.count);
    next_frame_ = k + 1;

    if (t_s + kTimeTolerance_s >= r.t_available_s) {
      out = r;  // no latency (or a step longer than it): newest reading wins
      ready = true;
    } else {
      pending_reading_ = r;
      pending_angle_rad_ = angle_rad;
      pending_ = true;
    }
  }

  has_prev_ = true;
  prev_angle_rad_ = true_angle_rad;
  prev_t_s_ = t_s;
  return ready;
}

void Encoder::shift(double delta_rad) {
  prev_angle_rad_ += delta_rad;
  for (int n = 0; n < hist_count_; ++n) hist_angle_[n] += delta_rad;
  if (pending_) {
    pending_angle_rad_ += delta_rad;
    pending_reading_.count = quantise(pending_angle_rad_);
    pending_reading_.angle_rad = pending_reading_.count * (kTwoPi / counts_per_rev_);
    pending_reading_.t_available_s = pending_reading_.t_sample_s + latency_s(pending_reading_.count);
  }
}

}  // namespace hongsim
