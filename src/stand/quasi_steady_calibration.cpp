#include "stand/quasi_steady_calibration.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/quasi_steady_model.h"
#include "stand/parallel_jobs.h"

namespace hongsim {
namespace {

double wrap_deg(double a) { return std::remainder(a, 360.0); }

// Least squares c0 + c1 x + c2 x^2 through (x, y).
std::vector<double> fit_quadratic(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::MatrixXd A(x.size(), 3);
  Eigen::VectorXd b(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    A(i, 0) = 1;
    A(i, 1) = x[i];
    A(i, 2) = x[i] * x[i];
    b(i) = y[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return {c(0), c(1), c(2)};
}

double slope_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) { sxy += x[i] * y[i]; sxx += x[i] * x[i]; }
  return sxx > 0 ? sxy / sxx : 0;
}

// The still-air linearization with aerodynamics and motor at `throttle`: the collective
// lead-lag mode's time constant (the hover one if that throttle has none).
double lag_time_constant(const StandSweepResult& r, double throttle) {
  const std::vector<std::string> full{"mechanics", "aerodynamics", "motor"};
  double hover = 0;
  for (const RotorModes& lin : r.modes) {
    if (lin.with != full) continue;
    const RotorMode* mode = find_mode(lin, "lag_collective");
    if (!mode) continue;
    if (lin.throttle == throttle) return mode->time_constant_s;
    if (lin.throttle == r.hover_throttle) hover = mode->time_constant_s;
  }
  if (hover <= 0) throw std::runtime_error("stand: no collective lead-lag mode to set the quasi_steady rotor's lag");
  return hover;
}

struct Point { int throttle; double v_axial; };

}  // namespace

StandCyclic measure_stand_cyclic(StandRig& rig, double throttle, double v_axial, double spin_sign) {
  const StandMeasurement still = rig.measure({throttle, 0, 0, 0, v_axial});
  std::vector<double> a, moment;
  for (double amplitude : {0.05, 0.10}) {
    a.push_back(amplitude);
    moment.push_back(rig.measure({throttle, amplitude, 0, 0, v_axial}).moment_n_m);
  }
  std::vector<PhasePoint> phases;
  for (int i = 0; i < 4; ++i) phases.push_back({90.0 * i, rig.measure({throttle, 0.05, 90.0 * i, 0, v_axial})});
  return {slope_through_origin(a, moment), fit_phase(phases, spin_sign).gamma0_deg, still};
}

QuasiSteadyCalibration calibrate_quasi_steady(const StandSweepResult& r, const StandSweepOptions& o) {
  const std::filesystem::path mjcf = o.model.empty() ? bundled_model("test_stand.xml") : o.model;
  double radius = 0;
  {
    ModelPtr m = load_model(mjcf);
    for (const auto& ov : o.overlays) apply_overlay_file(m.get(), ov);
    radius = param(m.get(), "blade_element.tip_radius");
  }
  QuasiSteadyCalibration cal{};
  cal.timestep_s = kQuasiSteadyTimestep_s;
  cal.half_timestep_s = kQuasiSteadyTimestep_s / 2;
  QuasiSteadyRotorParams& p = cal.params;

  // Throttles in the order of speed (the tables' abscissa).
  std::vector<const ThrottleResult*> throttles;
  for (const ThrottleResult& t : r.throttles) throttles.push_back(&t);
  std::sort(throttles.begin(), throttles.end(), [](auto* a, auto* b) {
    return a->at_amplitude(0).speed_rad_s < b->at_amplitude(0).speed_rad_s;
  });
  const int n = static_cast<int>(throttles.size());

  // Maps over every throttle and inflow in still air (A = 0).
  std::vector<double> J, kT, kQ;
  for (const ThrottleResult* t : throttles)
    for (const InflowResult& f : t->inflow) {
      const double w = std::fabs(f.speed_rad_s);
      J.push_back(f.v_axial / (w * radius));
      kT.push_back(f.thrust_n / (w * w));
      kQ.push_back(std::fabs(f.shaft_torque_n_m) / (w * w));
    }
  p.thrust_coeff = fit_quadratic(J, kT);
  p.torque_coeff = fit_quadratic(J, kQ);

  // Per throttle: the moment's lag, thrust loss and torque rise with the moment.
  for (const ThrottleResult* t : throttles) {
    const StandMeasurement& still = t->at_amplitude(0);
    const double kT0 = still.thrust_n / (still.speed_rad_s * still.speed_rad_s);
    const double kQ0 = std::fabs(still.shaft_torque_n_m) / (still.speed_rad_s * still.speed_rad_s);
    std::vector<double> m2, dT, dQ;
    for (const AmplitudePoint& a : t->amplitude_sweep) {
      if (a.amplitude <= 0 || a.amplitude > o.linear_max_amplitude + 1e-12) continue;
      const double w2 = a.m.speed_rad_s * a.m.speed_rad_s;
      m2.push_back(a.m.moment_n_m * a.m.moment_n_m);
      dT.push_back(1 - a.m.thrust_n / w2 / kT0);
      dQ.push_back(std::fabs(a.m.shaft_torque_n_m) / w2 / kQ0 - 1);
    }
    p.speed_rad_s.push_back(std::fabs(still.speed_rad_s));
    p.cyclic_tau_s.push_back(lag_time_constant(r, t->throttle));
    p.thrust_loss_per_moment2.push_back(slope_through_origin(m2, dT));
    p.torque_rise_per_moment2.push_back(slope_through_origin(m2, dQ));
    p.cyclic_gain.push_back(1.0);
    p.cyclic_phase_deg.push_back(0.0);
  }
  p.mean_tau_s = 0.02;  // ~2 revolutions at hover: the mean must not carry the 1/rev part

  // The reduced rotor on the stand at a list of points, in parallel.
  auto measure = [&](const std::vector<Point>& points, double dt) {
    std::vector<StandCyclic> out(points.size());
    run_parallel(static_cast<int>(points.size()), o.threads, [&](int i) {
      ModelPtr m = load_quasi_steady_model(mjcf, p, dt);
      for (const auto& ov : o.overlays) apply_overlay_file(m.get(), ov);
      StandRig rig(std::move(m), o.rig);
      out[i] = measure_stand_cyclic(rig, throttles[points[i].throttle]->throttle, points[i].v_axial, r.spin_sign);
    });
    return out;
  };
  std::vector<Point> still_air;
  for (int i = 0; i < n; ++i) still_air.push_back({i, 0.0});
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<StandCyclic> got = measure(still_air, cal.timestep_s);
    for (int i = 0; i < n; ++i) {
      p.cyclic_gain[i] *= throttles[i]->k_a.slope / got[i].k_a;
      p.cyclic_phase_deg[i] = wrap_deg(p.cyclic_phase_deg[i] + throttles[i]->phase.gamma0_deg - got[i].gamma0_deg);
    }
  }
  std::vector<Point> in_inflow;
  std::vector<const InflowResult*> blade_inflow;
  for (int i = 0; i < n; ++i)
    for (const InflowResult& f : throttles[i]->inflow)
      if (f.v_axial != 0) {
        in_inflow.push_back({i, f.v_axial});
        blade_inflow.push_back(&f);
      }
  if (!in_inflow.empty()) {
    const std::vector<StandCyclic> got = measure(in_inflow, cal.timestep_s);
    std::vector<double> j, gain, phase;
    for (std::size_t k = 0; k < got.size(); ++k) {
      j.push_back(in_inflow[k].v_axial / (std::fabs(got[k].still.speed_rad_s) * radius));
      gain.push_back(blade_inflow[k]->k_a / got[k].k_a - 1);
      phase.push_back(wrap_deg(blade_inflow[k]->gamma0_deg - got[k].gamma0_deg));
    }
    p.cyclic_gain_per_J = slope_through_origin(j, gain);
    p.cyclic_phase_deg_per_J = slope_through_origin(j, phase);
  }

  // The check: every calibrated point, then still air at half the step.
  auto check = [&](const std::vector<Point>& points, double dt) {
    const std::vector<StandCyclic> got = measure(points, dt);
    std::vector<QuasiSteadyPoint> out;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const ThrottleResult& t = *throttles[points[k].throttle];
      const InflowResult* blade = nullptr;
      for (const InflowResult& f : t.inflow)
        if (f.v_axial == points[k].v_axial) blade = &f;
      const bool still = points[k].v_axial == 0;
      out.push_back({t.throttle, points[k].v_axial, blade->thrust_n, blade->speed_rad_s,
                     still ? t.k_a.slope : blade->k_a, still ? t.phase.gamma0_deg : blade->gamma0_deg,
                     got[k].still.thrust_n, got[k].still.speed_rad_s, got[k].k_a, got[k].gamma0_deg});
    }
    return out;
  };
  std::vector<Point> all = still_air;
  all.insert(all.end(), in_inflow.begin(), in_inflow.end());
  cal.check = check(all, cal.timestep_s);
  cal.check_half_dt = check(still_air, cal.half_timestep_s);
  return cal;
}

nlohmann::json quasi_steady_json(const QuasiSteadyCalibration& c) {
  auto points = [](const std::vector<QuasiSteadyPoint>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const QuasiSteadyPoint& q : v)
      out.push_back({{"throttle", q.throttle}, {"v_axial", q.v_axial_m_s},
                     {"blade_resolved", {{"thrust_N", q.thrust_blade_n}, {"speed_rad_s", q.speed_blade_rad_s},
                                         {"K_a_Nm", q.k_a_blade_n_m}, {"gamma0_deg", q.gamma0_blade_deg}}},
                     {"quasi_steady", {{"thrust_N", q.thrust_n}, {"speed_rad_s", q.speed_rad_s},
                                       {"K_a_Nm", q.k_a_n_m}, {"gamma0_deg", q.gamma0_deg}}}});
    return out;
  };
  return {{"timestep_s", c.timestep_s},
          {"params", quasi_steady_params_json(c.params)},
          {"check", points(c.check)},
          {"half_timestep_s", c.half_timestep_s},
          {"check_half_timestep", points(c.check_half_dt)}};
}

}  // namespace hongsim
