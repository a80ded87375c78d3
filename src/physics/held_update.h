#pragma once
// Airframe effects evaluated at their own rate (`<effect>.update_hz`) with their wrench held
// between evaluations (wing_aero, body_aero). The countdown lives in mjData (userdata), so
// copies and resets of the data carry it.
#include <algorithm>
#include <cmath>

namespace hongsim {

// Physics steps per evaluation at `update_hz` (at least 1).
inline int steps_per_update(double update_hz, double timestep) {
  return std::max(1, static_cast<int>(std::lround(1.0 / (update_hz * timestep))));
}

// True if this step evaluates; advances the countdown (0 = evaluate now).
inline bool update_due(double& countdown, int interval) {
  const bool due = countdown == 0.0;
  countdown = due && interval > 1 ? interval - 1 : std::max(countdown - 1.0, 0.0);
  return due;
}

}  // namespace hongsim
