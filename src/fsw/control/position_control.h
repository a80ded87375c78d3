#pragma once
// Multicopter position controller after PX4's PositionControl (mc_pos_control): pure math,
// no I/O, state in the object. All vectors in NED (N), SI units. Per update(dt):
//   1. Position P:   v_sp = v_ff + K_p (p_sp - p)  (K_p = MPC_XY_P, MPC_XY_P, MPC_Z_P);
//      horizontal |v_sp| <= MPC_XY_VEL_MAX giving the position term priority over the
//      feed-forward (ControlMath::constrainXY), -MPC_Z_VEL_MAX_UP <= v_sp_z <= MPC_Z_VEL_MAX_DN.
//   2. Velocity PID: a_sp = a_ff + K_v (v_sp - v) + i - K_d a  (PX4: D on the measured
//      acceleration a; with HS_VEL_D_FF = 1, - K_d (a - a_ff) instead),
//      |a_sp_xy| <= MPC_ACC_HOR_MAX (hongsim; PX4 has it in the planner).
//   3. Acceleration -> thrust (PX4 _accelerationControl), normalised thrust T (NED vector):
//        z_B,d = limit_tilt(normalise(-a_x, -a_y, g), e_z, MPC_TILTMAX_AIR)
//        T_c   = (a_z T_h / g - T_h) / (e_z . z_B,d),   T_c <= -MPC_THR_MIN,   T = T_c z_B,d
//      (T_h = MPC_THR_HOVER), then vertical priority with horizontal margin MPC_THR_XY_MARG
//      and |T| <= MPC_THR_MAX.
//   4. Anti-windup: vertical integrator frozen while T saturates at MPC_THR_MIN/MAX in the
//      direction of the error; horizontal tracking anti-windup (Rundqwist) with gain
//      2/MPC_XY_VEL_P_ACC on the part of a_sp_xy the thrust could not produce; |i_z| <= g.
//   5. Attitude setpoint (PX4 bodyzToAttitude): z_B,d = -T/|T|, heading = yaw setpoint.
// Physical thrust. Thrust acts along -z_B; its magnitude in Newtons is
//        f = m g |T| / MPC_THR_HOVER   ( = m (g - a_z) / cos(tilt) before limits ),
// i.e. the specific force that produces the vertical acceleration a_z with the chosen tilt,
// scaled by the vehicle mass m; both f and |T| are output.
// NaN setpoint components are "not controlled" exactly as in PX4 (e.g. NaN position with a
// finite velocity = velocity control). Yaw: MPC_YAW_MODE 0 takes the setpoint's yaw (NaN:
// current yaw); 3 = yaw along the horizontal velocity, atan2(v_E, v_N) of the trajectory's
// velocity (HS_YAW_VEL_SRC 0; if it is NaN, of the controller's v_sp) or of the estimated
// velocity (HS_YAW_VEL_SRC 1) while its norm is above HS_YAW_VEL_MIN, else the last yaw
// setpoint is held. The trajectory's yawspeed stays the feed-forward either way.
// Allocation-free in update().
#include <Eigen/Dense>

#include <cmath>

#include "fsw/control/attitude_control.h"
#include "fsw/control/control_math.h"
#include "fsw/control/control_params.h"

namespace hongsim::control {

struct PositionState {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  // position [m]
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  // velocity [m/s]
  Eigen::Vector3d a_N = Eigen::Vector3d::Zero();  // acceleration estimate for D [m/s^2]
  double yaw = 0.0;                               // current ZYX yaw of R_NB [rad]
};

// A trajectory setpoint (PX4 trajectory_setpoint); NaN = component not set.
struct TrajectorySetpoint {
  Eigen::Vector3d p_N = Eigen::Vector3d::Constant(std::nan(""));  // [m]
  Eigen::Vector3d v_N = Eigen::Vector3d::Constant(std::nan(""));  // feed-forward [m/s]
  Eigen::Vector3d a_N = Eigen::Vector3d::Constant(std::nan(""));  // feed-forward [m/s^2]
  double yaw = std::nan("");       // [rad]
  double yawspeed = std::nan("");  // [rad/s], feed-forward about world down
};

class PositionControl {
 public:
  // mass_kg: vehicle mass for the Newton thrust; gravity [m/s^2] (default PX4's 9.80665).
  explicit PositionControl(const PositionControlParams& params, double mass_kg, double gravity = kOneG);

  void set_params(const PositionControlParams& params);  // validates, keeps state
  void set_vehicle(double mass_kg, double gravity = kOneG);

  void set_state(const PositionState& state) { state_ = state; }
  void set_setpoint(const TrajectorySetpoint& sp) { input_ = sp; }

  // Runs the cascade; false if the setpoint/state combination is invalid (PX4
  // _inputValid) or an output is not finite, in which case outputs are not to be used.
  bool update(double dt);
  void reset();  // integrator, yaw hold and outputs

  const Eigen::Vector3d& velocity_setpoint() const { return vel_sp_; }      // after limits
  const Eigen::Vector3d& acceleration_setpoint() const { return acc_sp_; }  // after limits
  const Eigen::Vector3d& thrust_setpoint() const { return thr_sp_; }        // normalised, NED
  const Eigen::Vector3d& velocity_integral() const { return vel_int_; }     // [m/s^2]
  double yaw_setpoint() const { return yaw_sp_; }
  double yawspeed_setpoint() const { return yawspeed_sp_; }
  double thrust_N() const { return scale_.newtons(thr_sp_.norm()); }
  const AttitudeSetpoint& attitude_setpoint() const { return att_sp_; }
  const ThrustScale& thrust_scale() const { return scale_; }

 private:
  bool input_valid() const;
  void position_control();
  void velocity_control(double dt);
  void acceleration_control();
  void yaw_control();

  PositionControlParams p_;
  Eigen::Vector3d gain_pos_p_, gain_vel_p_, gain_vel_i_, gain_vel_d_;
  double tilt_max_ = 0.0, thr_min_ = 0.0;
  ThrustScale scale_;

  PositionState state_;
  TrajectorySetpoint input_;
  Eigen::Vector3d pos_sp_ = Eigen::Vector3d::Zero(), vel_sp_ = Eigen::Vector3d::Zero(),
                  acc_sp_ = Eigen::Vector3d::Zero(), thr_sp_ = Eigen::Vector3d::Zero(),
                  vel_int_ = Eigen::Vector3d::Zero();
  double yaw_sp_ = 0.0, yawspeed_sp_ = 0.0, yaw_hold_ = 0.0;
  bool yaw_hold_valid_ = false;
  AttitudeSetpoint att_sp_;
};

}  // namespace hongsim::control
