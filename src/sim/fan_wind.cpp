#include "sim/fan_wind.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim {
namespace {

constexpr double kLn2 = 0.69314718055994530942;

void validate(FanJet& j, std::size_t index) {
  const double n = std::sqrt(j.direction_W[0] * j.direction_W[0] + j.direction_W[1] * j.direction_W[1] +
                             j.direction_W[2] * j.direction_W[2]);
  auto fail = [&](const std::string& what) {
    std::ostringstream os;
    os << "fan jet " << index << ": " << what;
    throw std::runtime_error(os.str());
  };
  if (!(n > 1e-9)) fail("direction must be a nonzero vector");
  for (double& c : j.direction_W) c /= n;
  if (!(j.exit_diameter_m > 0)) fail("exit_diameter_m must be > 0, got " + std::to_string(j.exit_diameter_m));
  if (!(j.exit_velocity_m_s >= 0)) fail("exit_velocity_m_s must be >= 0");
  if (!(j.core_length_diameters >= 0)) fail("core_length_diameters must be >= 0");
  if (!(j.spread_rate > 0)) fail("spread_rate must be > 0");
  if (!(j.ramp_s >= 0)) fail("ramp_s must be >= 0");
  if (!(j.t_off_s >= j.t_on_s)) fail("t_off_s must not be before t_on_s");
}

double ramp(double t, double t0, double width) {
  if (t <= t0) return 0.0;
  if (width <= 0 || t >= t0 + width) return 1.0;
  return (t - t0) / width;
}

}  // namespace

double fan_half_width(const FanJet& jet, double x_m) {
  const double core = jet.core_length_diameters * jet.exit_diameter_m;
  return 0.5 * jet.exit_diameter_m + jet.spread_rate * std::max(0.0, x_m - core);
}

double fan_centreline_ratio(const FanJet& jet, double x_m) {
  if (x_m <= 0) return 0.0;
  return 0.5 * jet.exit_diameter_m / fan_half_width(jet, x_m);
}

double fan_envelope(const FanJet& jet, double t_s) {
  return ramp(t_s, jet.t_on_s, jet.ramp_s) * (1.0 - ramp(t_s, jet.t_off_s, jet.ramp_s));
}

FanJet calibrated_fan_jet(std::array<double, 3> position_W, std::array<double, 3> direction_W,
                          double exit_diameter_m, double speed_m_s, double distance_m) {
  FanJet j;
  j.position_W = position_W;
  j.direction_W = direction_W;
  j.exit_diameter_m = exit_diameter_m;
  j.exit_velocity_m_s = 1.0;
  validate(j, 0);
  if (!(distance_m > 0)) throw std::runtime_error("calibrated_fan_jet: distance must be > 0");
  j.exit_velocity_m_s = speed_m_s / fan_centreline_ratio(j, distance_m);
  return j;
}

FanWind::FanWind(std::vector<FanJet> jets) {
  for (auto& j : jets) add(j);
}

void FanWind::add(FanJet jet) {
  validate(jet, jets_.size());
  jets_.push_back(jet);
}

void FanWind::velocity_W(const double p_W[3], double t, double v_W[3]) const {
  v_W[0] = v_W[1] = v_W[2] = 0.0;
  for (const FanJet& j : jets_) {
    const double on = fan_envelope(j, t);
    if (on <= 0) continue;
    const double* e = j.direction_W.data();
    const double r[3] = {p_W[0] - j.position_W[0], p_W[1] - j.position_W[1], p_W[2] - j.position_W[2]};
    const double x = r[0] * e[0] + r[1] * e[1] + r[2] * e[2];
    if (x <= 0) continue;
    const double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - x * x;
    const double b = fan_half_width(j, x);
    const double z = kLn2 * std::max(rr, 0.0) / (b * b);
    if (z > 30) continue;  // < 1e-13 of the centreline speed
    const double u = on * j.exit_velocity_m_s * (0.5 * j.exit_diameter_m / b) * std::exp(-z);
    v_W[0] += u * e[0];
    v_W[1] += u * e[1];
    v_W[2] += u * e[2];
  }
}

}  // namespace hongsim
