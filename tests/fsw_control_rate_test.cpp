// Rate controller (PX4 RateControl with physical units) on an ideal rigid body: the plant's
// torque is the controller's torque demand, everything at 1 kHz (DESIGN §3 rate loop).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fsw/control/control_params.h"
#include "fsw/control/lowpass_filter.h"
#include "fsw/control/rate_control.h"
#include "support/rigid_body.h"

namespace hongsim::control {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using testing_support::hong_he_inertia;
using testing_support::RigidBody;

constexpr double kDt = 1e-3;  // 1 kHz plant and controller
const char* const kAxis[3] = {"roll", "pitch", "yaw"};

struct StepMetrics {
  double t90 = NAN;       // first time at or above 90 % of the step [s]
  double overshoot = 0;   // (max - step) / step
  double final_value = 0;
};

// Rate step on one axis from rest; disturbance torque tau_dist_B added to the plant.
StepMetrics rate_step(const RateControlParams& params, int axis, double step, double duration,
                      const Vector3d& tau_dist_B = Vector3d::Zero()) {
  RigidBody body{hong_he_inertia()};
  RateControl rc(params, 1.0 / kDt, body.I);
  Vector3d w_sp = Vector3d::Zero();
  w_sp(axis) = step;
  StepMetrics m;
  double peak = 0.0;
  for (int k = 0; k * kDt < duration; ++k) {
    const RateControlOutput out = rc.update(body.w_B, w_sp, kDt);
    body.step(out.tau_d_B + tau_dist_B, kDt);
    const double t = (k + 1) * kDt, y = body.w_B(axis);
    if (std::isnan(m.t90) && y >= 0.9 * step) m.t90 = t;
    peak = std::max(peak, y);
  }
  m.overshoot = (peak - step) / step;
  m.final_value = body.w_B(axis);
  return m;
}

TEST(FswControlRate, StepResponseMatchesGainsWithSmallOvershoot) {
  const RateControlParams params = default_params().rate;
  for (int axis = 0; axis < 3; ++axis) {
    const RateAxisParams a = params.axis(axis);
    // P and D alone make a first-order loop, (1 + K D) s w = K P (w_sp - w): time constant
    // (1 + K D)/(K P), 90 % at ln(10) times that. The integrator only speeds the rise up;
    // the sampled loop and the D filter add a few milliseconds of lag.
    const double tau = (1.0 + a.K * a.D) / (a.K * a.P);
    const double t90_first_order = std::log(10.0) * tau;
    const StepMetrics m = rate_step(params, axis, 1.0, 6.0);
    std::printf("[measured] rate step %-5s: t90 = %.1f ms (first-order bound %.1f ms), overshoot = %.2f %%\n",
                kAxis[axis], 1e3 * m.t90, 1e3 * t90_first_order, 100.0 * m.overshoot);
    EXPECT_LE(m.t90, t90_first_order + 0.005) << kAxis[axis];
    EXPECT_GE(m.t90, 0.6 * t90_first_order) << kAxis[axis];
    EXPECT_LT(m.overshoot, 0.10) << kAxis[axis];
    EXPECT_NEAR(m.final_value, 1.0, 0.002) << kAxis[axis];  // after 6 s
  }
}

TEST(FswControlRate, IntegratorRemovesConstantDisturbanceTorque) {
  const RateControlParams params = default_params().rate;
  const Matrix3d I = hong_he_inertia();
  const Vector3d tau_dist(0.3, -0.3, 0.2);  // N m, within each axis' INT_LIM * I_ii
  RigidBody body{I};
  RateControl rc(params, 1.0 / kDt, I);
  for (int k = 0; k < 15000; ++k) body.step(rc.update(body.w_B, Vector3d::Zero(), kDt).tau_d_B + tau_dist, kDt);
  std::printf("[measured] rate, constant disturbance (0.3, -0.3, 0.2) N m: |w| after 15 s = %.2e rad/s\n",
              body.w_B.norm());
  EXPECT_LT(body.w_B.norm(), 1e-4);
  // The integrator holds the disturbance: I_B i = -tau_dist.
  EXPECT_LT((I * rc.integral() + tau_dist).norm(), 1e-3);

  // Without the integrator the same disturbance leaves w = tau / (I P) (per axis).
  RateControlParams no_i = params;
  no_i.MC_ROLLRATE_I = no_i.MC_PITCHRATE_I = no_i.MC_YAWRATE_I = 0.0;
  RigidBody body2{I};
  RateControl rc2(no_i, 1.0 / kDt, I);
  for (int k = 0; k < 15000; ++k) body2.step(rc2.update(body2.w_B, Vector3d::Zero(), kDt).tau_d_B + tau_dist, kDt);
  EXPECT_NEAR(body2.w_B(0), tau_dist(0) / (I(0, 0) * params.MC_ROLLRATE_P), 1e-4);
}

TEST(FswControlRate, SaturationFlagFreezesIntegratorInSaturatedDirection) {
  const RateControlParams params = default_params().rate;
  RateControl rc(params, 1.0 / kDt, hong_he_inertia());
  const Vector3d w_sp(0.5, 0.5, -0.5), w = Vector3d::Zero();  // the vehicle does not respond
  const bool pos[3] = {true, false, false}, neg[3] = {false, false, true};
  rc.set_saturation_status(pos, neg);
  for (int k = 0; k < 500; ++k) rc.update(w, w_sp, kDt);
  EXPECT_EQ(rc.integral()(0), 0.0);       // roll: positive error, positive side saturated
  EXPECT_GT(rc.integral()(1), 0.5 * 0.5 * params.MC_PITCHRATE_I * 0.9);  // pitch integrates freely
  EXPECT_EQ(rc.integral()(2), 0.0);       // yaw: negative error, negative side saturated
  // Saturation only blocks the saturated direction: unwinding is always allowed.
  rc.set_saturation_status(std::array<bool, 3>{{false, true, false}}, std::array<bool, 3>{{false, false, false}});
  const double pitch_int = rc.integral()(1);
  for (int k = 0; k < 100; ++k) rc.update(w, Vector3d(0, -0.5, 0), kDt);
  EXPECT_LT(rc.integral()(1), pitch_int);
  // Cleared flags: roll integrates again.
  rc.set_saturation_status(std::array<bool, 3>{{false, false, false}}, std::array<bool, 3>{{false, false, false}});
  for (int k = 0; k < 100; ++k) rc.update(w, w_sp, kDt);
  EXPECT_GT(rc.integral()(0), 0.0);
}

TEST(FswControlRate, IntegratorLimitAndLandedFreeze) {
  RateControlParams params = default_params().rate;
  RateControl rc(params, 1.0 / kDt, hong_he_inertia());
  for (int k = 0; k < 1000; ++k) rc.update(Vector3d::Zero(), Vector3d(0.5, 0.5, 0.5), kDt, /*landed=*/true);
  EXPECT_EQ(rc.integral().norm(), 0.0);
  for (int k = 0; k < 20000; ++k) rc.update(Vector3d::Zero(), Vector3d(1.0, -1.0, 1.0), kDt);
  EXPECT_DOUBLE_EQ(rc.integral()(0), params.MC_RR_INT_LIM);
  EXPECT_DOUBLE_EQ(rc.integral()(1), -params.MC_PR_INT_LIM);
  EXPECT_DOUBLE_EQ(rc.integral()(2), params.MC_YR_INT_LIM);
  rc.reset();
  EXPECT_EQ(rc.integral().norm(), 0.0);
}

TEST(FswControlRate, DerivativeOnMeasurementAndEulerTorque) {
  RateControlParams params = default_params().rate;
  params.MC_ROLLRATE_FF = 0.1;
  const Matrix3d I = hong_he_inertia();
  RateControl rc(params, 1.0 / kDt, I);
  // Setpoint step at constant measured rate: no derivative kick, alpha = K P e + FF w_sp.
  const Vector3d w(0.2, -0.1, 0.3), w_sp(1.2, 0.4, -0.2);
  rc.update(w, Vector3d(0.2, -0.1, 0.3), kDt);
  const RateControlOutput out = rc.update(w, w_sp, kDt);
  const Vector3d e = w_sp - w;
  // (the integrator is still zero: e was zero on the first call)
  const Vector3d expected(params.MC_ROLLRATE_P * e(0) + params.MC_ROLLRATE_FF * w_sp(0), params.MC_PITCHRATE_P * e(1),
                          params.MC_YAWRATE_P * e(2));
  EXPECT_LT((out.alpha_d_B - expected).norm(), 1e-12);
  // tau = I alpha + w x I w (units: kg m^2 * rad/s^2 = N m).
  EXPECT_LT((out.tau_d_B - (I * out.alpha_d_B + w.cross(I * w))).norm(), 1e-12);
  // A measured rate ramp is seen by D through the filter: alpha contains -D wdot.
  RateControl rc2(params, 1.0 / kDt, I);
  RateControlOutput o2{};
  for (int k = 0; k < 500; ++k) o2 = rc2.update(Vector3d(k * kDt * 2.0, 0, 0), Vector3d(k * kDt * 2.0, 0, 0), kDt, true);
  EXPECT_NEAR(rc2.angular_accel_filtered()(0), 2.0, 1e-6);
  EXPECT_NEAR(o2.alpha_d_B(0), -params.MC_ROLLRATE_D * 2.0 + params.MC_ROLLRATE_FF * 499 * kDt * 2.0, 1e-6);
}

TEST(FswControlRate, DtermFilterDesign) {
  // Butterworth biquad: unity DC gain, -3 dB at the cutoff; first order: -3 dB at cutoff too.
  for (int order : {1, 2}) {
    LowPassFilter3 f(1000.0, 30.0, order);
    f.reset(Vector3d::Zero());
    double peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const double y = f.apply(Vector3d::Constant(std::sin(2 * M_PI * 30.0 * k * kDt)))(0);
      if (k > 2000) peak = std::max(peak, std::abs(y));
    }
    // First order discretisation alpha = dt/(dt + RC) is -3 dB at ~fc within a few percent.
    EXPECT_NEAR(peak, std::sqrt(0.5), order == 2 ? 0.01 : 0.04) << "order " << order;
    LowPassFilter3 dc(1000.0, 30.0, order);
    dc.reset(Vector3d::Zero());
    for (int k = 0; k < 1000; ++k) dc.apply(Vector3d(1, 2, 3));
    EXPECT_LT((dc.output() - Vector3d(1, 2, 3)).norm(), 1e-9);
  }
  LowPassFilter3 off(1000.0, 0.0, 2);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.apply(Vector3d(4, 5, 6)), Vector3d(4, 5, 6));
}

TEST(FswControlRate, RejectsBadConfiguration) {
  const RateControlParams params = default_params().rate;
  EXPECT_THROW(RateControl(params, 0.0, hong_he_inertia()), std::invalid_argument);
  Matrix3d bad = hong_he_inertia();
  bad(0, 1) = 0.01;  // not symmetric
  EXPECT_THROW(RateControl(params, 1000.0, bad), std::invalid_argument);
  EXPECT_THROW(RateControl(params, 1000.0, -hong_he_inertia()), std::invalid_argument);
  RateControlParams neg = params;
  neg.MC_PITCHRATE_P = -1.0;
  EXPECT_THROW(RateControl(neg, 1000.0, hong_he_inertia()), std::invalid_argument);
}

}  // namespace
}  // namespace hongsim::control
