#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hongsim {
namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

double wrap_deg(double a) { return std::remainder(a, 360.0); }

std::vector<double> angle_error(const io::FlightLog& log, const std::string& name) {
  const auto& a = log.column(name);
  const auto& sp = log.column("sp_" + name);
  std::vector<double> e(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) e[i] = wrap_deg((a[i] - sp[i]) * kRad2Deg);
  return e;
}

std::vector<double> position_error(const io::FlightLog& log, char axis) {
  const std::string c(1, axis);
  const auto& p = log.column("pos_" + c);
  const auto& sp = log.column("sp_pos_" + c);
  std::vector<double> e(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) e[i] = p[i] - sp[i];
  return e;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + n, v.end());
  if (v.size() % 2) return v[n];
  const double hi = v[n];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + n));
}

}  // namespace

std::vector<double> metric_signal(const io::FlightLog& log, const std::string& s) {
  if (s == "x_err") return position_error(log, 'x');
  if (s == "y_err") return position_error(log, 'y');
  if (s == "z_err") return position_error(log, 'z');
  if (s == "pos_err_norm") {
    const auto x = position_error(log, 'x'), y = position_error(log, 'y'), z = position_error(log, 'z');
    std::vector<double> e(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) e[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
    return e;
  }
  if (s == "roll_err" || s == "pitch_err" || s == "yaw_err") return angle_error(log, s.substr(0, s.size() - 4));
  if (s == "roll" || s == "pitch" || s == "yaw") {
    std::vector<double> v = log.column(s);
    for (double& a : v) a *= kRad2Deg;
    return v;
  }
  if (s == "speed") {
    const auto &vx = log.column("vel_x"), &vy = log.column("vel_y"), &vz = log.column("vel_z");
    std::vector<double> v(vx.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    return v;
  }
  if (s == "pos_x" || s == "pos_y" || s == "pos_z" || s == "elevon_saturated" || s == "battery_a" ||
      s == "thrust_cmd")
    return log.column(s);
  throw std::runtime_error("unknown metric signal '" + s + "'");
}

double metric_value(const io::FlightLog& log, const MetricSpec& m) {
  const auto& t = log.column("t");
  const std::vector<double> all = metric_signal(log, m.signal);
  std::vector<double> v;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= m.from_s && t[i] <= m.to_s) v.push_back(all[i]);
  if (v.empty()) {
    if (!t.empty() && t.back() < m.from_s) return std::numeric_limits<double>::quiet_NaN();
    throw std::runtime_error("metric '" + m.id + "': no samples in its window");
  }
  if (m.stat == "final") return v.back();
  if (m.stat == "max") return *std::max_element(v.begin(), v.end());
  if (m.stat == "min") return *std::min_element(v.begin(), v.end());
  double sum = 0, sq = 0;
  for (double x : v) { sum += x; sq += x * x; }
  if (m.stat == "mean") return sum / v.size();
  if (m.stat == "rms") return std::sqrt(sq / v.size());
  for (double& x : v) x = std::fabs(x);
  if (m.stat == "max_abs") return *std::max_element(v.begin(), v.end());
  if (m.stat == "median_abs") return median(v);
  throw std::runtime_error("metric '" + m.id + "': unknown statistic '" + m.stat + "'");
}

std::vector<MetricResult> compute_metrics(const io::FlightLog& log, const std::vector<MetricSpec>& specs) {
  std::vector<MetricResult> out;
  for (const auto& m : specs) out.push_back({m.id, m.scale * metric_value(log, m)});
  return out;
}

}  // namespace hongsim
