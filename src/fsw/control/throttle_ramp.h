#pragma once
// Manual-throttle ramp for attitude-mode take-offs (the paper's attitude-mode experiment):
// normalised collective thrust rising linearly from `from` to `to` over
// [t_start_s, t_start_s + duration_s], constant before and after. Feed it to
// attitude_mode_setpoint() with the vehicle's ThrustScale.
#include <algorithm>

namespace hongsim::control {

struct ThrottleRamp {
  double t_start_s = 0.0;
  double duration_s = 1.0;
  double from = 0.0;
  double to = 0.0;

  double at(double t_s) const {
    if (duration_s <= 0.0) return t_s >= t_start_s ? to : from;
    const double s = std::clamp((t_s - t_start_s) / duration_s, 0.0, 1.0);
    return from + s * (to - from);
  }
};

}  // namespace hongsim::control
