// Attitude controller (PX4 AttitudeControl) closed around the rate controller and an ideal
// rigid body with Hong He's inertia: attitude loop 250 Hz, rate loop and plant 1 kHz
// (DESIGN §3). Also the frame and Euler conventions of src/fsw/frames.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fsw/control/attitude_control.h"
#include "fsw/control/control_math.h"
#include "fsw/control/control_params.h"
#include "fsw/control/rate_control.h"
#include "fsw/control/throttle_ramp.h"
#include "fsw/frames.h"
#include "support/rigid_body.h"

namespace hongsim::control {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using testing_support::hong_he_inertia;
using testing_support::RigidBody;

constexpr double kDt = 1e-3;
constexpr int kAttDecimation = 4;  // 250 Hz
constexpr double kDeg = M_PI / 180.0;

// Angle between the body z axes (the tilt error) and the yaw error of q relative to q_d.
double tilt_error(const Quaterniond& q, const Quaterniond& q_d) {
  const double c = q.toRotationMatrix().col(2).dot(q_d.toRotationMatrix().col(2));
  return std::acos(std::clamp(c, -1.0, 1.0));
}
double yaw_error(const Quaterniond& q, const Quaterniond& q_d) {
  return wrap_pi(frames::euler_rpy(q_d)(2) - frames::euler_rpy(q)(2));
}

struct Trace {
  std::vector<double> t, tilt, yaw, angle;  // errors [rad]; angle = full rotation error
};

Trace run(const ControlParams& params, const Quaterniond& q0, const Quaterniond& q_d, double duration) {
  RigidBody body{hong_he_inertia()};
  body.q_NB = q0;
  AttitudeControl att(params.attitude);
  RateControl rate(params.rate, 1.0 / kDt, body.I);
  att.set_attitude_setpoint(q_d, 22.0);
  Vector3d w_sp = Vector3d::Zero();
  Trace tr;
  for (int k = 0; k * kDt < duration; ++k) {
    if (k % kAttDecimation == 0) w_sp = att.update(body.q_NB);
    body.step(rate.update(body.w_B, w_sp, kDt).tau_d_B, kDt);
    tr.t.push_back((k + 1) * kDt);
    tr.tilt.push_back(tilt_error(body.q_NB, q_d));
    tr.yaw.push_back(yaw_error(body.q_NB, q_d));
    tr.angle.push_back(body.q_NB.angularDistance(q_d));
  }
  return tr;
}

// First time |err| falls to `fraction` of err0 for good.
double settle_time(const std::vector<double>& t, const std::vector<double>& err, double err0, double fraction) {
  for (std::size_t i = err.size(); i-- > 0;)
    if (std::abs(err[i]) > fraction * std::abs(err0)) return i + 1 < t.size() ? t[i + 1] : NAN;
  return t.front();
}

// Signed single-axis step: response y(t) = step - err(t); overshoot = max(y)/step - 1.
struct AxisStep {
  double t90, overshoot, final_err;
};
AxisStep axis_step(int axis, double step_rad, double duration = 3.0) {
  Vector3d rpy = Vector3d::Zero();
  rpy(axis) = step_rad;
  const Quaterniond q_d = frames::quat_from_rpy(rpy(0), rpy(1), rpy(2));
  RigidBody body{hong_he_inertia()};
  const ControlParams params = default_params();
  AttitudeControl att(params.attitude);
  RateControl rate(params.rate, 1.0 / kDt, body.I);
  att.set_attitude_setpoint(q_d, 22.0);
  Vector3d w_sp = Vector3d::Zero();
  AxisStep m{NAN, 0.0, 0.0};
  double peak = 0.0;
  for (int k = 0; k * kDt < duration; ++k) {
    if (k % kAttDecimation == 0) w_sp = att.update(body.q_NB);
    body.step(rate.update(body.w_B, w_sp, kDt).tau_d_B, kDt);
    const double y = frames::euler_rpy(body.q_NB)(axis);
    if (std::isnan(m.t90) && y >= 0.9 * step_rad) m.t90 = (k + 1) * kDt;
    peak = std::max(peak, y);
  }
  m.overshoot = peak / step_rad - 1.0;
  m.final_err = body.q_NB.angularDistance(q_d);
  return m;
}

TEST(FswControlAttitude, ThirtyDegreeStepsConvergeWithoutOvershoot) {
  const char* names[3] = {"roll", "pitch", "yaw"};
  for (int axis = 0; axis < 3; ++axis) {
    const AxisStep m = axis_step(axis, 30.0 * kDeg);
    std::printf("[measured] attitude 30 deg %-5s step: t90 = %.0f ms, overshoot = %.2f %%, error after 3 s = %.3f deg\n",
                names[axis], 1e3 * m.t90, 100.0 * m.overshoot, m.final_err / kDeg);
    EXPECT_LT(m.overshoot, 0.05) << names[axis];
    EXPECT_LT(m.final_err, 0.1 * kDeg) << names[axis];
    EXPECT_LT(m.t90, axis == 2 ? 1.5 : 0.6) << names[axis];
  }
}

TEST(FswControlAttitude, YawWeightingConvergesTiltBeforeYaw) {
  const ControlParams params = default_params();
  // 30 deg roll and 90 deg yaw at once.
  const Quaterniond q_d = frames::quat_from_rpy(30 * kDeg, 0.0, 90 * kDeg);
  const Trace tr = run(params, Quaterniond::Identity(), q_d, 5.0);
  const double t_tilt = settle_time(tr.t, tr.tilt, tr.tilt.front(), 0.1);
  const double t_yaw = settle_time(tr.t, tr.yaw, tr.yaw.front(), 0.1);
  // Reference: the same tilt step alone.
  const Trace tilt_only = run(params, Quaterniond::Identity(), frames::quat_from_rpy(30 * kDeg, 0, 0), 5.0);
  const double t_tilt_alone = settle_time(tilt_only.t, tilt_only.tilt, tilt_only.tilt.front(), 0.1);
  std::printf("[measured] 30 deg roll + 90 deg yaw, MC_YAW_WEIGHT %.2f: tilt to 10 %% in %.0f ms (alone %.0f ms), "
              "yaw to 10 %% in %.0f ms\n",
              params.attitude.MC_YAW_WEIGHT, 1e3 * t_tilt, 1e3 * t_tilt_alone, 1e3 * t_yaw);
  EXPECT_LT(t_tilt, 0.5 * t_yaw);
  EXPECT_LT(t_tilt, 1.25 * t_tilt_alone);  // the big yaw error barely slows the tilt
  EXPECT_LT(tr.angle.back(), 0.2 * kDeg);  // after 5 s

  // With weight 1 (no priority) the tilt converges no faster than with 0.4.
  ControlParams full = params;
  full.attitude.MC_YAW_WEIGHT = 1.0;
  const Trace tr_full = run(full, Quaterniond::Identity(), q_d, 5.0);
  const double t_tilt_full = settle_time(tr_full.t, tr_full.tilt, tr_full.tilt.front(), 0.1);
  std::printf("[measured]   same with MC_YAW_WEIGHT 1: tilt to 10 %% in %.0f ms\n", 1e3 * t_tilt_full);
  EXPECT_GE(t_tilt_full, t_tilt);
}

TEST(FswControlAttitude, ErrorSignsAndRateLimits) {
  AttitudeControl att(default_params().attitude);
  const AttitudeControlParams& p = default_params().attitude;
  // Positive roll/pitch/yaw errors (paper convention, ZYX of R_NB) give positive body rates.
  for (int axis = 0; axis < 3; ++axis) {
    Vector3d rpy = Vector3d::Zero();
    rpy(axis) = 2 * kDeg;
    att.set_attitude_setpoint(frames::quat_from_rpy(rpy(0), rpy(1), rpy(2)), 10.0);
    const Vector3d w_sp = att.update(Quaterniond::Identity());
    const double gain = axis == 0 ? p.MC_ROLL_P : axis == 1 ? p.MC_PITCH_P : p.MC_YAW_P;
    EXPECT_NEAR(w_sp(axis), gain * 2 * kDeg, 1e-3 * gain * 2 * kDeg) << axis;  // small angle: e ~ angle
    EXPECT_NEAR(w_sp.norm(), std::abs(w_sp(axis)), 1e-12) << axis;
  }
  // Large errors are clipped at MC_*RATE_MAX.
  const double limit[3] = {p.MC_ROLLRATE_MAX * kDeg, p.MC_PITCHRATE_MAX * kDeg, p.MC_YAWRATE_MAX * kDeg};
  for (int axis = 0; axis < 3; ++axis) {
    Vector3d rpy = Vector3d::Zero();
    rpy(axis) = -80 * kDeg;
    att.set_attitude_setpoint(frames::quat_from_rpy(rpy(0), rpy(1), rpy(2)), 10.0);
    EXPECT_NEAR(att.update(Quaterniond::Identity())(axis), -limit[axis], 1e-12) << axis;
  }
  // Yaw-rate feed-forward about world down, seen in the body frame.
  const Quaterniond q = frames::quat_from_rpy(0.3, -0.2, 1.0);
  att.set_attitude_setpoint(q, 10.0, 0.5);
  const Vector3d ff = att.update(q);
  EXPECT_LT((ff - q.inverse().toRotationMatrix() * Vector3d(0, 0, 0.5)).norm(), 1e-12);
}

TEST(FswControlAttitude, AttitudeModeEntryWithThrottleRamp) {
  const ThrustScale scale{2.25, kOneG, 0.4};
  const ThrottleRamp ramp{1.0, 2.0, 0.0, 0.5};
  EXPECT_EQ(ramp.at(0.5), 0.0);
  EXPECT_DOUBLE_EQ(ramp.at(2.0), 0.25);
  EXPECT_EQ(ramp.at(9.0), 0.5);
  const AttitudeSetpoint sp = attitude_mode_setpoint(0.0, 0.0, 0.3, ramp.at(3.0), scale);
  EXPECT_NEAR(sp.thrust_N, 2.25 * kOneG * 0.5 / 0.4, 1e-12);  // f = m g T / T_hover
  EXPECT_NEAR(scale.newtons(0.4), 2.25 * kOneG, 1e-12);     // hover thrust holds the weight
  EXPECT_NEAR(scale.normalised(scale.newtons(0.37)), 0.37, 1e-12);
  AttitudeControl att(default_params().attitude);
  att.set_attitude_setpoint(sp);
  EXPECT_EQ(att.thrust_N(), sp.thrust_N);
  EXPECT_NEAR(frames::euler_rpy(att.setpoint().q_NB_d)(2), 0.3, 1e-12);
}

TEST(FswControlAttitude, ConventionsMatchFrames) {
  // ZYX round trip.
  const Quaterniond q = frames::quat_from_rpy(0.2, -0.4, 2.5);
  const Vector3d rpy = frames::euler_rpy(q);
  EXPECT_LT((rpy - Vector3d(0.2, -0.4, 2.5)).norm(), 1e-12);
  // Hover, yaw 0: body x (wing normal) north, y (span) east, z (tail) down; thrust along -z_B
  // points up. In MuJoCo's world (z up) the tail points to -z_W.
  const Quaterniond level = bodyz_to_attitude(Vector3d(0, 0, 1), 0.0);
  EXPECT_LT((level.toRotationMatrix() - Matrix3d::Identity()).norm(), 1e-12);
  const Quaterniond qw = frames::q_WB_from_ned(level);
  EXPECT_LT((qw.toRotationMatrix().col(2) - Vector3d(0, 0, -1)).norm(), 1e-12);
  const double qw_arr[4] = {qw.w(), qw.x(), qw.y(), qw.z()};
  EXPECT_LT(frames::q_NB_from_world(qw_arr).angularDistance(level), 1e-12);
  // Accelerating north needs the thrust tilted north: nose down = negative pitch of
  // atan(a/g); accelerating east: right wing down = positive roll.
  const double a = 3.0;
  const Vector3d rpy_n = frames::euler_rpy(bodyz_to_attitude(Vector3d(-a, 0, kOneG), 0.0));
  EXPECT_NEAR(rpy_n(1), -std::atan(a / kOneG), 1e-12);
  EXPECT_NEAR(rpy_n(0), 0.0, 1e-12);
  const Vector3d rpy_e = frames::euler_rpy(bodyz_to_attitude(Vector3d(0, -a, kOneG), 0.0));
  EXPECT_NEAR(rpy_e(0), std::atan(a / kOneG), 1e-12);
  // bodyz_to_attitude keeps the requested yaw as the ZYX yaw and z_B as requested.
  for (double yaw : {-3.0, -1.2, 0.0, 0.7, 3.1}) {
    const Vector3d z = Vector3d(-1.0, 2.0, 9.0).normalized();
    const Quaterniond qd = bodyz_to_attitude(z, yaw);
    EXPECT_NEAR(wrap_pi(frames::euler_rpy(qd)(2) - yaw), 0.0, 1e-12) << yaw;
    EXPECT_LT((qd.toRotationMatrix().col(2) - z).norm(), 1e-12) << yaw;
  }
  // PX4 quaternion helpers.
  const Vector3d u = Vector3d(0.3, -0.2, 0.9).normalized(), v = Vector3d(-0.5, 0.4, 0.7).normalized();
  EXPECT_LT((quat_from_two_vectors(u, v) * u - v).norm(), 1e-12);
  EXPECT_LT((quat_from_two_vectors(u, -u) * u + u).norm(), 1e-12);
  EXPECT_GE(canonical(Quaterniond(-0.5, 0.5, 0.5, 0.5)).w(), 0.0);
  const Vector3d tilted = limit_tilt(Vector3d(1, 0, 1).normalized(), Vector3d::UnitZ(), 20 * kDeg);
  EXPECT_NEAR(std::acos(tilted.z()), 20 * kDeg, 1e-12);
  EXPECT_GT(tilted.x(), 0.0);
}

}  // namespace
}  // namespace hongsim::control
