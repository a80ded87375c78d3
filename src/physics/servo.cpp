#include "physics/servo.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim {
namespace {

// Physics time is accumulated by repeated addition; a frame time computed as k/update_hz
// may sit a few ulps above the step time that should hit it.
constexpr double kTimeTolerance_s = 1e-9;

[[noreturn]] void reject(const char* name, double value, const char* range) {
  std::ostringstream msg;
  msg.precision(10);
  msg << "ServoParams: " << name << " = " << value << " is out of range; allowed " << range;
  throw std::invalid_argument(msg.str());
}

}  // namespace

void ServoParams::validate() const {
  if (!(update_hz > 0.0) || !std::isfinite(update_hz)) reject("update_hz", update_hz, "(0, inf)");
  if (!(rate_limit_rad_s > 0.0) || !std::isfinite(rate_limit_rad_s)) {
    reject("rate_limit_rad_s", rate_limit_rad_s, "(0, inf)");
  }
  if (!(deadband_rad >= 0.0) || !std::isfinite(deadband_rad)) reject("deadband_rad", deadband_rad, "[0, inf)");
  if (!std::isfinite(min_rad)) reject("min_rad", min_rad, "(-inf, max_rad)");
  if (!(max_rad > min_rad) || !std::isfinite(max_rad)) {
    std::ostringstream range;
    range << "(min_rad = " << min_rad << ", inf)";
    reject("max_rad", max_rad, range.str().c_str());
  }
}

ServoState servo_initial_state(const ServoParams& p, double position_rad) {
  const double q = std::clamp(position_rad, p.min_rad, p.max_rad);
  return ServoState{q, q, 0.0};
}

void servo_step(const ServoParams& p, ServoState& s, double cmd_rad, double t_s, double dt) {
  if (t_s + kTimeTolerance_s >= s.next_frame_time_s) {
    s.latched_cmd_rad = std::clamp(cmd_rad, p.min_rad, p.max_rad);
    // Next frame on the fixed grid k/update_hz (no drift, O(1) even after a long gap).
    const double k = std::floor((t_s + kTimeTolerance_s) * p.update_hz);
    s.next_frame_time_s = (k + 1.0) / p.update_hz;
  }
  // Dead zone on the error: the servo drives only the part of the error outside the
  // deadband, so it stops at the deadband edge (a play operator). Unlike "drive until
  // inside the band", where it stops depends neither on dt nor on the approach speed.
  const double error_rad = s.latched_cmd_rad - s.position_rad;
  const double excess_rad = std::abs(error_rad) - p.deadband_rad;
  if (excess_rad > 0.0) {
    const double move_rad = std::min(excess_rad, p.rate_limit_rad_s * dt);
    s.position_rad += error_rad > 0.0 ? move_rad : -move_rad;
  }
  s.position_rad = std::clamp(s.position_rad, p.min_rad, p.max_rad);
}

}  // namespace hongsim
