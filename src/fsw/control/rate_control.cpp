#include "fsw/control/rate_control.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim::control {

using Eigen::Vector3d;

RateControl::RateControl(const RateControlParams& params, double loop_rate_hz, const Eigen::Matrix3d& I_B) {
  set_params(params, loop_rate_hz);
  set_inertia(I_B);
}

void RateControl::set_params(const RateControlParams& p, double loop_rate_hz) {
  if (!(loop_rate_hz > 0.0))
    throw std::invalid_argument("RateControl: loop rate " + std::to_string(loop_rate_hz) + " Hz must be > 0");
  for (int i = 0; i < 3; ++i) {
    const RateAxisParams a = p.axis(i);
    for (double v : {a.P, a.I, a.D, a.FF, a.K, a.INT_LIM})
      if (!(std::isfinite(v) && v >= 0.0))
        throw std::invalid_argument("RateControl: axis " + std::to_string(i) +
                                    " has a negative or non-finite gain/limit " + std::to_string(v));
    kp_(i) = a.K * a.P;
    ki_(i) = a.K * a.I;
    kd_(i) = a.K * a.D;
    kff_(i) = a.FF;
    int_lim_(i) = a.INT_LIM;
  }
  dterm_filter_.configure(loop_rate_hz, p.MC_DTERM_CUTOFF, p.HS_DTERM_ORDER);
  dterm_filter_.reset(wdot_f_);
}

void RateControl::set_inertia(const Eigen::Matrix3d& I_B) {
  const bool symmetric = (I_B - I_B.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * I_B.cwiseAbs().maxCoeff();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_B, Eigen::EigenvaluesOnly);
  if (!I_B.allFinite() || !symmetric || !(eig.eigenvalues().minCoeff() > 0.0)) {
    std::ostringstream msg;
    msg << "RateControl: inertia must be a symmetric positive definite 3x3 matrix, got\n" << I_B;
    throw std::invalid_argument(msg.str());
  }
  I_B_ = I_B;
}

void RateControl::set_saturation_status(const bool positive[3], const bool negative[3]) {
  for (int i = 0; i < 3; ++i) {
    sat_pos_[i] = positive[i];
    sat_neg_[i] = negative[i];
  }
}

void RateControl::set_saturation_status(const std::array<bool, 3>& positive, const std::array<bool, 3>& negative) {
  sat_pos_ = positive;
  sat_neg_ = negative;
}

RateControlOutput RateControl::update(const Vector3d& w_B, const Vector3d& w_sp_B, double dt, bool landed) {
  Vector3d wdot = Vector3d::Zero();
  if (!has_prev_) {
    dterm_filter_.reset(wdot);
    has_prev_ = true;
  } else if (dt > 0.0) {
    wdot = (w_B - w_prev_) / dt;
  }
  w_prev_ = w_B;
  return update(w_B, w_sp_B, dterm_filter_.apply(wdot), dt, landed);
}

RateControlOutput RateControl::update(const Vector3d& w_B, const Vector3d& w_sp_B, const Vector3d& wdot_B, double dt,
                                      bool landed) {
  wdot_f_ = wdot_B;
  const Vector3d e = w_sp_B - w_B;
  RateControlOutput out;
  out.alpha_d_B = kp_.cwiseProduct(e) + integral_ - kd_.cwiseProduct(wdot_B) + kff_.cwiseProduct(w_sp_B);
  out.tau_d_B = I_B_ * out.alpha_d_B + w_B.cross(I_B_ * w_B);
  if (!landed) update_integral(e, dt);
  return out;
}

void RateControl::update_integral(Vector3d e, double dt) {
  constexpr double k400deg = 400.0 * M_PI / 180.0;
  for (int i = 0; i < 3; ++i) {
    if (sat_pos_[i]) e(i) = std::min(e(i), 0.0);  // do not push further into positive saturation
    if (sat_neg_[i]) e(i) = std::max(e(i), 0.0);
    // PX4: reduce the I gain with a large rate error (bounce-back after flips).
    const double f = e(i) / k400deg;
    const double i_factor = std::max(0.0, 1.0 - f * f);
    const double next = integral_(i) + i_factor * ki_(i) * e(i) * dt;
    if (std::isfinite(next)) integral_(i) = std::clamp(next, -int_lim_(i), int_lim_(i));
  }
}

void RateControl::reset() {
  integral_.setZero();
  w_prev_.setZero();
  wdot_f_.setZero();
  has_prev_ = false;
  dterm_filter_.reset(wdot_f_);
  sat_pos_ = {{false, false, false}};
  sat_neg_ = {{false, false, false}};
}

void RateControl::reset_integral() { integral_.setZero(); }

}  // namespace hongsim::control
