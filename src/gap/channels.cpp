#include "gap/channels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hongsim::gap {
namespace {

// The rotors' once-per-revolution ripple (90 rev/s in hover: with the cyclic at A = 0.05,
// +-20 rad/s on the encoder's speed estimate, +-5 A on the current) is sampled by the log with
// the rotor's phase, which no model reproduces sample by sample; compared as sampled it parts a
// record from a model at the right parameters by 15x the floor (docs/gap.md, session 10). Every
// channel is therefore split at the same 50 ms, 4.5 revolutions in hover: its level, the running
// mean, compared sample by sample, and for the accelerometer its vibration level, the RMS about
// that mean over 250 ms.
constexpr double kRippleAverage_s = 0.05, kVibWindow_s = 0.25;

std::vector<double> running_mean(const std::vector<double>& x, int half) {
  std::vector<double> prefix(x.size() + 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> out(x.size());
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - half), b = std::min(n, i + half + 1);
    out[i] = (prefix[b] - prefix[a]) / (b - a);
  }
  return out;
}

// Half-width in samples of a centred window of `seconds` on the log's mean sample period.
int half_window(const io::FlightLog& log, double seconds) {
  const auto& t = log.column("t");
  const double dt = t.size() > 1 ? (t.back() - t.front()) / (t.size() - 1) : 1.0;
  return std::max(1, static_cast<int>(std::lround(seconds / dt / 2)));
}

std::vector<double> vibration_level(const io::FlightLog& log, const std::string& acc) {
  const auto& a = log.column(acc);
  const auto mean = running_mean(a, half_window(log, kRippleAverage_s));
  std::vector<double> sq(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) sq[i] = (a[i] - mean[i]) * (a[i] - mean[i]);
  auto level = running_mean(sq, half_window(log, kVibWindow_s));
  for (double& v : level) v = std::sqrt(v);
  return level;
}

// Linear interpolation of (t, y) at `grid` (t increasing); held at the ends.
std::vector<double> interpolate(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& grid) {
  std::vector<double> out(grid.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double g = grid[i];
    while (j + 1 < t.size() && t[j + 1] <= g) ++j;
    if (j + 1 >= t.size() || g <= t[j]) {
      out[i] = y[std::min(j, y.size() - 1)];
    } else {
      const double w = (g - t[j]) / (t[j + 1] - t[j]);
      out[i] = y[j] + w * (y[j + 1] - y[j]);
    }
  }
  return out;
}

std::vector<double> signal(const io::FlightLog& log, const ChannelInfo& ch) {
  if (ch.name.rfind("vib_", 0) == 0) return vibration_level(log, "acc_" + ch.name.substr(4));
  std::vector<double> a = log.column(ch.name);
  // Unwrapped, so neither the mean nor the interpolation crosses the +-pi seam.
  if (ch.angle)
    for (std::size_t i = 1; i < a.size(); ++i) a[i] = a[i - 1] + std::remainder(a[i] - a[i - 1], 2 * M_PI);
  return running_mean(a, half_window(log, kRippleAverage_s));
}

}  // namespace

const std::vector<ChannelInfo>& residual_channels() {
  static const std::vector<ChannelInfo> channels = {
      {"pos_x", "m"}, {"pos_y", "m"}, {"pos_z", "m"},
      {"vel_x", "m/s"}, {"vel_y", "m/s"}, {"vel_z", "m/s"},
      {"roll", "rad", true}, {"pitch", "rad", true}, {"yaw", "rad", true},
      {"rate_x", "rad/s"}, {"rate_y", "rad/s"}, {"rate_z", "rad/s"},
      {"acc_x", "m/s^2"}, {"acc_y", "m/s^2"}, {"acc_z", "m/s^2"},
      {"vib_x", "m/s^2"}, {"vib_y", "m/s^2"}, {"vib_z", "m/s^2"},
      {"thrust_cmd", "N"}, {"tau_cmd_x", "N m"}, {"tau_cmd_y", "N m"}, {"tau_cmd_z", "N m"},
      {"U1", "1"}, {"U2", "1"}, {"A1", "1"},
      {"rotor_speed1", "rad/s"}, {"rotor_speed2", "rad/s"},
      {"servo_cmd1", "rad"}, {"servo_cmd2", "rad"},
      {"battery_v", "V"}, {"battery_a", "A"},
  };
  return channels;
}

int channel_index(const std::string& name) {
  const auto& ch = residual_channels();
  for (std::size_t i = 0; i < ch.size(); ++i)
    if (ch[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("no residual channel '" + name + "'");
}

Eigen::MatrixXd channel_matrix(const io::FlightLog& log, const std::vector<double>& grid) {
  const auto& ch = residual_channels();
  Eigen::MatrixXd y(grid.size(), ch.size());
  const auto& t = log.column("t");
  for (std::size_t c = 0; c < ch.size(); ++c) {
    const auto v = interpolate(t, signal(log, ch[c]), grid);
    for (std::size_t r = 0; r < grid.size(); ++r) y(r, c) = v[r];
  }
  return y;
}

Eigen::MatrixXd channel_residual(const Eigen::MatrixXd& measured, const Eigen::MatrixXd& model) {
  Eigen::MatrixXd r = measured - model;
  const auto& ch = residual_channels();
  for (std::size_t c = 0; c < ch.size(); ++c)
    if (ch[c].angle)
      for (Eigen::Index i = 0; i < r.rows(); ++i) r(i, c) = std::remainder(r(i, c), 2 * M_PI);
  return r;
}

std::vector<double> comparison_grid(const io::FlightLog& measured, double from_s, double rate_hz) {
  const auto& t = measured.column("t");
  std::vector<double> grid;
  double next = -1e300;
  for (double ti : t) {
    if (ti < from_s - 1e-9 || ti < next - 1e-9) continue;
    grid.push_back(ti);
    next = ti + 1.0 / rate_hz;
  }
  return grid;
}

std::vector<Regressor> regime_regressors(const io::FlightLog& m, const std::vector<double>& grid) {
  const auto& t = m.column("t");
  auto on_grid = [&](const std::vector<double>& v) { return interpolate(t, v, grid); };
  const std::size_t n = m.rows();
  std::vector<double> speed(n), throttle(n), elevon(n), rotor(n), thrust_rate(n, 0.0);
  const auto &vx = m.column("vel_x"), &vy = m.column("vel_y"), &vz = m.column("vel_z");
  const auto &u1 = m.column("U1"), &u2 = m.column("U2");
  const auto &s1 = m.column("servo_cmd1"), &s2 = m.column("servo_cmd2");
  const auto &w1 = m.column("rotor_speed1"), &w2 = m.column("rotor_speed2");
  const auto& thr = m.column("thrust_cmd");
  for (std::size_t i = 0; i < n; ++i) {
    speed[i] = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    throttle[i] = 0.5 * (u1[i] + u2[i]);
    elevon[i] = 0.5 * (std::fabs(s1[i]) + std::fabs(s2[i]));
    rotor[i] = 0.5 * (w1[i] + w2[i]);
    if (i > 0 && t[i] > t[i - 1]) thrust_rate[i] = std::fabs(thr[i] - thr[i - 1]) / (t[i] - t[i - 1]);
  }
  // Height above the lowest point of the flight: the floor for a ground start.
  std::vector<double> height = m.column("pos_z");
  const double floor_z = *std::min_element(height.begin(), height.end());
  for (double& h : height) h -= floor_z;
  return {
      {"height above the flight's lowest point", "m", on_grid(height)},
      {"speed (ground, mocap)", "m/s", on_grid(speed)},
      {"mean throttle U", "1", on_grid(throttle)},
      {"elevon command |delta|", "rad", on_grid(elevon)},
      {"cyclic amplitude A1", "1", on_grid(m.column("A1"))},
      {"rotor speed", "rad/s", on_grid(rotor)},
      {"thrust command rate", "N/s", on_grid(running_mean(thrust_rate, 5))},
      {"time", "s", grid},
  };
}

}  // namespace hongsim::gap
