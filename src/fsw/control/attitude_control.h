#pragma once
// Quaternion attitude controller after PX4's AttitudeControl (mc_att_control, the classic
// form without the reference model): pure math, no I/O.
//   1. Reduced attitude: the shortest rotation taking the current body z axis to the
//      desired one, applied to the current attitude, gives the tilt-only setpoint qd_red.
//   2. The remaining rotation qd_red^-1 qd is a rotation about z (the yaw error); it is
//      scaled by MC_YAW_WEIGHT and recombined: qd' = qd_red * yaw(w * dyaw).
//   3. e = 2 sign(qe_w) vec(qe), qe = q^-1 qd' (body frame, ~ rotation vector for small
//      errors); w_sp = K e with K = (MC_ROLL_P, MC_PITCH_P, MC_YAW_P / MC_YAW_WEIGHT), the
//      yaw gain divided by the weight as PX4 does, so a pure yaw error still sees MC_YAW_P.
//   4. Feed-forward of a yaw-rate setpoint about world z: w_sp += (R_NB^T e_z) yawspeed.
//   5. Per-axis limits MC_ROLLRATE_MAX, MC_PITCHRATE_MAX, MC_YAWRATE_MAX.
// With a weight < 1 the tilt error converges first and yaw follows ("tilt first").
// Frames: q_NB (body B -> NED N), rates in B (rad/s). Allocation-free.
#include <Eigen/Dense>

#include "fsw/control/control_math.h"
#include "fsw/control/control_params.h"

namespace hongsim::control {

// What the position controller (or an attitude-mode pilot) hands to the attitude loop.
struct AttitudeSetpoint {
  Eigen::Quaterniond q_NB_d = Eigen::Quaterniond::Identity();  // desired attitude
  double thrust_N = 0.0;        // desired collective thrust along -z_B [N]
  double thrust_norm = 0.0;     // the same, normalised (fraction of maximum thrust)
  double yawspeed_ff = 0.0;     // yaw-rate feed-forward about world down [rad/s]
};

// Attitude-mode entry (e.g. the paper's attitude-mode take-off with a manual throttle
// ramp): attitude from ZYX Euler angles of R_NB and a normalised throttle converted with
// the vehicle's thrust scale.
AttitudeSetpoint attitude_mode_setpoint(double roll, double pitch, double yaw, double thrust_norm,
                                        const ThrustScale& scale, double yawspeed_ff = 0.0);

class AttitudeControl {
 public:
  explicit AttitudeControl(const AttitudeControlParams& params = {});
  void set_params(const AttitudeControlParams& params);  // validates

  void set_attitude_setpoint(const AttitudeSetpoint& sp);
  // Attitude-only entry: desired attitude and thrust given directly (thrust_norm set NaN).
  void set_attitude_setpoint(const Eigen::Quaterniond& q_NB_d, double thrust_N, double yawspeed_ff = 0.0);

  // Body-rate setpoint w_sp_B [rad/s] for the current attitude q_NB.
  Eigen::Vector3d update(const Eigen::Quaterniond& q_NB) const;

  const AttitudeSetpoint& setpoint() const { return sp_; }
  double thrust_N() const { return sp_.thrust_N; }  // passed through to the mixer
  void reset();  // setpoint back to level, zero thrust

  const Eigen::Vector3d& gain() const { return gain_; }          // after the yaw-weight division
  const Eigen::Vector3d& rate_limit() const { return rate_limit_; }  // [rad/s]
  double yaw_weight() const { return yaw_w_; }

 private:
  Eigen::Vector3d gain_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_limit_ = Eigen::Vector3d::Zero();
  double yaw_w_ = 0.0;
  AttitudeSetpoint sp_;
};

}  // namespace hongsim::control
