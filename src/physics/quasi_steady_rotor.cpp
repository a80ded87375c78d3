#include "physics/quasi_steady_rotor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/induced_inflow.h"
#include "physics/rotor_ground_effect.h"
#include "sim/params.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr const char* kPrefix = "quasi_steady_rotor.";

double poly(const std::vector<double>& c, double x) { return c[0] + x * (c[1] + x * c[2]); }

// Linear interpolation in a table over x (ascending), clamped at both ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto hi = std::upper_bound(x.begin(), x.end(), at) - x.begin();
  const double f = (at - x[hi - 1]) / (x[hi] - x[hi - 1]);
  return y[hi - 1] + f * (y[hi] - y[hi - 1]);
}

}  // namespace

QuasiSteadyRotorParams QuasiSteadyRotorParams::from_model(const mjModel* m) {
  return from_numerics([&](const std::string& name) { return param_vector(m, kPrefix + name); });
}

QuasiSteadyRotorParams QuasiSteadyRotorParams::from_numerics(
    const std::function<std::vector<double>(const std::string&)>& values) {
  auto vec = [&](const char* name, std::size_t size = 0) {
    std::vector<double> v = values(name);
    if (size > 0 && v.size() != size)
      throw std::runtime_error(std::string(kPrefix) + name + " needs " + std::to_string(size) + " values");
    return v;
  };
  auto scalar = [&](const char* name) { return vec(name, 1)[0]; };
  QuasiSteadyRotorParams p;
  p.thrust_coeff = vec("thrust_coeff", 3);
  p.torque_coeff = vec("torque_coeff", 3);
  p.speed_rad_s = vec("speed_rad_s");
  p.cyclic_gain = vec("cyclic_gain");
  p.cyclic_phase_deg = vec("cyclic_phase_deg");
  p.cyclic_tau_s = vec("cyclic_tau_s");
  p.thrust_loss_per_moment2 = vec("thrust_loss_per_moment2");
  p.torque_rise_per_moment2 = vec("torque_rise_per_moment2");
  p.cyclic_gain_per_J = scalar("cyclic_gain_per_J");
  p.cyclic_phase_deg_per_J = scalar("cyclic_phase_deg_per_J");
  p.mean_tau_s = scalar("mean_tau_s");
  const std::size_t n = p.speed_rad_s.size();
  for (const auto* t : {&p.cyclic_gain, &p.cyclic_phase_deg, &p.cyclic_tau_s, &p.thrust_loss_per_moment2,
                        &p.torque_rise_per_moment2})
    if (t->size() != n)
      throw std::runtime_error("quasi_steady_rotor: every table needs one value per speed_rad_s (" +
                               std::to_string(n) + ")");
  if (n == 0) throw std::runtime_error("quasi_steady_rotor.speed_rad_s is empty");
  for (std::size_t i = 1; i < n; ++i)
    if (!(p.speed_rad_s[i] > p.speed_rad_s[i - 1]))
      throw std::runtime_error("quasi_steady_rotor.speed_rad_s must increase");
  return p;
}

std::vector<std::pair<std::string, std::vector<double>>> QuasiSteadyRotorParams::numerics() const {
  const std::string p = kPrefix;
  return {{p + "enabled", {1}},
          {p + "thrust_coeff", thrust_coeff},
          {p + "torque_coeff", torque_coeff},
          {p + "speed_rad_s", speed_rad_s},
          {p + "cyclic_gain", cyclic_gain},
          {p + "cyclic_phase_deg", cyclic_phase_deg},
          {p + "cyclic_tau_s", cyclic_tau_s},
          {p + "thrust_loss_per_moment2", thrust_loss_per_moment2},
          {p + "torque_rise_per_moment2", torque_rise_per_moment2},
          {p + "cyclic_gain_per_J", {cyclic_gain_per_J}},
          {p + "cyclic_phase_deg_per_J", {cyclic_phase_deg_per_J}},
          {p + "mean_tau_s", {mean_tau_s}}};
}

QuasiSteadyRotor::QuasiSteadyRotor(const mjModel* m, StateLayout& layout)
    : RotorAero(find_rotors(m), param(m, "blade_element.tip_radius")),
      p_(QuasiSteadyRotorParams::from_model(m)),
      rho_(param(m, "air.density")),
      ground_on_(effect_enabled(m, "rotor_ground_effect")),
      min_height_ratio_(param(m, "rotor_ground_effect.min_height_ratio")) {
  if (rotors_.empty()) throw std::runtime_error("quasi_steady_rotor: model has no rotor1_hub");
  for (const RotorRef& r : rotors_)
    if (r.has_blades)
      throw std::runtime_error("quasi_steady_rotor: rotor" + std::to_string(r.index) +
                               " still has its blade bodies (load the model through sim/quasi_steady_model.h)");
  const double dt = m->opt.timestep;
  for (std::size_t i = 0; i < p_.speed_rad_s.size(); ++i)
    if (!(p_.cyclic_tau_s[i] > 2 * dt))
      throw std::runtime_error("quasi_steady_rotor.cyclic_tau_s must exceed two timesteps");
  if (!(p_.mean_tau_s > 2 * dt)) throw std::runtime_error("quasi_steady_rotor.mean_tau_s must exceed two timesteps");
  lift_factor_.assign(rotors_.size(), 1.0);
  if (has_param(m, "rotor_thrust_loss.fraction")) {
    const std::vector<double> loss = param_vector(m, "rotor_thrust_loss.fraction");
    if (loss.size() < rotors_.size())
      throw std::runtime_error("rotor_thrust_loss.fraction has " + std::to_string(loss.size()) +
                               " values but the model has " + std::to_string(rotors_.size()) + " rotors");
    for (std::size_t i = 0; i < rotors_.size(); ++i) lift_factor_[i] = 1.0 - loss[i];
  }
  const int n = static_cast<int>(rotors_.size());
  state_offset_ = layout.reserve("quasi_steady_rotor", kState * n);
  telemetry_offset_ = layout.reserve("quasi_steady_rotor.telemetry", RotorAeroTelemetry::kSize * n);
}

QuasiSteadyRotor::Tables QuasiSteadyRotor::at_speed(double omega) const {
  const auto& w = p_.speed_rad_s;
  return {interpolate(w, p_.cyclic_gain, omega), interpolate(w, p_.cyclic_phase_deg, omega) * kDeg,
          interpolate(w, p_.cyclic_tau_s, omega), interpolate(w, p_.thrust_loss_per_moment2, omega),
          interpolate(w, p_.torque_rise_per_moment2, omega)};
}

QuasiSteadyRotor::TorqueHarmonic QuasiSteadyRotor::torque_harmonic(const mjData* d, int rotor) const {
  const double* s = d->userdata + state_offset_ + kState * rotor;
  return {s[1], {s[2], s[3]}};
}

void QuasiSteadyRotor::reset(const mjModel*, mjData* d) const {
  std::fill(d->userdata + state_offset_, d->userdata + state_offset_ + kState * rotors_.size(), 0.0);
}

void QuasiSteadyRotor::step(const mjModel* m, mjData* d, const StepContext& ctx) const {
  const double dt = m->opt.timestep;
  for (std::size_t ir = 0; ir < rotors_.size(); ++ir) {
    const RotorRef& rotor = rotors_[ir];
    const double s = rotor.spin_sign;
    const double omega = d->qvel[rotor.spin_dof];  // positive in the rotor's drive direction
    double* state = d->userdata + state_offset_ + kState * ir;

    double R_WR[9], p_WR[3];
    rotor_frame_W(d, rotor, R_WR, p_WR);
    const double n_W[3] = {R_WR[2], R_WR[5], R_WR[8]};
    double v_hub_W[3], w_hub_W[3], wind_W[3], v_rel_W[3], v_edge_W[3];
    body_point_velocity_W(m, d, rotor.hub_body, p_WR, v_hub_W, w_hub_W);
    ctx.wind->velocity_W(p_WR, d->time, wind_W);
    mju_sub3(v_rel_W, wind_W, v_hub_W);
    const double v_along_n = mju_dot3(v_rel_W, n_W);
    mju_addScl3(v_edge_W, v_rel_W, n_W, -v_along_n);
    const double climb = -v_along_n;
    const double ground = (ground_on_ && n_W[2] > 0.2)
                              ? ground_effect_inflow_factor(p_WR[2] / n_W[2], radius_, min_height_ratio_)
                              : 1.0;

    // The 1/rev part of the motor torque against blade 1's azimuth in the rotor frame, s*angle:
    // an LMS harmonic estimator (mean and phasor), each a first-order lag of its own.
    const Tables tab = at_speed(std::fabs(omega));
    // The torque acts over the coming step: take the azimuth at its middle (the step's own
    // phase error, w dt / 2, is 16 deg at hover for a 1 ms step).
    const double azimuth = s * (d->qpos[rotor.spin_qpos] + 0.5 * dt * omega);
    const double c = std::cos(azimuth), sn = std::sin(azimuth);
    const double torque = d->ctrl[rotor.motor_actuator];
    const double error = torque - state[1] - (state[2] * c + state[3] * sn);
    state[1] += dt / p_.mean_tau_s * error;
    state[2] += dt / tab.tau_s * 2 * error * c;
    state[3] += dt / tab.tau_s * 2 * error * sn;

    // Ground effect removes induced velocity: for the blades that is an extra climb rate.
    const double v0 = state[0];
    const double tip_speed = std::max(std::fabs(omega) * radius_, 1.0);
    const double J = (climb - (1 - ground) * v0) / tip_speed;
    const double lift = lift_factor_[ir];
    const double gain = lift * tab.gain * (1 + p_.cyclic_gain_per_J * J);
    const double turn = s * (tab.phase_rad + p_.cyclic_phase_deg_per_J * J * kDeg);
    // The thrust first moment m1 (towards the side of the disc carrying more thrust: a true
    // vector, so the lag turns it with the spin on either rotor); the moment M = m1 x n is a
    // pseudo-vector, 90 deg behind it.
    const double ct = std::cos(turn), st = std::sin(turn);
    const double m1_R[2] = {gain * (ct * state[2] - st * state[3]), gain * (st * state[2] + ct * state[3])};
    const double M_R[2] = {m1_R[1], -m1_R[0]};
    const double moment2 = M_R[0] * M_R[0] + M_R[1] * M_R[1];
    const double w2 = omega * std::fabs(omega);
    const double thrust = lift * poly(p_.thrust_coeff, J) * w2 * (1 - tab.c_thrust * moment2);
    const double drag_torque = poly(p_.torque_coeff, J) * w2 * (1 + tab.c_torque * moment2);

    // Loads on the hub: thrust along n through the hub origin, the cyclic moment in the rotor
    // plane, the drag torque against the spin.
    double f_W[3], tau_W[3], arm[3], extra[3];
    mju_scl3(f_W, n_W, thrust);
    for (int k = 0; k < 3; ++k) tau_W[k] = R_WR[3 * k] * M_R[0] + R_WR[3 * k + 1] * M_R[1] - s * drag_torque * n_W[k];
    mju_sub3(arm, p_WR, d->xipos + 3 * rotor.hub_body);
    mju_cross(extra, arm, f_W);
    double* xfrc = d->xfrc_applied + 6 * rotor.hub_body;
    mju_addTo3(xfrc, f_W);
    mju_addTo3(xfrc + 3, tau_W);
    mju_addTo3(xfrc + 3, extra);

    RotorAirLoads loads{thrust, {m1_R[0], m1_R[1]}, climb, mju_norm3(v_edge_W)};
    InflowState inflow{v0, {0, 0}};
    advance_inflow(InflowModel::kUniform, rho_, radius_, omega, loads, dt, inflow);
    state[0] = inflow.v0_m_s;

    double* tel = telemetry_out(d, static_cast<int>(ir));
    tel[RotorAeroTelemetry::kThrust] = thrust;
    tel[RotorAeroTelemetry::kMoment1] = loads.moment1_R[0];
    tel[RotorAeroTelemetry::kMoment1 + 1] = loads.moment1_R[1];
    tel[RotorAeroTelemetry::kShaftTorque] = -s * drag_torque;
    tel[RotorAeroTelemetry::kInflowV0] = ground * v0;
    tel[RotorAeroTelemetry::kGroundFactor] = ground;
  }
}

}  // namespace hongsim
