#pragma once
// Rotor angle for the 1 kHz mixer from the 910 Hz encoder: the last reading extrapolated to
// the mixer tick with the estimated speed, as the PX4 SEA mixer does. Like a PX4 PWM-capture
// driver, it timestamps each reading at the frame's rising edge, when the AS5600 sampled
// the angle, although the value is only known at the falling edge (up to ~1 ms later).
// Timestamping at the falling edge instead would make both the speed and the angle
// depend on the angle itself (the pulse width): a biased, jittering estimate.
// The speed is low-pass filtered against the 12-bit quantisation.
#include "sensors/encoder.h"

namespace hongsim {

class RotorAngleEstimator {
 public:
  // speed_filter: weight of a new speed sample (first-order low-pass per reading).
  explicit RotorAngleEstimator(double speed_filter = 0.2) : alpha_(speed_filter) {}
  void reset() { has_reading_ = false; has_speed_ = false; speed_rad_s_ = 0; }
  void on_reading(const EncoderReading& r);
  // Estimated angle (unwrapped-consistent, radians) at time t_s; 0 before any reading.
  double angle_at(double t_s) const;
  double speed_rad_s() const { return speed_rad_s_; }
  // The rotor was moved by delta_rad between readings (see Encoder::shift).
  void shift(double delta_rad) { last_angle_ += delta_rad; }
  bool ready() const { return has_speed_; }

 private:
  double alpha_;
  bool has_reading_ = false, has_speed_ = false;
  double last_angle_ = 0, last_t_ = 0, speed_rad_s_ = 0;
};

}  // namespace hongsim
