#include "fsw/control/attitude_control.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fsw/frames.h"

namespace hongsim::control {

using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

AttitudeSetpoint attitude_mode_setpoint(double roll, double pitch, double yaw, double thrust_norm,
                                        const ThrustScale& scale, double yawspeed_ff) {
  AttitudeSetpoint sp;
  sp.q_NB_d = frames::quat_from_rpy(roll, pitch, yaw);
  sp.thrust_norm = thrust_norm;
  sp.thrust_N = scale.newtons(thrust_norm);
  sp.yawspeed_ff = yawspeed_ff;
  return sp;
}

AttitudeControl::AttitudeControl(const AttitudeControlParams& params) { set_params(params); }

void AttitudeControl::set_params(const AttitudeControlParams& p) {
  for (double v : {p.MC_ROLL_P, p.MC_PITCH_P, p.MC_YAW_P, p.MC_ROLLRATE_MAX, p.MC_PITCHRATE_MAX, p.MC_YAWRATE_MAX})
    if (!(std::isfinite(v) && v >= 0.0))
      throw std::invalid_argument("AttitudeControl: negative or non-finite gain/limit " + std::to_string(v));
  if (!(p.MC_YAW_WEIGHT >= 0.0 && p.MC_YAW_WEIGHT <= 1.0))
    throw std::invalid_argument("AttitudeControl: MC_YAW_WEIGHT = " + std::to_string(p.MC_YAW_WEIGHT) +
                                " is outside [0, 1]");
  yaw_w_ = p.MC_YAW_WEIGHT;
  gain_ = Vector3d(p.MC_ROLL_P, p.MC_PITCH_P, p.MC_YAW_P);
  if (yaw_w_ > 1e-4) gain_(2) /= yaw_w_;  // compensate the yaw weight rescaling the output
  rate_limit_ = Vector3d(p.MC_ROLLRATE_MAX, p.MC_PITCHRATE_MAX, p.MC_YAWRATE_MAX) * kDeg;
}

void AttitudeControl::set_attitude_setpoint(const AttitudeSetpoint& sp) {
  sp_ = sp;
  sp_.q_NB_d.normalize();
}

void AttitudeControl::set_attitude_setpoint(const Quaterniond& q_NB_d, double thrust_N, double yawspeed_ff) {
  sp_.q_NB_d = q_NB_d.normalized();
  sp_.thrust_N = thrust_N;
  sp_.thrust_norm = std::numeric_limits<double>::quiet_NaN();  // unknown without a thrust scale
  sp_.yawspeed_ff = yawspeed_ff;
}

Vector3d AttitudeControl::update(const Quaterniond& q) const {
  Quaterniond qd = sp_.q_NB_d;
  // Reduced desired attitude: rotate the current thrust axis onto the desired one.
  const Vector3d e_z = q.toRotationMatrix().col(2);
  const Vector3d e_z_d = qd.toRotationMatrix().col(2);
  Quaterniond qd_red = quat_from_two_vectors(e_z, e_z_d);
  if (std::abs(qd_red.x()) > 1.0 - 1e-5 || std::abs(qd_red.y()) > 1.0 - 1e-5) {
    // Thrust axes exactly opposite: full attitude control (yields the right yaw anyway).
    qd_red = qd;
  } else {
    qd_red = qd_red * q;  // world-frame tilt rotation applied to the current attitude
  }
  // qd = qd_red * q_dyaw with q_dyaw a rotation about z; scale its angle by the weight.
  Quaterniond q_dyaw = canonical(qd_red.inverse() * qd);
  const double w = std::clamp(q_dyaw.w(), -1.0, 1.0);
  const double z = std::clamp(q_dyaw.z(), -1.0, 1.0);
  qd = qd_red * Quaterniond(std::cos(yaw_w_ * std::acos(w)), 0.0, 0.0, std::sin(yaw_w_ * std::asin(z)));

  const Quaterniond qe = canonical(q.inverse() * qd);
  const Vector3d eq = 2.0 * qe.vec();
  Vector3d rate_sp = eq.cwiseProduct(gain_);
  if (std::isfinite(sp_.yawspeed_ff)) rate_sp += q.inverse().toRotationMatrix().col(2) * sp_.yawspeed_ff;
  for (int i = 0; i < 3; ++i) rate_sp(i) = std::clamp(rate_sp(i), -rate_limit_(i), rate_limit_(i));
  return rate_sp;
}

void AttitudeControl::reset() { sp_ = AttitudeSetpoint{}; }

}  // namespace hongsim::control
