#pragma once
// Body-rate controller after PX4's RateControl (src/lib/rate_control): pure math, state in
// the object, no I/O. Per axis (0 roll x, 1 pitch y, 2 yaw z of the body frame B):
//   e       = w_sp_B - w_B                                   [rad/s]
//   alpha_d = K P e + i - K D wdot_f + FF w_sp               [rad/s^2]
//   i      += K I f_i(e) e dt,  |i| <= INT_LIM,  f_i = max(0, 1 - (e / 400 deg/s)^2) (PX4)
// wdot_f is the measured angular acceleration, the backward difference of the measured rate
// low-pass filtered at MC_DTERM_CUTOFF (D on measurement: no derivative kick on setpoint
// steps). The integrator is frozen while landed and, per axis and direction, while the
// mixer reports saturation (PX4 control_allocator_status): with the positive side saturated
// it may only decrease, with the negative side saturated only increase.
// The physical torque demand is the Euler equation evaluated with the demanded acceleration,
//   tau_d_B = I_B alpha_d + w_B x (I_B w_B)                  [N m]
// so that on a rigid body the gains set the closed loop independently of the inertia:
// with P, D alone the rate loop is first order with time constant (1 + D)/P.
// Allocation-free in update().
#include <Eigen/Dense>

#include <array>

#include "fsw/control/control_params.h"
#include "fsw/control/lowpass_filter.h"

namespace hongsim::control {

struct RateControlOutput {
  Eigen::Vector3d alpha_d_B;  // demanded angular acceleration [rad/s^2]
  Eigen::Vector3d tau_d_B;    // demanded torque about the centre of mass [N m]
};

class RateControl {
 public:
  // loop_rate_hz: the rate update() is called at; designs the D-term filter.
  RateControl(const RateControlParams& params, double loop_rate_hz, const Eigen::Matrix3d& I_B);

  // Validates and applies the parameters (keeps integrator and filter state).
  void set_params(const RateControlParams& params, double loop_rate_hz);
  void set_inertia(const Eigen::Matrix3d& I_B);  // symmetric positive definite [kg m^2]
  // Saturation of the mixer's output per body axis: positive[i] = cannot produce more
  // torque about +i, negative[i] = about -i. Holds until changed.
  void set_saturation_status(const bool positive[3], const bool negative[3]);
  void set_saturation_status(const std::array<bool, 3>& positive, const std::array<bool, 3>& negative);

  // One step: measured rate w_B and setpoint w_sp_B [rad/s], dt [s] since the last call.
  RateControlOutput update(const Eigen::Vector3d& w_B, const Eigen::Vector3d& w_sp_B, double dt, bool landed = false);
  // The same with an externally supplied (already filtered) angular acceleration for D.
  RateControlOutput update(const Eigen::Vector3d& w_B, const Eigen::Vector3d& w_sp_B, const Eigen::Vector3d& wdot_B,
                           double dt, bool landed = false);

  void reset();           // integrator, filter, derivative memory and saturation flags
  void reset_integral();  // integrator only

  const Eigen::Vector3d& integral() const { return integral_; }            // [rad/s^2]
  const Eigen::Vector3d& angular_accel_filtered() const { return wdot_f_; }  // [rad/s^2]
  const Eigen::Vector3d& gain_p() const { return kp_; }
  const Eigen::Vector3d& gain_i() const { return ki_; }
  const Eigen::Vector3d& gain_d() const { return kd_; }

 private:
  void update_integral(Eigen::Vector3d e, double dt);

  Eigen::Vector3d kp_, ki_, kd_, kff_, int_lim_;
  Eigen::Matrix3d I_B_;
  LowPassFilter3 dterm_filter_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d wdot_f_ = Eigen::Vector3d::Zero();
  bool has_prev_ = false;
  std::array<bool, 3> sat_pos_{{false, false, false}}, sat_neg_{{false, false, false}};
};

}  // namespace hongsim::control
