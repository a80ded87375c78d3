#include "physics/motor_esc.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hongsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void reject(const char* name, double value, const char* range) {
  std::ostringstream msg;
  msg.precision(10);
  msg << "MotorEscParams: " << name << " = " << value << " is out of range; allowed " << range;
  throw std::invalid_argument(msg.str());
}

void require_positive(const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) reject(name, v, "(0, inf)");
}

void require_non_negative(const char* name, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) reject(name, v, "[0, inf)");
}

}  // namespace

void MotorEscParams::validate() const {
  require_positive("kv_rpm_per_v", kv_rpm_per_v);
  require_positive("resistance_ohm", resistance_ohm);
  require_non_negative("inductance_h", inductance_h);
  require_non_negative("no_load_current_a", no_load_current_a);
  require_positive("current_limit_a", current_limit_a);
  require_non_negative("latency_s", latency_s);
  // A limit at or below I0 would leave no torque to accelerate the rotor.
  if (!(no_load_current_a < current_limit_a)) {
    std::ostringstream range;
    range << "[0, current_limit_a = " << current_limit_a << ")";
    reject("no_load_current_a", no_load_current_a, range.str().c_str());
  }
}

double MotorEscParams::back_emf_v_s_per_rad() const { return 60.0 / (2.0 * kPi * kv_rpm_per_v); }

MotorEscOutput motor_esc_step(const MotorEscParams& p, MotorState& s, double throttle,
                              double v_bus_v, double omega_rad_s, double dt) {
  const double u = std::clamp(throttle, 0.0, 1.0);
  const double k_e = p.back_emf_v_s_per_rad();
  // Steady current for the inputs held over this step; the RL circuit relaxes to it with
  // time constant L/R. exp(-inf) = 0 covers L = 0 (quasi-static electrics).
  const double i_ss_a = (u * v_bus_v - k_e * omega_rad_s) / p.resistance_ohm;
  const double decay =
      p.inductance_h > 0.0 ? std::exp(-p.resistance_ohm * dt / p.inductance_h) : 0.0;
  double i_a = i_ss_a + (s.current_a - i_ss_a) * decay;
  // ESC current limiting (symmetric: the limit also bounds braking current).
  i_a = std::clamp(i_a, -p.current_limit_a, p.current_limit_a);
  s.current_a = i_a;

  const double friction_a =
      p.no_load_current_a * std::tanh(omega_rad_s / kMotorFrictionSmoothing_rad_s);
  return MotorEscOutput{k_e * (i_a - friction_a), u * i_a, i_a};
}

double motor_steady_speed(const MotorEscParams& p, double throttle, double v_bus_v,
                          double load_k_q) {
  const double u = std::clamp(throttle, 0.0, 1.0);
  const double k = p.back_emf_v_s_per_rad();  // K_e = K_t
  const double r = p.resistance_ohm;
  // k_Q ω² + (K_t K_e / R) ω − K_t (U V / R − I0) = 0
  const double a = std::max(load_k_q, 0.0);
  const double b = k * k / r;
  const double c = k * (u * v_bus_v / r - p.no_load_current_a);
  if (c <= 0.0) return 0.0;
  // Positive root in the form 2c/(b + sqrt(b² + 4ac)): no cancellation, valid for a = 0.
  const double omega = 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));
  const double i_a = (u * v_bus_v - k * omega) / r;
  if (i_a <= p.current_limit_a || a == 0.0) return omega;
  // Current-limited: K_t (I_lim − I0) = k_Q ω².
  return std::sqrt(k * (p.current_limit_a - p.no_load_current_a) / a);
}

double motor_steady_current(const MotorEscParams& p, double throttle, double v_bus_v,
                            double load_k_q) {
  const double u = std::clamp(throttle, 0.0, 1.0);
  const double omega = motor_steady_speed(p, u, v_bus_v, load_k_q);
  const double i_a = (u * v_bus_v - p.back_emf_v_s_per_rad() * omega) / p.resistance_ohm;
  return std::clamp(i_a, -p.current_limit_a, p.current_limit_a);
}

}  // namespace hongsim
