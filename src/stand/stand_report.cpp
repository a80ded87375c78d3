#include "stand/stand_report.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "io/atomic_file.h"
#include "io/json_file.h"
#include "io/plot.h"
#include "stand/quasi_steady_calibration.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::setprecision(digits) << std::fixed << v;
  return os.str();
}

io::PlotSpec make_spec(std::string title, std::string xlabel, std::string ylabel) {
  io::PlotSpec p;
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  return p;
}

std::string label(const ThrottleResult& t) {
  return "C=" + fmt(t.throttle, 3) + " (" + fmt(100 * t.thrust_fraction, 0) + "% hover)";
}

const ThrottleResult& hover_of(const StandSweepResult& r) {
  for (const auto& t : r.throttles)
    if (std::fabs(t.thrust_fraction - 1.0) < 1e-9) return t;
  return r.throttles.front();
}

template <class F>
std::pair<double, double> range_of(const std::vector<ThrottleResult>& ts, F f) {
  double lo = 1e300, hi = -1e300;
  for (const auto& t : ts) { lo = std::min(lo, f(t)); hi = std::max(hi, f(t)); }
  return {lo, hi};
}

void write_plots(const StandSweepResult& r, const std::filesystem::path& dir) {
  using io::PlotSpec;
  using io::Series;
  PlotSpec moment = make_spec("Cyclic moment vs modulation amplitude", "amplitude A (throttle)", "|M| (N m)");
  PlotSpec thrust = make_spec("Thrust and speed vs amplitude (relative to A = 0)", "amplitude A (throttle)", "ratio");
  PlotSpec phase = make_spec("Moment direction vs commanded phase (A = phase sweep amplitude)", "commanded phi (deg)", "thrust azimuth - gamma0 (deg)");
  for (const auto& t : r.throttles) {
    Series m{label(t), {}, {}, "linespoints"}, th{"T/T0 " + label(t), {}, {}, "linespoints"},
        w{"w/w0 " + label(t), {}, {}, "lines"};
    const StandMeasurement& still = t.at_amplitude(0);
    for (const auto& p : t.amplitude_sweep) {
      m.x.push_back(p.amplitude); m.y.push_back(p.m.moment_n_m);
      th.x.push_back(p.amplitude); th.y.push_back(p.m.thrust_n / still.thrust_n);
      w.x.push_back(p.amplitude); w.y.push_back(p.m.speed_rad_s / still.speed_rad_s);
    }
    moment.series.push_back(m);
    thrust.series.push_back(th);
    thrust.series.push_back(w);
    Series ph{label(t), {}, {}, "linespoints"};
    for (const auto& p : t.phase_sweep) {
      // Unwrap the measured direction around the commanded one for a readable line.
      const double compensated = p.m.thrust_azimuth_deg - r.spin_sign * t.phase.gamma0_deg;
      ph.x.push_back(p.phase_deg);
      ph.y.push_back(p.phase_deg + std::remainder(compensated - p.phase_deg, 360.0));
    }
    phase.series.push_back(ph);
  }
  const ThrottleResult& hover = hover_of(r);
  moment.series.push_back({"K_a fit at hover", {0, 0.3}, {0, 0.3 * hover.k_a.slope}, "lines"});
  phase.series.push_back({"ideal: one-for-one", {0, 360}, {0, 360}, "lines"});
  io::plot_png(dir / "moment_vs_amplitude.png", moment);
  io::plot_png(dir / "thrust_vs_amplitude.png", thrust);
  io::plot_png(dir / "moment_direction_vs_phase.png", phase);

  PlotSpec ka_c = make_spec("K_a vs nominal throttle", "throttle C", "K_a (N m per unit A)");
  PlotSpec g_c = make_spec("gamma0 vs nominal throttle", "throttle C", "gamma0 (deg)");
  PlotSpec ka_v = make_spec("K_a vs axial inflow", "axial inflow (m/s)", "K_a (N m per unit A)");
  PlotSpec g_v = make_spec("gamma0 vs axial inflow", "axial inflow (m/s)", "gamma0 (deg)");
  Series kc{"", {}, {}, "linespoints"}, gc{"", {}, {}, "linespoints"};
  for (const auto& t : r.throttles) {
    kc.x.push_back(t.throttle); kc.y.push_back(t.k_a.slope);
    gc.x.push_back(t.throttle); gc.y.push_back(t.phase.gamma0_deg);
    Series kv{label(t), {}, {}, "linespoints"}, gv{label(t), {}, {}, "linespoints"};
    for (const auto& f : t.inflow) {
      kv.x.push_back(f.v_axial); kv.y.push_back(f.k_a);
      gv.x.push_back(f.v_axial); gv.y.push_back(f.gamma0_deg);
    }
    ka_v.series.push_back(kv);
    g_v.series.push_back(gv);
  }
  ka_c.series.push_back(kc);
  g_c.series.push_back(gc);
  for (PlotSpec* p : {&ka_c, &g_c, &ka_v, &g_v}) { p->width = 700; p->height = 450; }
  io::plot_grid_png(dir / "calibration_vs_throttle_and_inflow.png", {ka_c, g_c, ka_v, g_v}, 2, 2,
                    "SEA mixer constants on the virtual stand");
}

}  // namespace

ThrottleSummary summarize(const ThrottleResult& t, double spin_sign) {
  ThrottleSummary s{};
  const StandMeasurement& still = t.at_amplitude(0);
  const StandMeasurement& a02 = t.at_amplitude(0.2);
  const StandMeasurement& a01 = t.at_amplitude(0.1);
  s.thrust_change_at_a02 = a02.thrust_n / still.thrust_n - 1;
  s.speed_droop_at_a02 = 1 - a02.speed_rad_s / still.speed_rad_s;
  // At phi = 0 the compensated moment should point at 0: split it along/across.
  const double err = spin_sign * (a01.thrust_azimuth_deg - 0.0) - t.phase.gamma0_deg;
  const double along = a01.moment_n_m * std::cos(err * kDeg);
  const double across = a01.moment_n_m * std::sin(err * kDeg);
  s.roll_coupling = std::fabs(across / along);
  s.yaw_coupling = std::fabs((a01.shaft_torque_n_m - still.shaft_torque_n_m) / along);
  s.roll_yaw_coupling = std::hypot(across, a01.shaft_torque_n_m - still.shaft_torque_n_m) / std::fabs(along);
  s.linear_limit_amplitude = kNaN;
  for (const auto& p : t.amplitude_sweep)
    if (p.amplitude > 0 && p.m.moment_n_m < 0.9 * t.k_a.slope * p.amplitude) {
      s.linear_limit_amplitude = p.amplitude;
      break;
    }
  return s;
}

void write_stand_outputs(const StandSweepResult& r, const StandSweepOptions& o,
                         const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  io::write_json(dir / "stand.json", stand_json(r));
  write_plots(r, dir);

  const ThrottleResult& hover = hover_of(r);
  const ThrottleSummary hs = summarize(hover, r.spin_sign);
  const auto ka = range_of(r.throttles, [](const ThrottleResult& t) { return t.k_a.slope; });
  const auto g0 = range_of(r.throttles, [](const ThrottleResult& t) { return t.phase.gamma0_deg; });
  const auto r2 = range_of(r.throttles, [](const ThrottleResult& t) { return t.k_a.r2; });
  const auto rms = range_of(r.throttles, [](const ThrottleResult& t) { return t.phase.rms_deg; });

  std::ostringstream md;
  md << "# Hinge-dynamics validation on the virtual swashplateless test stand\n\n"
     << "Generated by `hongsim stand`. One Hong He rotor (mjcf/test_stand.xml, the rotor of "
        "mjcf/rotor.xml) on a 6-axis load cell, driven by the paper's cyclic law "
        "U = C + A cos(theta - phi + gamma0) from the 910 Hz AS5600 encoder at the 1 kHz mixer "
        "rate. Every number below is the load-cell wrench averaged over "
     << o.rig.revolutions << " whole revolutions after " << o.rig.settle_s
     << " s of settling; the cyclic moment comes from the jointed blades and blade-element "
        "aerodynamics, not from a formula. Physics dt = "
     << r.dt << " s.\n\n";

  md << "## Operating point\n\n| quantity | simulation | reference |\n|---|---|---|\n"
     << "| hover throttle (11.0 N per rotor) | " << fmt(r.hover_throttle) << " | PULSAR MN5006: ~0.65 |\n"
     << "| hover speed | " << fmt(r.hover.speed_rad_s, 1) << " rad/s (" << fmt(r.hover.speed_rad_s / (2 * M_PI), 1)
     << " rev/s) | k_T = 3.9e-5 -> 531 rad/s |\n"
     << "| hover battery current, two rotors | " << fmt(2 * r.hover.battery_current_a, 2) << " A | paper: 12 A |\n"
     << "| full-throttle thrust | " << fmt(r.full_throttle.thrust_n, 2) << " N | paper: 27.6 N (T/W 2.5) |\n\n";

  md << "## Lead-lag modes (linearization of the spinning rotor)\n\n"
     << "The step map over a twelfth of a revolution, by central differences about the steady spin "
        "at A = 0 (src/stand/rotor_modes.h). Collective: both blades swing the same way about the "
        "shaft and react on the hub, the mode the cyclic's once-per-revolution torque drives; "
        "differential: the blades against each other, the hub still (its frequency is the centrifugal "
        "one, 0.4-0.5 /rev for these geometries). Hinge dry friction is left out where marked: "
        "perturbed, a sticking hinge stays stuck and its lag modes vanish from the linearization.\n\n"
     << "| physics | throttle | speed (rad/s) | collective (/rev) | damping | differential (/rev) | damping |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const RotorModes& lin : r.modes) {
    std::string with;
    for (const auto& w : lin.with) with += (with.empty() ? "" : " + ") + w;
    const RotorMode* c = find_mode(lin, "lag_collective");
    const RotorMode* d = find_mode(lin, "lag_differential");
    auto cell = [&](const RotorMode* m) { return m ? fmt(m->per_rev, 3) + " | " + fmt(m->damping_ratio, 3) : std::string("- | -"); };
    md << "| " << with << " | " << fmt(lin.throttle, 3) << " | " << fmt(lin.speed_rad_s, 1) << " | " << cell(c) << " | "
       << cell(d) << " |\n";
  }
  const AnalyticLagModes& a = r.analytic_modes;
  md << "| analytic model, mechanics (docs/hinge_dynamics.md) | - | " << fmt(hover_modes(r).speed_rad_s, 1) << " | "
     << fmt(a.collective.per_rev, 3) << " | " << fmt(a.collective.damping_ratio, 3) << " | " << fmt(a.differential.per_rev, 3)
     << " | " << fmt(a.differential.damping_ratio, 3) << " |\n";
  for (const auto& t : r.throttles)
    if (t.thrust_fraction == 1.0)
      md << "| analytic model, air + motor (stand/analytic_cyclic.h) | " << fmt(t.throttle, 3) << " | "
         << fmt(t.analytic.omega_rad_s, 1) << " | " << fmt(t.analytic.collective.per_rev, 3) << " | "
         << fmt(t.analytic.collective.damping_ratio, 3) << " | " << fmt(t.analytic.differential.per_rev, 3) << " | "
         << fmt(t.analytic.differential.damping_ratio, 3) << " |\n";
  md << "\n";

  md << "## The analytic model against the stand\n\n"
        "The independent linear model (docs/hinge_dynamics.md §2: the blades on the skewed hinges, with their "
        "flap hinges when the model has them (§4), small-angle "
        "strip theory with Pitt-Peters' first harmonic, the averaged motor) at each throttle. It leaves out the "
        "hinges' dry friction, stall, the stops and the speed's droop with A; the stand's K_a is the slope over "
        "A <= " << fmt(o.linear_max_amplitude, 2) << " with all of them.\n\n"
        "| C | K_a stand / analytic (N m) | stand |M| / A at its smallest A | gamma0 stand / analytic (deg) | "
        "speed stand / analytic (rad/s) | thrust stand / analytic (N) |\n|---|---|---|---|---|---|\n";
  for (const auto& t : r.throttles) {
    const AmplitudePoint* smallest = nullptr;
    for (const auto& p : t.amplitude_sweep)
      if (p.amplitude > 0 && (!smallest || p.amplitude < smallest->amplitude)) smallest = &p;
    md << "| " << fmt(t.throttle) << " | " << fmt(t.k_a.slope, 2) << " / " << fmt(t.analytic.k_a_n_m, 2) << " | "
       << (smallest ? fmt(smallest->m.moment_n_m / smallest->amplitude, 2) + " (A = " + fmt(smallest->amplitude, 3) + ")" : "-") << " | "
       << fmt(t.phase.gamma0_deg, 1) << " / " << fmt(t.analytic.gamma0_deg, 1) << " | "
       << fmt(t.at_amplitude(0).speed_rad_s, 1) << " / " << fmt(t.analytic.omega_rad_s, 1) << " | "
       << fmt(t.at_amplitude(0).thrust_n, 2) << " / " << fmt(t.analytic.thrust_n, 2) << " |\n";
  }
  md << "\nOver rotor designs at small A without the friction the two agree within 3 % and 4 deg "
        "(`AnalyticCyclic.MatchesTheStandsKaAndGamma0OverRotorDesigns`).\n\n";

  md << "## The mixer's assumptions, tested\n\n"
     << "| assumption (paper eq. 2) | verdict | numbers |\n|---|---|---|\n";
  auto verdict = [](bool holds) { return holds ? "**holds**" : "**breaks**"; };
  std::string below;  // throttles where the working range is not linear
  for (const auto& t : r.throttles)
    if (t.k_a.r2 < 0.98) below += (below.empty() ? "" : ", ") + fmt(100 * t.thrust_fraction, 0) + " %";
  md << "| moment linear in A over the working range A <= " << fmt(o.linear_max_amplitude, 2) << " | "
     << verdict(r2.first >= 0.98) << " | R^2 at hover " << fmt(hover.k_a.r2, 4) << ", over the throttles "
     << fmt(r2.first, 4) << "-" << fmt(r2.second, 4)
     << (below.empty() ? std::string() : "; not linear at " + below + " of hover thrust, where the centrifugal "
                                          "hinge stiffness (~ speed^2) is lower and the stops are reached at smaller A")
     << "; at hover |M| leaves the line by 10 % at A = "
     << fmt(hs.linear_limit_amplitude, 3) << " and the hinges reach their stops at A ~ "
     << [&] {
          for (const auto& p : hover.amplitude_sweep)
            if (p.m.hinge_peak_deg > 19.0) return fmt(p.amplitude, 3);
          return std::string("(never)");
        }()
     << " |\n";
  const double ka_var = (ka.second - ka.first) / hover.k_a.slope;
  md << "| constant K_a | " << verdict(ka_var < 0.2) << " | " << fmt(ka.first, 2) << "-" << fmt(ka.second, 2)
     << " N m per unit A from " << fmt(100 * r.throttles.front().thrust_fraction, 0) << " % to "
     << fmt(100 * r.throttles.back().thrust_fraction, 0) << " % of hover thrust (" << fmt(100 * ka_var, 0)
     << " % of the hover value " << fmt(hover.k_a.slope, 2) << "); PULSAR: ~6 |\n";
  md << "| constant gamma0 | " << verdict(g0.second - g0.first < 10) << " | " << fmt(g0.first, 1) << "-"
     << fmt(g0.second, 1) << " deg over the throttles (hover " << fmt(hover.phase.gamma0_deg, 1)
     << " deg); PULSAR's firmware moves it 143 -> 177 deg with throttle |\n";
  md << "| moment direction follows phi one-for-one | " << verdict(rms.second < 5) << " | direction error after removing gamma0: "
     << fmt(rms.first, 2) << "-" << fmt(rms.second, 2) << " deg RMS |\n";
  md << "| no coupling into thrust | " << verdict(std::fabs(hover.at_amplitude(0.1).thrust_n / hover.at_amplitude(0).thrust_n - 1) < 0.05)
     << " | hover thrust change " << fmt(100 * (hover.at_amplitude(0.1).thrust_n / hover.at_amplitude(0).thrust_n - 1), 1)
     << " % at A = 0.1, " << fmt(100 * hs.thrust_change_at_a02, 1) << " % at A = 0.2 (speed droop "
     << fmt(100 * hs.speed_droop_at_a02, 1) << " %); NTNU: 10-19 % at 0.2-0.3 |\n";
  md << "| no coupling into roll/yaw | " << verdict(hs.roll_yaw_coupling < 0.1) << " | at A = 0.1: cross-axis moment "
     << fmt(100 * hs.roll_coupling, 1) << " %, shaft-torque change " << fmt(100 * hs.yaw_coupling, 1)
     << " % of the moment |\n";
  double worst_ka = 0, worst_g = 0;
  for (const auto& t : r.throttles)
    for (const auto& f : t.inflow) {
      worst_ka = std::max(worst_ka, std::fabs(f.k_a / t.k_a.slope - 1));
      worst_g = std::max(worst_g, std::fabs(std::remainder(f.gamma0_deg - t.phase.gamma0_deg, 360.0)));
    }
  md << "| independent of the airflow (axial 0-9 m/s) | " << verdict(worst_ka < 0.1 && worst_g < 10)
     << " | K_a changes by up to " << fmt(100 * worst_ka, 0) << " %, gamma0 by up to " << fmt(worst_g, 1)
     << " deg |\n";
  const IncidenceResult& inc = r.incidence;
  const double inc_ka = inc.k_a / inc.k_a_axial - 1;
  const double inc_g = std::remainder(inc.gamma0_deg - inc.gamma0_axial_deg, 360.0);
  md << "| independent of in-plane flow (" << fmt(inc.speed_m_s, 1) << " m/s at " << fmt(inc.incidence_deg, 0)
     << " deg incidence, the transition's, C = " << fmt(inc.throttle) << ") | "
     << verdict(std::fabs(inc_ka) < 0.1 && std::fabs(inc_g) < 10) << " | against the axial part alone: K_a "
     << fmt(inc.k_a, 2) << " vs " << fmt(inc.k_a_axial, 2) << " N m (" << fmt(100 * inc_ka, 1) << " %), gamma0 "
     << fmt(inc_g, 1) << " deg; uncommanded hub moment at A = 0: "
     << fmt(std::hypot(inc.hub_moment_R_n_m[0], inc.hub_moment_R_n_m[1]), 3) << " N m |\n\n";

  md << "## Per throttle\n\n| C | thrust (N) | speed (rad/s) | K_a (N m) | R^2 | gamma0 (deg) | dir. RMS (deg) | "
        "T change A=0.2 | droop A=0.2 | roll+yaw coupling | A at -10 % from linear |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : r.throttles) {
    const ThrottleSummary s = summarize(t, r.spin_sign);
    md << "| " << fmt(t.throttle) << " | " << fmt(t.at_amplitude(0).thrust_n, 2) << " | "
       << fmt(t.at_amplitude(0).speed_rad_s, 1) << " | " << fmt(t.k_a.slope, 2) << " | " << fmt(t.k_a.r2, 4)
       << " | " << fmt(t.phase.gamma0_deg, 1) << " | " << fmt(t.phase.rms_deg, 2) << " | "
       << fmt(100 * s.thrust_change_at_a02, 1) << " % | " << fmt(100 * s.speed_droop_at_a02, 1) << " % | "
       << fmt(s.roll_yaw_coupling, 3) << " | " << fmt(s.linear_limit_amplitude, 3) << " |\n";
  }
  md << "\n## Axial inflow\n\n| C | v (m/s) | K_a (N m) | gamma0 (deg) | thrust (N) |\n|---|---|---|---|---|\n";
  for (const auto& t : r.throttles)
    for (const auto& f : t.inflow)
      md << "| " << fmt(t.throttle) << " | " << fmt(f.v_axial, 0) << " | " << fmt(f.k_a, 2) << " | "
         << fmt(f.gamma0_deg, 1) << " | " << fmt(f.thrust_n, 2) << " |\n";

  md << "\n## Honest emergence\n\nAt hover throttle and A = 0.1 the rotor makes "
     << fmt(hover.at_amplitude(0.1).moment_n_m) << " N m. With the blade hinges locked: "
     << fmt(r.locked_hinges.moment_n_m, 4) << " N m; with the hinge skew set to 0 deg (pure lead-lag, "
        "no pitch coupling): " << fmt(r.zero_skew.moment_n_m, 4)
     << " N m. The moment exists only through the skewed hinges.\n";

  md << "\n## dt convergence\n\n| dt (s) | K_a (N m) | gamma0 (deg) |\n|---|---|---|\n";
  for (const auto& c : r.convergence) md << "| " << c.dt << " | " << fmt(c.k_a, 3) << " | " << fmt(c.gamma0_deg, 2) << " |\n";
  md << "\nLargest dt within 2 % (K_a) and 2 deg (gamma0) of its half-dt result: "
     << (r.converged_dt > 0 ? fmt(r.converged_dt * 1e6, 0) + " us" : std::string("none in the list"))
     << "; the models use " << fmt(r.dt * 1e6, 0) << " us.\n";

  if (r.quasi_steady) {
    const QuasiSteadyCalibration& q = *r.quasi_steady;
    md << "\n## The quasi_steady rotor, calibrated on this stand\n\n"
       << "The mixer's own model of the rotor as a fidelity level (physics/quasi_steady_rotor.h, "
          "stand/quasi_steady_calibration.h): blades lumped into the hub, thrust and torque maps, the moment "
       << "from the 1/rev part of the motor torque with the collective lag mode's time constant, at a "
       << fmt(q.timestep_s * 1e3, 1) << " ms step. Blade-resolved / quasi-steady at every calibrated point:\n\n"
       << "| C | v (m/s) | thrust (N) | speed (rad/s) | K_a (N m) | gamma0 (deg) |\n|---|---|---|---|---|---|\n";
    auto rows = [&](const std::vector<QuasiSteadyPoint>& points) {
      for (const QuasiSteadyPoint& p : points)
        md << "| " << fmt(p.throttle) << " | " << fmt(p.v_axial_m_s, 0) << " | " << fmt(p.thrust_blade_n, 2) << " / "
           << fmt(p.thrust_n, 2) << " | " << fmt(p.speed_blade_rad_s, 1) << " / " << fmt(p.speed_rad_s, 1) << " | "
           << fmt(p.k_a_blade_n_m, 2) << " / " << fmt(p.k_a_n_m, 2) << " | " << fmt(p.gamma0_blade_deg, 1) << " / "
           << fmt(p.gamma0_deg, 1) << " |\n";
    };
    rows(q.check);
    md << "\nThe same calibration at half the step (" << fmt(q.half_timestep_s * 1e3, 2)
       << " ms), still air: what the larger step costs.\n\n"
       << "| C | v (m/s) | thrust (N) | speed (rad/s) | K_a (N m) | gamma0 (deg) |\n|---|---|---|---|---|---|\n";
    rows(q.check_half_dt);
  }

  md << "\n## Plots\n\n![moment vs amplitude](moment_vs_amplitude.png)\n![thrust vs amplitude](thrust_vs_amplitude.png)\n"
        "![direction vs phase](moment_direction_vs_phase.png)\n![K_a and gamma0](calibration_vs_throttle_and_inflow.png)\n";
  io::write_file_atomically(dir / "report.md", md.str());
}

}  // namespace hongsim
