#pragma once
// The "onboard computer" of the paper's Fig. 3: setpoints as a function of time, in NED.
// Position mode gets position plus velocity and acceleration feed-forward and a yaw; the
// attitude-mode take-off gets an attitude and a manual throttle ramp; the transition gets a
// pitch ramp with altitude hold; the cruise a straight level line at constant speed.
#include <Eigen/Dense>

#include <cmath>

#include "sim/scenario.h"

namespace hongsim {

struct TrajectorySetpoint {
  Eigen::Vector3d p_N{0, 0, 0}, v_N{0, 0, 0}, a_N{0, 0, 0};  // NED, m, m/s, m/s^2
  double yaw = 0;                 // rad (NED heading of body x)
  double yawspeed = 0;            // rad/s, yaw-rate feed-forward (about NED down)
  bool attitude_mode = false;     // true: use roll/pitch/yaw + manual_throttle, no position loop
  double roll = 0, pitch = 0;     // rad, attitude setpoints (attitude mode / transition)
  double manual_throttle = 0;     // 0..1 of hover-normalised collective (attitude mode)
  bool altitude_hold = false;     // transition: thrust from the altitude loop, attitude set
  // Position-mode take-off ramp (PX4 MPC_TKO_RAMP_T): collective thrust limit, normalised
  // like MPC_THR_MAX; NaN = no limit.
  double thrust_limit_norm = std::nan("");
};

class Trajectory {
 public:
  // `start_W`: the vehicle's start position (world), used by take-off ramps.
  Trajectory(const TrajectorySpec& spec, const std::string& control_mode, const Eigen::Vector3d& start_W,
             double start_yaw_rad);
  TrajectorySetpoint at(double t) const;

 private:
  TrajectorySetpoint figure8(double t) const;
  TrajectorySetpoint cruise(double t) const;
  TrajectorySpec spec_;
  bool attitude_mode_;
  Eigen::Vector3d start_N_;
  double start_yaw_;
};

}  // namespace hongsim
