#include "gap/equation_error.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fsw/cyclic_throttle.h"
#include "fsw/rate_timer.h"
#include "fsw/rotor_angle_estimator.h"
#include "gap/replay.h"
#include "physics/rotor_geometry.h"
#include "physics/servo_effect.h"
#include "sensors/encoder.h"
#include "sensors/sensor_config.h"
#include "sim/fan_wind.h"
#include "sim/flight_rig.h"
#include "sim/model.h"
#include "sim/simulation.h"

namespace hongsim::gap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTimeTol = 1e-9;
constexpr int kChannels = 9;

const std::vector<double>& need(const io::FlightLog& log, const std::string& name) {
  if (!log.has_column(name)) throw std::runtime_error("equation error: the log has no column '" + name + "'");
  return log.column(name);
}

// Linear interpolation in a log column, clamped at the ends; `cursor` speeds monotone queries.
double interp(const std::vector<double>& t, const std::vector<double>& y, double tq, std::size_t& cursor) {
  const std::size_t n = t.size();
  if (tq <= t.front()) return y.front();
  if (tq >= t.back()) return y.back();
  if (cursor >= n - 1 || t[cursor] > tq) cursor = 0;
  while (cursor + 1 < n - 1 && t[cursor + 1] <= tq) ++cursor;
  const double u = (tq - t[cursor]) / (t[cursor + 1] - t[cursor]);
  return y[cursor] + u * (y[cursor + 1] - y[cursor]);
}

// Mean over [a, b] of the linear interpolant through (t, y): the measured side's window mean,
// so a row at the window's edge counts as much as the interval it stands for (the model's mean
// is over the same interval, step by step). Requires t.front() <= a < b <= t.back().
double interpolant_mean(const std::vector<double>& t, const std::vector<double>& y, double a, double b) {
  std::size_t j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), a) - t.begin());
  j = j == 0 ? 0 : j - 1;
  double integral = 0;
  for (; j + 1 < t.size() && t[j] < b; ++j) {
    const double lo = std::max(a, t[j]), hi = std::min(b, t[j + 1]);
    if (hi <= lo) continue;
    const double slope = (y[j + 1] - y[j]) / (t[j + 1] - t[j]);
    const double y_lo = y[j] + slope * (lo - t[j]), y_hi = y[j] + slope * (hi - t[j]);
    integral += 0.5 * (y_lo + y_hi) * (hi - lo);
  }
  return integral / (b - a);
}

// The mocap pose as a smooth trajectory (see the header): nodes at the mocap samples with
// locally fitted value and rate, cubic Hermite in between.
class MocapTrajectory {
 public:
  explicit MocapTrajectory(const io::FlightLog& log, double half_width_s) {
    const auto& t = need(log, "t");
    const char* names[7] = {"pos_x", "pos_y", "pos_z", "quat_w", "quat_x", "quat_y", "quat_z"};
    std::array<const std::vector<double>*, 7> cols;
    for (int c = 0; c < 7; ++c) cols[c] = &need(log, names[c]);
    // A held pose repeats exactly: a new sample is a row where anything changed.
    std::vector<double> ts;
    std::vector<Vec7> xs;
    for (std::size_t r = 0; r < t.size(); ++r) {
      Vec7 x;
      for (int c = 0; c < 7; ++c) x[c] = (*cols[c])[r];
      if (!xs.empty() && x == xs.back()) continue;
      // Quaternion sign continuous, so the fit does not average q with -q.
      if (!xs.empty() && x.tail<4>().dot(xs.back().tail<4>()) < 0) x.tail<4>() *= -1;
      ts.push_back(t[r]);
      xs.push_back(x);
    }
    if (ts.size() < 4) throw std::runtime_error("equation error: fewer than 4 mocap samples in the log");
    t_ = ts;
    value_.resize(ts.size());
    rate_.resize(ts.size());
    std::size_t lo = 0, hi = 0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      while (ts[j] - ts[lo] > half_width_s + kTimeTol) ++lo;
      while (hi + 1 < ts.size() && ts[hi + 1] - ts[j] <= half_width_s + kTimeTol) ++hi;
      // At least two neighbours each way where the log allows it (the ends are one-sided).
      std::size_t a = lo, b = hi;
      while (b - a < 4) {
        if (a > 0) --a;
        if (b - a < 4 && b + 1 < ts.size()) ++b;
      }
      Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
      Eigen::Matrix<double, 3, 7> rhs = Eigen::Matrix<double, 3, 7>::Zero();
      for (std::size_t i = a; i <= b; ++i) {
        const double s = ts[i] - ts[j];
        const Eigen::Vector3d phi(1, s, s * s);
        N += phi * phi.transpose();
        rhs += phi * xs[i].transpose();
      }
      const Eigen::Matrix<double, 3, 7> coef = N.ldlt().solve(rhs);
      value_[j] = coef.row(0).transpose();
      rate_[j] = coef.row(1).transpose();
    }
  }

  double t_begin() const { return t_.front(); }
  double t_end() const { return t_.back(); }

  // Pose at tq (clamped to the samples): position and velocity (world), attitude body->world
  // (w, x, y, z) and body rate (body axes). No allocation.
  void at(double tq, double p_W[3], double v_W[3], double q_WB[4], double w_B[3]) const {
    tq = std::clamp(tq, t_.front(), t_.back());
    if (cursor_ >= t_.size() - 1 || t_[cursor_] > tq) cursor_ = 0;
    while (cursor_ + 1 < t_.size() - 1 && t_[cursor_ + 1] <= tq) ++cursor_;
    const std::size_t j = cursor_;
    const double h = t_[j + 1] - t_[j], u = (tq - t_[j]) / h;
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    const double d00 = (6 * u2 - 6 * u) / h, d10 = 3 * u2 - 4 * u + 1, d01 = (-6 * u2 + 6 * u) / h, d11 = 3 * u2 - 2 * u;
    const Vec7 x = h00 * value_[j] + h10 * h * rate_[j] + h01 * value_[j + 1] + h11 * h * rate_[j + 1];
    const Vec7 dx = d00 * value_[j] + d10 * rate_[j] + d01 * value_[j + 1] + d11 * rate_[j + 1];
    for (int k = 0; k < 3; ++k) {
      p_W[k] = x[k];
      v_W[k] = dx[k];
    }
    const Eigen::Quaterniond q(x[3], x[4], x[5], x[6]), dq(dx[3], dx[4], dx[5], dx[6]);
    // w_B = 2 Im(conj(q) dq) / |q|^2: the radial part of dq only changes the real part.
    const Eigen::Vector3d w = 2.0 * (q.conjugate() * dq).vec() / q.squaredNorm();
    const double n = q.norm();
    q_WB[0] = q.w() / n;
    q_WB[1] = q.x() / n;
    q_WB[2] = q.y() / n;
    q_WB[3] = q.z() / n;
    for (int k = 0; k < 3; ++k) w_B[k] = w[k];
  }

 private:
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  std::vector<double> t_;
  std::vector<Vec7> value_, rate_;
  mutable std::size_t cursor_ = 0;
};

Eigen::Matrix3d imu_rotation_SB(const EquationErrorOptions& o) {
  const Eigen::Quaterniond q_BS(o.imu_quat_B[0], o.imu_quat_B[1], o.imu_quat_B[2], o.imu_quat_B[3]);
  return q_BS.normalized().toRotationMatrix().transpose();
}

bool window_in_log(double t, double w, double t_begin, double t_end) {
  return t - 0.5 * w >= t_begin - kTimeTol && t + 0.5 * w <= t_end + kTimeTol;
}

}  // namespace

const std::vector<ChannelInfo>& equation_error_channels() {
  static const std::vector<ChannelInfo> channels = {
      {"eq_acc_x", "m/s^2"},     {"eq_acc_y", "m/s^2"},     {"eq_acc_z", "m/s^2"},
      {"eq_alpha_x", "rad/s^2"}, {"eq_alpha_y", "rad/s^2"}, {"eq_alpha_z", "rad/s^2"},
      {"eq_gyro_x", "rad/s"},    {"eq_gyro_y", "rad/s"},    {"eq_gyro_z", "rad/s"}};
  return channels;
}

Eigen::MatrixXd equation_error_measured(const io::FlightLog& log, const std::vector<double>& grid,
                                        const EquationErrorOptions& o) {
  const auto& t = need(log, "t");
  const std::array<const std::vector<double>*, 3> acc = {&need(log, "acc_x"), &need(log, "acc_y"), &need(log, "acc_z")};
  const std::array<const std::vector<double>*, 3> gyro = {&need(log, "rate_x"), &need(log, "rate_y"),
                                                          &need(log, "rate_z")};
  const MocapTrajectory traj(log, o.mocap_half_width_s);
  const Eigen::Matrix3d R_SB = imu_rotation_SB(o);
  const double w = o.window_s;
  // The IMU's sample times (a row holds the sample taken imu_row_age_s before it) and, at
  // them, the gyro minus the mocap rate in IMU axes.
  std::vector<double> t_imu(t.size());
  std::array<std::vector<double>, 3> gyro_minus_mocap;
  for (auto& v : gyro_minus_mocap) v.resize(t.size());
  for (std::size_t r = 0; r < t.size(); ++r) {
    t_imu[r] = t[r] - o.imu_row_age_s;
    double p[3], v[3], q[4], w_B[3];
    traj.at(t_imu[r], p, v, q, w_B);
    const Eigen::Vector3d w_S = R_SB * Eigen::Vector3d(w_B[0], w_B[1], w_B[2]);
    for (int k = 0; k < 3; ++k) gyro_minus_mocap[k][r] = (*gyro[k])[r] - w_S[k];
  }
  Eigen::MatrixXd y = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(grid.size()), kChannels, kNaN);
  std::size_t cursor_a = 0, cursor_b = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double tc = grid[g];
    if (!window_in_log(tc, w, t_imu.front(), t_imu.back())) continue;
    const double a = std::max(tc - 0.5 * w, t_imu.front()), b = std::min(tc + 0.5 * w, t_imu.back());
    for (int k = 0; k < 3; ++k) {
      y(g, k) = interpolant_mean(t_imu, *acc[k], a, b);
      y(g, 3 + k) = (interp(t_imu, *gyro[k], b, cursor_b) - interp(t_imu, *gyro[k], a, cursor_a)) / w;
      y(g, 6 + k) = interpolant_mean(t_imu, gyro_minus_mocap[k], a, b);
    }
  }
  return y;
}

Eigen::MatrixXd equation_error_model(const Scenario& scenario, const EffectOverlay& extra,
                                     const io::FlightLog& log, const std::vector<double>& grid,
                                     std::uint64_t /*seed*/, const EquationErrorOptions& o) {
  const auto& t = need(log, "t");
  const char* command_names[10] = {"C1", "C2", "A1", "A2", "phi1", "phi2", "servo_cmd1", "servo_cmd2",
                                   "rotor_speed1", "rotor_speed2"};
  std::array<const std::vector<double>*, 10> cmd;
  for (int c = 0; c < 10; ++c) cmd[c] = &need(log, command_names[c]);
  // The cyclic command as a vector (A cos phi, A sin phi), so interpolation passes a phase flip
  // (SEA's phi is 0 or pi, the sign of the pitch demand) through zero amplitude.
  std::array<std::vector<double>, 2> cyc_c, cyc_s;
  for (int i = 0; i < 2; ++i) {
    cyc_c[i].resize(t.size());
    cyc_s[i].resize(t.size());
    for (std::size_t r = 0; r < t.size(); ++r) {
      cyc_c[i][r] = (*cmd[2 + i])[r] * std::cos((*cmd[4 + i])[r]);
      cyc_s[i][r] = (*cmd[2 + i])[r] * std::sin((*cmd[4 + i])[r]);
    }
  }
  const MocapTrajectory traj(log, o.mocap_half_width_s);

  Scenario s = scenario;
  s.effects = merge_overlays(s.effects, extra);
  ModelPtr model = scenario_model(s);
  const double gamma0_rad = [&] {
    const PluginConfig mc = scenario_mixer_config(model.get(), s);
    const auto it = mc.find("gamma0_deg");
    return it == mc.end() ? 0.0 : it->second * M_PI / 180;
  }();
  // Log time t corresponds to simulation time t + offset: the pre-roll comes first.
  const double offset = o.preroll_s - t.front();
  const FanWind fans = scenario_fans(s, offset);
  Simulation sim(std::move(model), s.name + " (equation error)");
  sim.set_wind(&fans);
  const mjModel* m = sim.model();
  mjData* d = sim.data();

  const int airframe = require_id(m, mjOBJ_BODY, "airframe");
  const int qadr = m->jnt_qposadr[m->body_jntadr[airframe]];
  const int dadr = m->jnt_dofadr[m->body_jntadr[airframe]];
  const int imu_site = require_id(m, mjOBJ_SITE, "imu");
  if (m->site_bodyid[imu_site] != airframe) throw std::runtime_error("equation error: the imu site is not on the airframe");
  const Eigen::Quaterniond q_BS(m->site_quat[4 * imu_site], m->site_quat[4 * imu_site + 1],
                                m->site_quat[4 * imu_site + 2], m->site_quat[4 * imu_site + 3]);
  const Eigen::Matrix3d R_SB = q_BS.normalized().toRotationMatrix().transpose();
  const int gyro_adr = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_gyro")];
  const int accel_adr = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_accel")];
  const ImuParams imu = imu_params_from_model(m);
  const auto rotors = find_rotors(m);
  if (rotors.size() != 2) throw std::runtime_error("equation error: the model must have 2 rotors");
  const int n_servos = std::min(2, sim.n_elevons());
  const EncoderParams encoder_params = encoder_params_from_model(m);
  std::array<Encoder, 2> encoders{Encoder(encoder_params), Encoder(encoder_params)};
  std::array<RotorAngleEstimator, 2> angle;
  RateTimer mixer_timer(o.mixer_rate_hz);
  const int airframe_root = m->body_rootid[airframe];

  const double dt = m->opt.timestep;
  const long preroll_steps = std::lround(o.preroll_s / dt);
  const long settle_steps = preroll_steps + std::lround(o.settle_s / dt);
  const long total_steps = preroll_steps + std::lround((t.back() - t.front()) / dt);
  // prefix(k, c): sum over steps < k of the channel's per-step value; column 9 counts contacts.
  Eigen::Matrix<double, Eigen::Dynamic, kChannels + 1, Eigen::RowMajor> prefix(total_steps + 1, kChannels + 1);
  prefix.row(0).setZero();

  // Start: the first pose at rest, rotors at the logged speed.
  for (int i = 0; i < 2; ++i) d->qvel[rotors[i].spin_dof] = rotors[i].spin_sign * (*cmd[8 + i]).front();
  std::size_t cursor = 0;
  for (long k = 0; k < total_steps; ++k) {
    const double tau = d->time;
    const bool preroll = k < preroll_steps;
    const double t_log = preroll ? t.front() : tau - offset;
    double p[3], v[3], q[4], w_B[3];
    traj.at(t_log, p, v, q, w_B);
    if (preroll) {
      std::fill(v, v + 3, 0.0);
      std::fill(w_B, w_B + 3, 0.0);
    }
    mju_copy3(d->qpos + qadr, p);
    mju_copy4(d->qpos + qadr + 3, q);
    mju_copy3(d->qvel + dadr, v);
    mju_copy3(d->qvel + dadr + 3, w_B);

    sim.step1();
    bool contact = false;
    for (int c = 0; c < d->ncon && !contact; ++c) {
      const bool a1 = m->body_rootid[m->geom_bodyid[d->contact[c].geom1]] == airframe_root;
      const bool a2 = m->body_rootid[m->geom_bodyid[d->contact[c].geom2]] == airframe_root;
      contact = a1 != a2;
    }
    // The flight software's order: encoders every step, then the mixer when due.
    for (int i = 0; i < 2; ++i) {
      EncoderReading r;
      if (encoders[i].update(rotors[i].spin_sign * d->qpos[rotors[i].spin_qpos], tau, r)) angle[i].on_reading(r);
    }
    const double t_cmd = t_log + o.command_row_lag_s;
    if (mixer_timer.due(tau)) {
      for (int i = 0; i < 2; ++i) {
        const double C = interp(t, *cmd[i], t_cmd, cursor);
        const double ac = interp(t, cyc_c[i], t_cmd, cursor), as = interp(t, cyc_s[i], t_cmd, cursor);
        const double A = std::hypot(ac, as);
        const CyclicCommand cc{C, A, std::atan2(as, ac), gamma0_rad};
        sim.set_throttle(i, A > 0 ? cyclic_throttle(cc, angle[i].angle_at(tau), rotors[i].spin_sign)
                                  : std::clamp(C, 0.0, 1.0));
      }
    }
    for (int j = 0; j < n_servos; ++j) sim.set_servo(j, interp(t, *cmd[6 + j], t_cmd, cursor));
    sim.apply_effects();
    sim.step2();

    const Eigen::Vector3d alpha_B(d->qacc + dadr + 3);
    if (!alpha_B.allFinite() || !Eigen::Vector3d(d->qacc + dadr).allFinite())
      throw std::runtime_error(s.name + ": equation error: non-finite airframe acceleration at t = " +
                               std::to_string(t_log));
    const Eigen::Vector3d alpha_S = R_SB * alpha_B;
    const Eigen::Vector3d w_S = R_SB * Eigen::Vector3d(w_B[0], w_B[1], w_B[2]);
    auto out = prefix.row(k + 1);
    out = prefix.row(k);
    for (int c = 0; c < 3; ++c) {
      out[c] += d->sensordata[accel_adr + c];
      out[3 + c] += alpha_S[c];
      out[6 + c] += d->sensordata[gyro_adr + c] + imu.gyro_offset_rad_s[c] - w_S[c];
    }
    out[kChannels] += contact ? 1.0 : 0.0;
  }

  Eigen::MatrixXd y = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(grid.size()), kChannels, kNaN);
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double tc = grid[g];
    if (!window_in_log(tc, o.window_s, t.front(), t.back())) continue;
    // Steps whose start lies in [t - w/2, t + w/2).
    const long a = static_cast<long>(std::ceil((tc - 0.5 * o.window_s + offset) / dt - 1e-6));
    const long b = std::min(total_steps, static_cast<long>(std::ceil((tc + 0.5 * o.window_s + offset) / dt - 1e-6)));
    if (a < settle_steps || b <= a) continue;
    if (prefix(b, kChannels) - prefix(a, kChannels) > 0) continue;
    for (int c = 0; c < kChannels; ++c) y(g, c) = (prefix(b, c) - prefix(a, c)) / static_cast<double>(b - a);
  }
  return y;
}

}  // namespace hongsim::gap
