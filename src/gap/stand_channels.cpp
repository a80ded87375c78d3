#include "gap/stand_channels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hongsim::gap {
namespace {

constexpr double kFallbackHalfWindow_s = 0.125;  // a rotor too slow for two revolutions in the log
constexpr double kEdgeWindow_s = 0.03;           // grid margin: two revolutions down to ~420 rad/s

// Cumulative trapezoid integral of y over t, for window means in O(1).
struct Integral {
  const std::vector<double>& t;
  std::vector<double> F;
  Integral(const std::vector<double>& t_, const std::vector<double>& y) : t(t_), F(t_.size(), 0.0) {
    for (std::size_t i = 1; i < t.size(); ++i) F[i] = F[i - 1] + 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  }
  double at(double x) const {
    if (x <= t.front()) return F.front();
    if (x >= t.back()) return F.back();
    const std::size_t j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
    const double w = (x - t[j - 1]) / (t[j] - t[j - 1]);
    return F[j - 1] + w * (F[j] - F[j - 1]);
  }
  double mean(double a, double b) const {
    a = std::max(a, t.front());
    b = std::min(b, t.back());
    return b > a ? (at(b) - at(a)) / (b - a) : 0.0;
  }
};

// The row at or before x (inputs are steps: held, not interpolated).
std::size_t row_at(const std::vector<double>& t, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x + 1e-9);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
}

struct Window { double from, to; };

// Exactly two revolutions centred on each grid time, their length from the logged rotor speed
// around it: a mean over whole periods cancels the 1/rev and 2/rev content (a few tenths of a newton
// of rotating in-plane force from the lead-lag motion alone) whatever its phase. The length
// follows the speed smoothly, so a model's channels are smooth functions of its parameters (a
// window cut at the encoder's wraps jumped by a revolution when a parameter moved the rotor's
// phase, and finite differences saw the jump).
std::vector<Window> windows(const io::FlightLog& log, const std::vector<double>& grid) {
  const auto& t = log.column("t");
  const auto& speed = log.column("rotor_speed");
  const Integral speed_integral(t, speed);
  std::vector<Window> w(grid.size());
  std::size_t j = 0;
  for (std::size_t r = 0; r < grid.size(); ++r) {
    const double g = grid[r];
    while (j + 1 < t.size() && t[j + 1] <= g) ++j;
    double omega = std::fabs(speed[j]);
    if (j + 1 < t.size() && t[j + 1] > t[j])
      omega += (std::fabs(speed[j + 1]) - omega) * std::clamp((g - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
    // The speed over those two revolutions, not one reading: the estimate's jitter
    // (StandNoise::speed_sigma_rad_s) would jitter the length and leak the 1/rev ripple.
    if (omega > 0 && 2 * M_PI / omega < kFallbackHalfWindow_s)
      omega = std::fabs(speed_integral.mean(g - 2 * M_PI / omega, g + 2 * M_PI / omega));
    const double half = omega > 0 ? 2 * M_PI / omega : 1e300;  // two revolutions in all
    w[r] = half < kFallbackHalfWindow_s ? Window{g - half, g + half} : Window{g - kFallbackHalfWindow_s, g + kFallbackHalfWindow_s};
  }
  return w;
}

}  // namespace

const std::vector<ChannelInfo>& stand_channels() {
  // Coarse: the revolution means of thrust, speed and the electrics, which do not depend on the
  // rotor's phase. The in-plane channels carry the lead-lag transients, and so does the shaft
  // torque (the collective lag mode is the blades swinging against the hub).
  static const std::vector<ChannelInfo> channels = {
      {"force_x", "N"},          {"force_y", "N"},          {"force_z", "N", false, true},
      {"torque_x", "N m"},       {"torque_y", "N m"},       {"torque_z", "N m"},
      {"moment_along_command", "N m"}, {"moment_across_command", "N m"},
      {"vib_force_inplane", "N"},
      {"rotor_speed", "rad/s", false, true}, {"battery_v", "V", false, true}, {"battery_a", "A", false, true},
  };
  return channels;
}

int stand_channel_index(const std::string& name) {
  const auto& ch = stand_channels();
  for (std::size_t i = 0; i < ch.size(); ++i)
    if (ch[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("no stand channel '" + name + "'");
}

std::vector<double> stand_grid(const io::FlightLog& log, double rate_hz) {
  const auto& t = log.column("t");
  std::vector<double> grid;
  if (t.empty()) return grid;
  for (double g = t.front() + kEdgeWindow_s; g <= t.back() - kEdgeWindow_s + 1e-9; g += 1.0 / rate_hz) grid.push_back(g);
  return grid;
}

Eigen::MatrixXd stand_channel_matrix(const io::FlightLog& log, const std::vector<double>& grid) {
  const auto& t = log.column("t");
  const auto win = windows(log, grid);
  const auto& ch = stand_channels();
  Eigen::MatrixXd y(grid.size(), ch.size());
  auto fill_mean = [&](const std::string& name, const Integral& I) {
    const int c = stand_channel_index(name);
    for (std::size_t r = 0; r < grid.size(); ++r) y(r, c) = I.mean(win[r].from, win[r].to);
  };
  for (const char* name : {"force_z", "torque_x", "torque_y", "torque_z", "rotor_speed", "battery_v", "battery_a"})
    fill_mean(name, Integral(t, log.column(name)));
  const Integral fx(t, log.column("force_x")), fy(t, log.column("force_y"));
  fill_mean("force_x", fx);
  fill_mean("force_y", fy);

  // The moment resolved against the commanded direction phi - 90 deg at the grid time.
  const auto& phi = log.column("phi");
  const int tx = stand_channel_index("torque_x"), ty = stand_channel_index("torque_y");
  const int along = stand_channel_index("moment_along_command"), across = stand_channel_index("moment_across_command");
  for (std::size_t r = 0; r < grid.size(); ++r) {
    const double p = phi[row_at(t, grid[r])];
    y(r, along) = y(r, tx) * std::sin(p) - y(r, ty) * std::cos(p);
    y(r, across) = y(r, tx) * std::cos(p) + y(r, ty) * std::sin(p);
  }

  // Imbalance level: mean square of the in-plane force minus the square of its mean.
  const auto &fxs = log.column("force_x"), &fys = log.column("force_y");
  std::vector<double> sq(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) sq[i] = fxs[i] * fxs[i] + fys[i] * fys[i];
  const Integral isq(t, sq);
  const int vib = stand_channel_index("vib_force_inplane");
  for (std::size_t r = 0; r < grid.size(); ++r) {
    const double a = win[r].from, b = win[r].to;
    const double mx = fx.mean(a, b), my = fy.mean(a, b);
    y(r, vib) = std::sqrt(std::max(0.0, isq.mean(a, b) - mx * mx - my * my));
  }
  return y;
}

std::vector<Regressor> stand_regressors(const io::FlightLog& log, const std::vector<double>& grid) {
  const auto& t = log.column("t");
  const auto win = windows(log, grid);
  const Integral speed(t, log.column("rotor_speed"));
  std::vector<double> C(grid.size()), A(grid.size()), phi(grid.size()), w(grid.size());
  std::vector<double> c_rate(grid.size()), a_rate(grid.size());
  const auto &cs = log.column("C"), &as = log.column("A"), &ps = log.column("phi");
  for (std::size_t r = 0; r < grid.size(); ++r) {
    const std::size_t i = row_at(t, grid[r]);
    C[r] = cs[i];
    A[r] = as[i];
    phi[r] = ps[i];
    w[r] = speed.mean(win[r].from, win[r].to);
    // Rates of change over the last 0.1 s: a step's transient stays visible for that long.
    const std::size_t j = row_at(t, grid[r] - 0.1);
    const double span = std::max(t[i] - t[j], 1e-9);
    c_rate[r] = std::fabs(cs[i] - cs[j]) / span;
    a_rate[r] = std::fabs(as[i] - as[j]) / span;
  }
  return {
      {"throttle C", "1", C},
      {"cyclic amplitude A", "1", A},
      {"cyclic phase phi", "rad", phi},
      {"rotor speed", "rad/s", w},
      {"throttle rate |dC/dt| over 0.1 s", "1/s", c_rate},
      {"amplitude rate |dA/dt| over 0.1 s", "1/s", a_rate},
      {"time", "s", grid},
  };
}

}  // namespace hongsim::gap
