#include "stand/stand_sweep.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/rotor_geometry.h"
#include "sim/model_variant.h"
#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/progress.h"
#include "stand/parallel_jobs.h"
#include "stand/quasi_steady_calibration.h"
#include "stand/rotor_design.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;

double wrap_deg(double a) { return std::remainder(a, 360.0); }

ModelPtr stand_model(const StandSweepOptions& o, double dt = 0) {
  ModelPtr m = load_model_with_overlays(o.model.empty() ? bundled_model("test_stand.xml") : o.model, [&](mjModel* model) {
    for (const auto& ov : o.overlays) apply_overlay_file(model, ov);
  });
  if (dt > 0) m->opt.timestep = dt;
  return m;
}

std::vector<PhasePoint> phase_points(StandRig& rig, double throttle, double amplitude, int n, double v_axial,
                                     Progress& progress, double v_inplane = 0) {
  std::vector<PhasePoint> out;
  for (int i = 0; i < n; ++i) {
    const double phi = 360.0 * i / n;
    out.push_back({phi, rig.measure({throttle, amplitude, phi, 0, v_axial, v_inplane})});
    progress.advance();
  }
  return out;
}

LinearFit fit_amplitudes(const std::vector<AmplitudePoint>& pts, double max_a) {
  std::vector<double> x, y;
  for (const auto& p : pts)
    if (p.amplitude <= max_a + 1e-12) { x.push_back(p.amplitude); y.push_back(p.m.moment_n_m); }
  return fit_through_origin(x, y);
}

// K_a and gamma0 in an inflow from the inflow amplitudes at phi = 0 and a short phase sweep,
// each moment taken relative to the A = 0 one (at incidence the hub carries an uncommanded
// moment; in axial inflow it is zero).
struct CyclicFit { double k_a, gamma0_deg; StandMeasurement still; };
CyclicFit fit_cyclic(StandRig& rig, const StandSweepOptions& o, double throttle, double v_axial, double v_inplane,
                     double spin_sign, Progress& progress) {
  const StandMeasurement still = rig.measure({throttle, 0, 0, 0, v_axial, v_inplane});
  progress.advance();
  auto relative = [&](StandMeasurement m) {
    m.moment_R_n_m[0] -= still.moment_R_n_m[0];
    m.moment_R_n_m[1] -= still.moment_R_n_m[1];
    m.moment_n_m = std::hypot(m.moment_R_n_m[0], m.moment_R_n_m[1]);
    m.thrust_azimuth_deg = std::atan2(m.moment_R_n_m[0], -m.moment_R_n_m[1]) / kDeg;
    return m;
  };
  std::vector<AmplitudePoint> amps;
  for (double a : o.inflow_amplitudes) {
    amps.push_back({a, relative(rig.measure({throttle, a, 0, 0, v_axial, v_inplane}))});
    progress.advance();
  }
  std::vector<PhasePoint> phases =
      phase_points(rig, throttle, o.phase_amplitude, o.inflow_phases, v_axial, progress, v_inplane);
  for (PhasePoint& p : phases) p.m = relative(p.m);
  return {fit_amplitudes(amps, 1.0).slope, fit_phase(phases, spin_sign).gamma0_deg, still};
}

}  // namespace

LinearFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  double sxy = 0, sxx = 0, mean = 0;
  for (std::size_t i = 0; i < x.size(); ++i) { sxy += x[i] * y[i]; sxx += x[i] * x[i]; mean += y[i]; }
  mean /= static_cast<double>(y.size());
  const double k = sxx > 0 ? sxy / sxx : 0;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ss_res += (y[i] - k * x[i]) * (y[i] - k * x[i]);
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  return {k, ss_tot > 0 ? 1 - ss_res / ss_tot : 1.0};
}

PhaseFit fit_phase(const std::vector<PhasePoint>& points, double spin_sign) {
  double c = 0, s = 0;
  for (const auto& p : points) {
    const double delay = spin_sign * (p.m.thrust_azimuth_deg - p.phase_deg) * kDeg;
    c += std::cos(delay);
    s += std::sin(delay);
  }
  const double gamma0 = std::atan2(s, c) / kDeg;
  double sq = 0;
  for (const auto& p : points) {
    const double e = wrap_deg(spin_sign * (p.m.thrust_azimuth_deg - p.phase_deg) - gamma0);
    sq += e * e;
  }
  return {gamma0, std::sqrt(sq / static_cast<double>(points.size()))};
}

const StandMeasurement& ThrottleResult::at_amplitude(double a) const {
  for (const auto& p : amplitude_sweep)
    if (std::fabs(p.amplitude - a) < 1e-9) return p.m;
  throw std::runtime_error("stand: amplitude " + std::to_string(a) + " was not swept");
}

double find_throttle_for_thrust(StandRig& rig, double thrust_n) {
  double c = 0.55 * std::sqrt(thrust_n / 11.0);
  for (int it = 0; it < 8; ++it) {
    const StandMeasurement m = rig.measure({c, 0, 0, 0, 0});
    if (std::fabs(m.thrust_n - thrust_n) < 1e-3 * thrust_n) break;
    c = std::clamp(c * std::sqrt(thrust_n / std::max(m.thrust_n, 0.1)), 0.05, 1.0);
  }
  return c;
}

const RotorMode* find_mode(const RotorModes& modes, const std::string& name) {
  for (const RotorMode& m : modes.modes)
    if (m.name == name) return &m;
  return nullptr;
}

const RotorModes& hover_modes(const StandSweepResult& r) {
  if (r.modes.empty()) throw std::logic_error("stand sweep: no modes");
  return r.modes.front();
}

StandSweepResult run_stand_sweep(const StandSweepOptions& o) {
  StandSweepResult r{};
  {
    ModelPtr m = stand_model(o);
    r.dt = m->opt.timestep;
    r.spin_sign = find_rotors(m.get()).at(0).spin_sign;
  }
  const int n_fractions = static_cast<int>(o.thrust_fractions.size());
  const int per_cyclic_fit = 1 + static_cast<int>(o.inflow_amplitudes.size()) + o.inflow_phases;
  const int per_throttle = static_cast<int>(o.amplitudes.size()) + o.n_phases +
                           static_cast<int>(o.inflows_m_s.size() - 1) * per_cyclic_fit;
  const int total = n_fractions * (4 + per_throttle) +
                    static_cast<int>(o.convergence_dts.size()) * 6 + 5 + 2 * per_cyclic_fit;
  Progress progress("hongsim stand", total, o.quiet);

  // 1. Nominal throttles for each thrust level.
  r.throttles.resize(n_fractions);
  run_parallel(n_fractions, o.threads, [&](int i) {
    StandRig rig(stand_model(o), o.rig);
    r.throttles[i].thrust_fraction = o.thrust_fractions[i];
    r.throttles[i].throttle = find_throttle_for_thrust(rig, o.thrust_fractions[i] * o.hover_thrust_n);
    progress.advance(4);
  });
  double hover_throttle = 0;
  for (const auto& t : r.throttles)
    if (std::fabs(t.thrust_fraction - 1.0) < 1e-9) hover_throttle = t.throttle;
  if (hover_throttle == 0) throw std::runtime_error("stand: thrust_fractions must include 1.0 (hover)");
  r.hover_throttle = hover_throttle;

  // 2. Sweeps, one job per (throttle, inflow), plus the studies.
  const int n_inflow = static_cast<int>(o.inflows_m_s.size());
  const int n_sweep_jobs = n_fractions * n_inflow;
  const int n_dt = static_cast<int>(o.convergence_dts.size());
  r.convergence.resize(n_dt);
  for (auto& t : r.throttles) t.inflow.resize(n_inflow);
  run_parallel(n_sweep_jobs + n_dt + 4, o.threads, [&](int job) {
    if (job < n_sweep_jobs) {
      ThrottleResult& tr = r.throttles[job / n_inflow];
      const double v = o.inflows_m_s[job % n_inflow];
      StandRig rig(stand_model(o), o.rig);
      if (v == 0) {
        for (double a : o.amplitudes) {
          tr.amplitude_sweep.push_back({a, rig.measure({tr.throttle, a, 0, 0, 0})});
          progress.advance();
        }
        tr.phase_sweep = phase_points(rig, tr.throttle, o.phase_amplitude, o.n_phases, 0, progress);
        tr.k_a = fit_amplitudes(tr.amplitude_sweep, o.linear_max_amplitude);
        tr.phase = fit_phase(tr.phase_sweep, r.spin_sign);
        const StandMeasurement& still = tr.at_amplitude(0);
        tr.inflow[job % n_inflow] = {0, tr.k_a.slope, tr.phase.gamma0_deg, still.thrust_n, still.speed_rad_s,
                                      still.shaft_torque_n_m};
      } else {
        const CyclicFit f = fit_cyclic(rig, o, tr.throttle, v, 0, r.spin_sign, progress);
        tr.inflow[job % n_inflow] = {v, f.k_a, f.gamma0_deg, f.still.thrust_n, f.still.speed_rad_s,
                                      f.still.shaft_torque_n_m};
      }
    } else if (job < n_sweep_jobs + n_dt) {
      const double dt = o.convergence_dts[job - n_sweep_jobs];
      StandRig rig(stand_model(o, dt), o.rig);
      std::vector<AmplitudePoint> amps;
      for (double a : {0.05, 0.10}) {
        amps.push_back({a, rig.measure({hover_throttle, a, 0, 0, 0})});
        progress.advance();
      }
      const auto phases = phase_points(rig, hover_throttle, o.phase_amplitude, 4, 0, progress);
      r.convergence[job - n_sweep_jobs] = {dt, fit_amplitudes(amps, 1.0).slope,
                                           fit_phase(phases, r.spin_sign).gamma0_deg};
    } else if (job == n_sweep_jobs + n_dt) {
      // Hover first (hover_modes), then the other throttles, then the hover variants: the
      // mechanics alone, the motor replaced by its steady torque, the hinges' dry friction.
      RotorModesOptions smooth;
      smooth.hinge_friction = false;
      r.modes.push_back(rotor_modes(stand_model(o), hover_throttle, 0, smooth));
      for (const auto& t : r.throttles)
        if (t.throttle != hover_throttle) r.modes.push_back(rotor_modes(stand_model(o), t.throttle, 0, smooth));
      RotorModesOptions mechanics = smooth;
      mechanics.aerodynamics = mechanics.motor = false;
      r.modes.push_back(rotor_modes(stand_model(o), hover_throttle, r.modes.front().speed_rad_s, mechanics));
      {
        ModelPtr m = stand_model(o);
        r.analytic_modes = analytic_lag_modes(analytic_rotor_from_model(m.get(), find_rotors(m.get()).at(0)),
                                              r.modes.front().speed_rad_s);
        for (auto& t : r.throttles) t.analytic = analytic_cyclic(m.get(), t.throttle);
      }
      RotorModesOptions torque_source = smooth;
      torque_source.motor = false;
      torque_source.drive_torque_n_m = r.modes.front().drive_torque_n_m;
      r.modes.push_back(rotor_modes(stand_model(o), hover_throttle, r.modes.front().speed_rad_s, torque_source));
      r.modes.push_back(rotor_modes(stand_model(o), hover_throttle, 0, RotorModesOptions{}));
      StandRig rig(stand_model(o), o.rig);
      r.hover = rig.measure({hover_throttle, 0, 0, 0, 0});
      r.full_throttle = rig.measure({1.0, 0, 0, 0, 0});
      progress.advance(3);
    } else if (job == n_sweep_jobs + n_dt + 1) {
      ModelPtr m = stand_model(o);
      lock_blade_hinges(m.get());
      StandRig rig(std::move(m), o.rig);
      r.locked_hinges = rig.measure({hover_throttle, 0.1, 0, 0, 0});
      progress.advance();
    } else if (job == n_sweep_jobs + n_dt + 3) {
      IncidenceResult& inc = r.incidence;
      inc.throttle = r.throttles.back().throttle;
      inc.speed_m_s = o.incidence_speed_m_s;
      inc.incidence_deg = o.incidence_deg;
      const double v_axial = o.incidence_speed_m_s * std::cos(o.incidence_deg * kDeg);
      const double v_inplane = o.incidence_speed_m_s * std::sin(o.incidence_deg * kDeg);
      StandRig rig(stand_model(o), o.rig);
      const CyclicFit at = fit_cyclic(rig, o, inc.throttle, v_axial, v_inplane, r.spin_sign, progress);
      const CyclicFit axial = fit_cyclic(rig, o, inc.throttle, v_axial, 0, r.spin_sign, progress);
      inc.k_a = at.k_a;
      inc.gamma0_deg = at.gamma0_deg;
      inc.k_a_axial = axial.k_a;
      inc.gamma0_axial_deg = axial.gamma0_deg;
      inc.hub_moment_R_n_m[0] = at.still.moment_R_n_m[0];
      inc.hub_moment_R_n_m[1] = at.still.moment_R_n_m[1];
    } else {
      ModelPtr m = stand_model(o);
      set_hinge_skew(m.get(), 0);
      StandRig rig(std::move(m), o.rig);
      r.zero_skew = rig.measure({hover_throttle, 0.1, 0, 0, 0});
      progress.advance();
    }
  });

  // 3. The converged dt: the largest whose result is within 2 % / 2 deg of the half-dt one.
  r.converged_dt = 0;
  for (const auto& c : r.convergence) {
    for (const auto& half : r.convergence) {
      if (std::fabs(half.dt - c.dt / 2) > 1e-12) continue;
      const bool ok = std::fabs(c.k_a - half.k_a) <= 0.02 * std::fabs(half.k_a) &&
                      std::fabs(wrap_deg(c.gamma0_deg - half.gamma0_deg)) <= 2.0;
      if (ok && c.dt > r.converged_dt) r.converged_dt = c.dt;
    }
  }
  if (o.quasi_steady) r.quasi_steady = std::make_shared<const QuasiSteadyCalibration>(calibrate_quasi_steady(r, o));
  return r;
}

}  // namespace hongsim
