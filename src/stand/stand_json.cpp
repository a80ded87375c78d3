#include <cmath>

#include "stand/quasi_steady_calibration.h"
#include "stand/stand_report.h"
#include "stand/stand_sweep.h"

namespace hongsim {

nlohmann::json stand_json(const StandSweepResult& r) {
  using nlohmann::json;
  auto measurement = [](const StandMeasurement& m) {
    return json{{"thrust_N", m.thrust_n}, {"inplane_force_N", m.inplane_force_n}, {"moment_Nm", m.moment_n_m},
                {"thrust_azimuth_deg", m.thrust_azimuth_deg}, {"shaft_torque_Nm", m.shaft_torque_n_m},
                {"speed_rad_s", m.speed_rad_s}, {"motor_current_A", m.motor_current_a},
                {"battery_current_A", m.battery_current_a}, {"hinge_peak_deg", m.hinge_peak_deg},
                {"hinge_swing_deg", m.hinge_swing_deg}};
  };
  json doc;
  doc["dt"] = r.dt;
  // The paper's hover current (12 A) is the whole aircraft: two rotors.
  doc["hover"] = {{"throttle", r.hover_throttle},
                  {"thrust_N", r.hover.thrust_n},
                  {"speed_rad_s", r.hover.speed_rad_s},
                  {"current_A", 2 * r.hover.battery_current_a},
                  {"current_A_per_rotor", r.hover.battery_current_a},
                  {"motor_current_A", r.hover.motor_current_a}};
  // Every mode of every linearization (rotor_modes.h), oscillatory ones first.
  json modes = json::array();
  for (const RotorModes& lin : r.modes)
    for (const RotorMode& m : lin.modes) {
      if (!std::isfinite(m.time_constant_s)) continue;  // neutral (the battery's charge)
      modes.push_back({{"name", m.name}, {"per_rev", m.per_rev}, {"damping", m.damping_ratio},
                       {"time_constant_s", m.time_constant_s}, {"with", lin.with}, {"throttle", lin.throttle},
                       {"speed_rad_s", lin.speed_rad_s}});
    }
  doc["modes"] = modes;
  const AnalyticLagModes& a = r.analytic_modes;
  doc["analytic_modes"] = {{"with", {"mechanics"}},
                           {"lag_collective_per_rev", a.collective.per_rev}, {"lag_collective_damping", a.collective.damping_ratio},
                           {"lag_differential_per_rev", a.differential.per_rev}, {"lag_differential_damping", a.differential.damping_ratio}};
  doc["max_thrust_N"] = r.full_throttle.thrust_n;
  const IncidenceResult& inc = r.incidence;
  doc["incidence"] = {{"throttle", inc.throttle},
                      {"speed_m_s", inc.speed_m_s},
                      {"incidence_deg", inc.incidence_deg},
                      {"K_a_Nm", inc.k_a},
                      {"gamma0_deg", inc.gamma0_deg},
                      {"K_a_axial_only_Nm", inc.k_a_axial},
                      {"gamma0_axial_only_deg", inc.gamma0_axial_deg},
                      {"hub_moment_at_A0_Nm", {inc.hub_moment_R_n_m[0], inc.hub_moment_R_n_m[1]}}};
  doc["max_thrust_current_A_per_rotor"] = r.full_throttle.battery_current_a;
  json throttles = json::array();
  for (const ThrottleResult& t : r.throttles) {
    const ThrottleSummary s = summarize(t, r.spin_sign);
    const StandMeasurement& still = t.at_amplitude(0);
    json inflow = json::array();
    for (const InflowResult& f : t.inflow)
      inflow.push_back({{"v_axial", f.v_axial}, {"K_a_Nm", f.k_a}, {"gamma0_deg", f.gamma0_deg},
                        {"thrust_N", f.thrust_n}, {"speed_rad_s", f.speed_rad_s},
                        {"shaft_torque_Nm", f.shaft_torque_n_m}});
    json amps = json::array(), phases = json::array();
    for (const auto& p : t.amplitude_sweep) {
      json j = measurement(p.m);
      j["A"] = p.amplitude;
      amps.push_back(j);
    }
    for (const auto& p : t.phase_sweep) {
      json j = measurement(p.m);
      j["phi_deg"] = p.phase_deg;
      phases.push_back(j);
    }
    throttles.push_back({{"throttle", t.throttle},
                         {"thrust_fraction_of_hover", t.thrust_fraction},
                         {"thrust_N", still.thrust_n},
                         {"speed_rad_s", still.speed_rad_s},
                         {"K_a_Nm", t.k_a.slope},
                         {"linear_r2", t.k_a.r2},
                         {"gamma0_deg", t.phase.gamma0_deg},
                         {"analytic_K_a_Nm", t.analytic.k_a_n_m},
                         {"analytic_gamma0_deg", t.analytic.gamma0_deg},
                         {"analytic_speed_rad_s", t.analytic.omega_rad_s},
                         {"analytic_thrust_N", t.analytic.thrust_n},
                         {"analytic_lag_collective_per_rev", t.analytic.collective.per_rev},
                         {"analytic_lag_collective_damping", t.analytic.collective.damping_ratio},
                         {"phase_tracking_rms_deg", t.phase.rms_deg},
                         {"thrust_change_at_A02", s.thrust_change_at_a02},
                         {"speed_droop_at_A02", s.speed_droop_at_a02},
                         {"roll_yaw_coupling", s.roll_yaw_coupling},
                         {"roll_coupling_at_A01", s.roll_coupling},
                         {"yaw_coupling_at_A01", s.yaw_coupling},
                         {"linear_limit_A", std::isfinite(s.linear_limit_amplitude)
                                                ? json(s.linear_limit_amplitude) : json(nullptr)},
                         {"inflow", inflow},
                         {"amplitude_sweep", amps},
                         {"phase_sweep", phases}});
  }
  doc["throttles"] = throttles;
  json conv = json::array();
  for (const auto& c : r.convergence)
    conv.push_back({{"dt", c.dt}, {"K_a_Nm", c.k_a}, {"gamma0_deg", c.gamma0_deg}});
  doc["convergence"] = conv;
  doc["converged_dt"] = r.converged_dt;
  doc["emergence"] = {{"moment_Nm_at_hover_A01", nullptr},
                      {"locked_hinges_moment_Nm", r.locked_hinges.moment_n_m},
                      {"zero_skew_moment_Nm", r.zero_skew.moment_n_m}};
  for (const ThrottleResult& t : r.throttles)
    if (std::fabs(t.thrust_fraction - 1.0) < 1e-9)
      doc["emergence"]["moment_Nm_at_hover_A01"] = t.at_amplitude(0.1).moment_n_m;
  if (r.quasi_steady) doc["quasi_steady"] = quasi_steady_json(*r.quasi_steady);
  return doc;
}

}  // namespace hongsim
