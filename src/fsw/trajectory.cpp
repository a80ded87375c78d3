#include "fsw/trajectory.h"

#include <algorithm>
#include <cmath>

#include "fsw/frames.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// d smoothstep / dx (0 outside (0, 1)).
double smoothstep_slope(double x) { return x > 0 && x < 1 ? 6 * x * (1 - x) : 0.0; }

Eigen::Vector3d to_ned(const std::array<double, 3>& p_W) {
  return frames::ned_from_world({p_W[0], p_W[1], p_W[2]});
}

}  // namespace

Trajectory::Trajectory(const TrajectorySpec& spec, const std::string& control_mode,
                       const Eigen::Vector3d& start_W, double start_yaw_rad)
    : spec_(spec), attitude_mode_(control_mode == "attitude"),
      start_N_(frames::ned_from_world(start_W)), start_yaw_(start_yaw_rad) {}

TrajectorySetpoint Trajectory::figure8(double t) const {
  // Lemniscate of Gerono: x = L/2 sin(phi), y = W sin(phi) cos(phi), world frame. The phase
  // rate ramps (smoothstep) over 2/3 of the first cycle and back over the last, so the first
  // and last cycles take ramp_period when the middle ones take period (paper: 7.5 s / 5 s).
  const double w_max = 2 * M_PI / spec_.period;
  const double ramp = 2 * (spec_.ramp_period - spec_.period);  // ramp time
  const double total = 2 * spec_.ramp_period + (spec_.cycles - 2) * spec_.period;
  const double tau = std::clamp(t - spec_.start_s, 0.0, total);
  // Phase rate profile w(tau) and its integral, piecewise.
  auto rate = [&](double x) {
    if (x < ramp) return w_max * smoothstep(x / ramp);
    if (x > total - ramp) return w_max * smoothstep((total - x) / ramp);
    return w_max;
  };
  auto integral_ramp = [&](double x) {  // integral of smoothstep(s/ramp) ds from 0 to x
    const double u = std::clamp(x / ramp, 0.0, 1.0);
    return ramp * (u * u * u - 0.5 * u * u * u * u);
  };
  double phi;
  if (tau < ramp) {
    phi = w_max * integral_ramp(tau);
  } else if (tau <= total - ramp) {
    phi = w_max * (0.5 * ramp + (tau - ramp));
  } else {
    phi = w_max * (0.5 * ramp + (total - 2 * ramp) + 0.5 * ramp - integral_ramp(total - tau));
  }
  const double dphi = rate(tau);
  double ddphi = 0;
  const double h = 1e-4;
  if (tau > 0 && tau < total) ddphi = (rate(std::min(tau + h, total)) - rate(std::max(tau - h, 0.0))) / (2 * h);
  const double a = spec_.length / 2, b = spec_.width;
  const double s = std::sin(phi), c = std::cos(phi), s2 = std::sin(2 * phi), c2 = std::cos(2 * phi);
  const Eigen::Vector3d p_W(spec_.center_W[0] + a * s, spec_.center_W[1] + 0.5 * b * s2, spec_.center_W[2]);
  const Eigen::Vector3d v_W(a * c * dphi, b * c2 * dphi, 0);
  const Eigen::Vector3d a_W(-a * s * dphi * dphi + a * c * ddphi, -2 * b * s2 * dphi * dphi + b * c2 * ddphi, 0);
  TrajectorySetpoint sp;
  sp.p_N = frames::ned_from_world(p_W);
  sp.v_N = frames::ned_from_world(v_W);
  sp.a_N = frames::ned_from_world(a_W);
  sp.yaw = start_yaw_;
  return sp;
}

TrajectorySetpoint Trajectory::cruise(double t) const {
  // Speed V smoothstep(u), u = (t - start) / T: distance V T (u^3 - u^4 / 2) while
  // accelerating, then V per second; along the start heading, at the start height.
  const double V = spec_.speed, T = spec_.accel_s;
  const double u = std::clamp((t - spec_.start_s) / T, 0.0, 1.0);
  const double distance = V * T * (u * u * u - 0.5 * u * u * u * u) + V * std::max(0.0, t - spec_.start_s - T);
  const double speed = V * smoothstep(u);
  const double accel = V * smoothstep_slope(u) / T;
  const Eigen::Vector3d dir_N(std::cos(start_yaw_), std::sin(start_yaw_), 0);
  TrajectorySetpoint sp;
  sp.yaw = start_yaw_;
  sp.p_N = start_N_ + distance * dir_N;
  sp.v_N = speed * dir_N;
  sp.a_N = accel * dir_N;
  return sp;
}

TrajectorySetpoint Trajectory::at(double t) const {
  TrajectorySetpoint sp;
  sp.yaw = start_yaw_;
  sp.p_N = start_N_;
  if (spec_.type == "hold" || spec_.type == "steps") {
    for (const Waypoint& w : spec_.waypoints)
      if (t >= w.t || &w == &spec_.waypoints.front()) {
        sp.p_N = to_ned(w.position_W);
        sp.yaw = w.yaw_deg * kDeg;
      }
  } else if (spec_.type == "figure8") {
    sp = figure8(t);
    if (!spec_.waypoints.empty()) sp.yaw = spec_.waypoints.front().yaw_deg * kDeg;
  } else if (spec_.type == "takeoff") {
    if (attitude_mode_) {
      sp.attitude_mode = true;
      sp.manual_throttle = spec_.throttle_end * smoothstep(t / spec_.ramp_s);
    } else {
      // Gradual take-off: the height setpoint rises smoothly over climb_time.
      const double u = smoothstep(t / spec_.climb_s);
      const double du = smoothstep_slope(t / spec_.climb_s) / spec_.climb_s;
      sp.p_N = start_N_ + Eigen::Vector3d(0, 0, -spec_.height * u);
      sp.v_N = Eigen::Vector3d(0, 0, -spec_.height * du);
      sp.thrust_limit_norm = smoothstep(t / spec_.ramp_s);
    }
  } else if (spec_.type == "transition") {
    sp.p_N = spec_.waypoints.empty() ? start_N_ : to_ned(spec_.waypoints.front().position_W);
    if (t >= spec_.start_s) {
      sp.attitude_mode = true;
      sp.altitude_hold = true;
      const double target = spec_.pitch_deg * kDeg;
      const double ramp = std::fabs(target) / (spec_.pitch_rate_deg_s * kDeg);
      sp.pitch = target * std::clamp((t - spec_.start_s) / ramp, 0.0, 1.0);
    }
  } else if (spec_.type == "cruise") {
    sp = cruise(t);
  }
  if (spec_.yaw_along_velocity && sp.v_N.head<2>().norm() > 0.2) {
    // Heading of the horizontal velocity and its rate (PX4 trajectory_setpoint.yawspeed),
    // d/dt atan2(v_y, v_x) = (v_x a_y - v_y a_x) / |v|^2: without the feed-forward the yaw
    // loop trails a setpoint that turns at up to ~3 rad/s in the figure of eight.
    const double vx = sp.v_N.x(), vy = sp.v_N.y();
    sp.yaw = std::atan2(vy, vx);
    sp.yawspeed = (vx * sp.a_N.y() - vy * sp.a_N.x()) / (vx * vx + vy * vy);
  }
  return sp;
}

}  // namespace hongsim
