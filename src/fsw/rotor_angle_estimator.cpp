#include "fsw/rotor_angle_estimator.h"

#include <cmath>

namespace hongsim {

void RotorAngleEstimator::on_reading(const EncoderReading& r) {
  if (has_reading_ && r.t_sample_s > last_t_) {
    // The rotor turns less than half a revolution between readings (< 455 rev/s).
    double delta = std::remainder(r.angle_rad - last_angle_, 2 * M_PI);
    const double raw = delta / (r.t_sample_s - last_t_);
    speed_rad_s_ = has_speed_ ? speed_rad_s_ + alpha_ * (raw - speed_rad_s_) : raw;
    has_speed_ = true;
  }
  last_angle_ = r.angle_rad;
  last_t_ = r.t_sample_s;
  has_reading_ = true;
}

double RotorAngleEstimator::angle_at(double t_s) const {
  if (!has_reading_) return 0.0;
  return last_angle_ + speed_rad_s_ * (t_s - last_t_);
}

}  // namespace hongsim
