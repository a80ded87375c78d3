#include "fsw/control/position_control.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hongsim::control {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = M_PI / 180.0;

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("PositionControl: " + what); }
}  // namespace

PositionControl::PositionControl(const PositionControlParams& params, double mass_kg, double gravity) {
  set_params(params);
  set_vehicle(mass_kg, gravity);
}

void PositionControl::set_params(const PositionControlParams& p) {
  const double gains[] = {p.MPC_XY_P,         p.MPC_Z_P,         p.MPC_XY_VEL_P_ACC, p.MPC_XY_VEL_I_ACC,
                          p.MPC_XY_VEL_D_ACC, p.MPC_Z_VEL_P_ACC, p.MPC_Z_VEL_I_ACC,  p.MPC_Z_VEL_D_ACC,
                          p.MPC_XY_VEL_MAX,   p.MPC_Z_VEL_MAX_UP, p.MPC_Z_VEL_MAX_DN, p.HS_YAW_VEL_MIN};
  for (double g : gains)
    if (!(std::isfinite(g) && g >= 0.0)) reject("negative or non-finite gain/limit " + std::to_string(g));
  if (!(p.MPC_XY_VEL_P_ACC > 0.0))
    reject("MPC_XY_VEL_P_ACC must be > 0 (the horizontal anti-windup gain is 2/MPC_XY_VEL_P_ACC)");
  if (!(p.MPC_TILTMAX_AIR > 0.0 && p.MPC_TILTMAX_AIR < 90.0))
    reject("MPC_TILTMAX_AIR = " + std::to_string(p.MPC_TILTMAX_AIR) + " deg is outside (0, 90)");
  if (!(p.MPC_THR_MIN >= 0.0 && p.MPC_THR_MIN < p.MPC_THR_MAX && p.MPC_THR_MAX <= 1.0))
    reject("need 0 <= MPC_THR_MIN < MPC_THR_MAX <= 1, got " + std::to_string(p.MPC_THR_MIN) + ", " +
           std::to_string(p.MPC_THR_MAX));
  if (!(p.MPC_THR_HOVER >= p.MPC_THR_MIN && p.MPC_THR_HOVER <= p.MPC_THR_MAX && p.MPC_THR_HOVER > 0.0))
    reject("MPC_THR_HOVER = " + std::to_string(p.MPC_THR_HOVER) + " must lie in [MPC_THR_MIN, MPC_THR_MAX]");
  if (!(p.MPC_THR_XY_MARG >= 0.0 && p.MPC_THR_XY_MARG <= 1.0))
    reject("MPC_THR_XY_MARG = " + std::to_string(p.MPC_THR_XY_MARG) + " is outside [0, 1]");
  if (p.HS_VEL_D_FF != 0 && p.HS_VEL_D_FF != 1)
    reject("HS_VEL_D_FF = " + std::to_string(p.HS_VEL_D_FF) + " must be 0 or 1");
  if (p.HS_YAW_VEL_SRC != 0 && p.HS_YAW_VEL_SRC != 1)
    reject("HS_YAW_VEL_SRC = " + std::to_string(p.HS_YAW_VEL_SRC) + " must be 0 or 1");
  if (p.MPC_YAW_MODE != 0 && p.MPC_YAW_MODE != 3)
    reject("MPC_YAW_MODE = " + std::to_string(p.MPC_YAW_MODE) + ": only 0 and 3 are supported");
  p_ = p;
  gain_pos_p_ = Vector3d(p.MPC_XY_P, p.MPC_XY_P, p.MPC_Z_P);
  gain_vel_p_ = Vector3d(p.MPC_XY_VEL_P_ACC, p.MPC_XY_VEL_P_ACC, p.MPC_Z_VEL_P_ACC);
  gain_vel_i_ = Vector3d(p.MPC_XY_VEL_I_ACC, p.MPC_XY_VEL_I_ACC, p.MPC_Z_VEL_I_ACC);
  gain_vel_d_ = Vector3d(p.MPC_XY_VEL_D_ACC, p.MPC_XY_VEL_D_ACC, p.MPC_Z_VEL_D_ACC);
  tilt_max_ = p.MPC_TILTMAX_AIR * kDeg;
  thr_min_ = std::max(p.MPC_THR_MIN, 1e-3);  // always enough thrust to infer an attitude
  scale_.thr_hover = p.MPC_THR_HOVER;
}

void PositionControl::set_vehicle(double mass_kg, double gravity) {
  if (!(std::isfinite(mass_kg) && mass_kg > 0.0)) reject("mass " + std::to_string(mass_kg) + " kg must be > 0");
  if (!(std::isfinite(gravity) && gravity > 0.0)) reject("gravity " + std::to_string(gravity) + " m/s^2 must be > 0");
  scale_.mass_kg = mass_kg;
  scale_.gravity = gravity;
}

void PositionControl::reset() {
  vel_sp_.setZero();
  acc_sp_.setZero();
  thr_sp_.setZero();
  vel_int_.setZero();
  yaw_sp_ = 0.0;
  yawspeed_sp_ = 0.0;
  yaw_hold_valid_ = false;
  att_sp_ = AttitudeSetpoint{};
}

bool PositionControl::input_valid() const {
  bool valid = true;
  for (int i = 0; i < 3; ++i)  // every axis needs some setpoint
    valid = valid && (std::isfinite(pos_sp_(i)) || std::isfinite(vel_sp_(i)) || std::isfinite(acc_sp_(i)));
  // x and y setpoints come in pairs
  valid = valid && (std::isfinite(pos_sp_(0)) == std::isfinite(pos_sp_(1)));
  valid = valid && (std::isfinite(vel_sp_(0)) == std::isfinite(vel_sp_(1)));
  valid = valid && (std::isfinite(acc_sp_(0)) == std::isfinite(acc_sp_(1)));
  // every controlled state needs a valid estimate
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(pos_sp_(i))) valid = valid && std::isfinite(state_.p_N(i));
    if (std::isfinite(vel_sp_(i))) valid = valid && std::isfinite(state_.v_N(i)) && std::isfinite(state_.a_N(i));
  }
  return valid;
}

bool PositionControl::update(double dt) {
  pos_sp_ = input_.p_N;
  vel_sp_ = input_.v_N;
  acc_sp_ = input_.a_N;
  yaw_sp_ = input_.yaw;
  yawspeed_sp_ = input_.yawspeed;
  bool valid = input_valid();
  if (valid) {
    position_control();
    velocity_control(dt);
    yawspeed_sp_ = std::isfinite(yawspeed_sp_) ? yawspeed_sp_ : 0.0;
    yaw_control();
  }
  valid = valid && acc_sp_.allFinite() && thr_sp_.allFinite();
  if (valid) {
    att_sp_.q_NB_d = bodyz_to_attitude(-thr_sp_, yaw_sp_);
    att_sp_.thrust_norm = thr_sp_.norm();
    att_sp_.thrust_N = scale_.newtons(att_sp_.thrust_norm);
    att_sp_.yawspeed_ff = yawspeed_sp_;
  }
  return valid;
}

void PositionControl::position_control() {
  Vector3d vel_sp_position = (pos_sp_ - state_.p_N).cwiseProduct(gain_pos_p_);
  add_if_not_nan(vel_sp_, vel_sp_position);  // NaN position or feed-forward: no influence
  set_zero_if_nan(vel_sp_position);
  // Horizontal limit: the position term has priority over the feed-forward.
  vel_sp_.head<2>() = constrain_xy(vel_sp_position.head<2>(), (vel_sp_ - vel_sp_position).head<2>(), p_.MPC_XY_VEL_MAX);
  vel_sp_(2) = std::clamp(vel_sp_(2), -p_.MPC_Z_VEL_MAX_UP, p_.MPC_Z_VEL_MAX_DN);
}

void PositionControl::velocity_control(double dt) {
  const double g = scale_.gravity;
  Vector3d vel_error = vel_sp_ - state_.v_N;
  Vector3d acc_d = state_.a_N;  // PX4: D on the measured acceleration
  if (p_.HS_VEL_D_FF == 1)
    for (int i = 0; i < 3; ++i)
      if (std::isfinite(acc_sp_(i))) acc_d(i) -= acc_sp_(i);  // acc_sp_ holds the feed-forward here
  const Vector3d acc_sp_velocity = vel_error.cwiseProduct(gain_vel_p_) + vel_int_ - acc_d.cwiseProduct(gain_vel_d_);
  add_if_not_nan(acc_sp_, acc_sp_velocity);
  const Vector2d acc_sp_xy_desired = acc_sp_.head<2>();  // before any limit, for the anti-windup
  if (p_.MPC_ACC_HOR_MAX > 0.0) {
    const double n = acc_sp_.head<2>().norm();
    if (n > p_.MPC_ACC_HOR_MAX) acc_sp_.head<2>() *= p_.MPC_ACC_HOR_MAX / n;
  }

  acceleration_control();

  // Vertical anti-windup: no integration further into the thrust limits (NED: up is -z).
  if ((thr_sp_(2) >= -thr_min_ && vel_error(2) >= 0.0) || (thr_sp_(2) <= -p_.MPC_THR_MAX && vel_error(2) <= 0.0))
    vel_error(2) = 0.0;

  // Vertical priority, keeping a horizontal margin.
  const Vector2d thr_xy = thr_sp_.head<2>();
  const double thr_xy_norm = thr_xy.norm();
  const double thr_max_sq = p_.MPC_THR_MAX * p_.MPC_THR_MAX;
  const double allocated_xy = std::min(thr_xy_norm, p_.MPC_THR_XY_MARG);
  const double thr_z_max_sq = thr_max_sq - allocated_xy * allocated_xy;
  thr_sp_(2) = std::max(thr_sp_(2), -std::sqrt(std::max(thr_z_max_sq, 0.0)));
  const double thr_max_xy_sq = thr_max_sq - thr_sp_(2) * thr_sp_(2);
  const double thr_max_xy = thr_max_xy_sq > 0.0 ? std::sqrt(thr_max_xy_sq) : 0.0;
  if (thr_xy_norm > thr_max_xy) thr_sp_.head<2>() = thr_xy / thr_xy_norm * thr_max_xy;

  // Horizontal tracking anti-windup (Rundqwist 1990): feed back the part of the desired
  // horizontal acceleration that the limited thrust does not produce.
  const Vector2d acc_xy_produced = thr_sp_.head<2>() * (g / p_.MPC_THR_HOVER);
  const double arw_gain = 2.0 / gain_vel_p_(0);
  const Vector2d acc_limited_xy =
      acc_sp_xy_desired.squaredNorm() > acc_xy_produced.squaredNorm() ? acc_xy_produced : acc_sp_xy_desired;
  vel_error.head<2>() -= arw_gain * (acc_sp_xy_desired - acc_limited_xy);

  set_zero_if_nan(vel_error);
  vel_int_ += vel_error.cwiseProduct(gain_vel_i_) * dt;
  vel_int_(2) = std::clamp(vel_int_(2), -g, g);
}

void PositionControl::acceleration_control() {
  const double g = scale_.gravity;
  const double th = p_.MPC_THR_HOVER;
  // Thrust direction from the horizontal demand against standard gravity, tilt-limited.
  Vector3d body_z = Vector3d(-acc_sp_(0), -acc_sp_(1), g).normalized();
  body_z = limit_tilt(body_z, Vector3d::UnitZ(), tilt_max_);
  // Collective thrust that gives the vertical demand, projected onto the body axis.
  double collective = acc_sp_(2) * (th / g) - th;
  collective /= Vector3d::UnitZ().dot(body_z);
  collective = std::min(collective, -thr_min_);
  thr_sp_ = body_z * collective;
}

void PositionControl::yaw_control() {
  if (!yaw_hold_valid_) {
    yaw_hold_ = std::isfinite(input_.yaw) ? input_.yaw : state_.yaw;
    yaw_hold_valid_ = true;
  }
  if (p_.MPC_YAW_MODE == 3) {
    Vector2d v = p_.HS_YAW_VEL_SRC == 1 ? state_.v_N.head<2>() : input_.v_N.head<2>();
    if (!v.allFinite()) v = vel_sp_.head<2>();
    if (v.allFinite() && v.norm() > p_.HS_YAW_VEL_MIN) yaw_hold_ = std::atan2(v.y(), v.x());
    yaw_sp_ = yaw_hold_;
  } else {
    yaw_sp_ = std::isfinite(input_.yaw) ? input_.yaw : state_.yaw;
    yaw_hold_ = yaw_sp_;
  }
}

}  // namespace hongsim::control
