#include "stand/design_map.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "io/atomic_file.h"
#include "io/json_file.h"
#include "io/plot.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/progress.h"
#include "stand/analytic_cyclic.h"
#include "stand/analytic_rotor.h"
#include "stand/parallel_jobs.h"
#include "stand/stand_rig.h"
#include "stand/stand_sweep.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kAmplitudes[] = {0.02, 0.05, 0.08, 0.1, 0.14, 0.2};  // the K_a fit uses A <= 0.1
constexpr double kPhaseAmplitude = 0.05;

ModelPtr copy_model(const mjModel* m) { return ModelPtr(mj_copyModel(nullptr, m)); }

// A variant: a design change and the parameters a design does not hold.
struct Variant {
  RotorDesign design;
  double friction_nm = -1;  // < 0: as built
  int inflow_model = 0;     // 0: as built
};

ModelPtr variant_model(const mjModel* base, const Variant& v) {
  ModelPtr m = copy_model(base);
  apply_rotor_design(m.get(), v.design);
  if (v.friction_nm >= 0) set_param(m.get(), "blade_hinge.frictionloss_nm", {v.friction_nm});
  if (v.inflow_model > 0) set_param(m.get(), "induced_inflow.model", {static_cast<double>(v.inflow_model)});
  return m;
}

double wrap_deg(double a) { return std::remainder(a, 360.0); }

DesignOutputs measure_outputs(const mjModel* base, const Variant& v, double throttle) {
  DesignOutputs out{};
  {
    ModelPtr m = variant_model(base, v);
    const AnalyticCyclic a = analytic_cyclic(m.get(), throttle);
    out.analytic_k_a_n_m = a.k_a_n_m;
    out.analytic_gamma0_deg = a.gamma0_deg;
    out.collective_per_rev = a.collective.per_rev;
  }
  ModelPtr m = variant_model(base, v);
  const double s = find_rotors(m.get()).at(0).spin_sign;
  StandRig rig(std::move(m));
  const StandMeasurement still = rig.measure({throttle, 0, 0, 0, 0});
  auto relative = [&](const StandMeasurement& x) {
    return Eigen::Vector2d(x.moment_R_n_m[0] - still.moment_R_n_m[0], x.moment_R_n_m[1] - still.moment_R_n_m[1]);
  };
  std::vector<double> x, y;
  double per_a_small = 0, prev_a = 0, prev_ratio = 1;
  out.linear_limit_a = kNaN;
  double c = 0, sn = 0;
  for (double A : kAmplitudes) {
    const StandMeasurement on = rig.measure({throttle, A, 0, 0, 0});
    const Eigen::Vector2d mo = relative(on);
    if (A <= 0.1 + 1e-12) { x.push_back(A); y.push_back(mo.norm()); }
    if (A == kAmplitudes[0]) per_a_small = mo.norm() / A;
    const double ratio = mo.norm() / A / per_a_small;
    if (std::isnan(out.linear_limit_a) && ratio < 0.9)
      out.linear_limit_a = prev_a + (A - prev_a) * (prev_ratio - 0.9) / (prev_ratio - ratio);
    prev_a = A;
    prev_ratio = ratio;
    if (std::fabs(A - 0.1) < 1e-12) out.thrust_change_at_a01 = on.thrust_n / still.thrust_n - 1;
    if (std::fabs(A - kPhaseAmplitude) < 1e-12) {
      const double d = s * std::atan2(mo.x(), -mo.y());
      c += std::cos(d);
      sn += std::sin(d);
    }
  }
  out.k_a_n_m = fit_through_origin(x, y).slope;
  for (double phi : {90.0, 180.0, 270.0}) {
    const Eigen::Vector2d mo = relative(rig.measure({throttle, kPhaseAmplitude, phi, 0, 0}));
    const double d = s * (std::atan2(mo.x(), -mo.y()) - phi * kDeg);
    c += std::cos(d);
    sn += std::sin(d);
  }
  out.gamma0_deg = std::atan2(sn, c) / kDeg;
  return out;
}

struct Axis {
  std::string parameter, unit;
  double nominal, low, high;
  Variant at_low, at_high;
};

std::vector<Axis> design_axes(const mjModel* m) {
  const RotorRef r = find_rotors(m).at(0);
  const double blade_mass = m->body_mass[r.blades[0].body];
  const double bell = m->dof_armature[r.spin_dof];
  const double hub = m->body_inertia[3 * r.hub_body + 2];
  const double offset = r.hinge_offset_m;
  const double friction = param(m, "blade_hinge.frictionloss_nm");
  const double damping = m->dof_damping[r.blades[0].hinge_dof];
  const int hinge_joint = m->dof_jntid[r.blades[0].hinge_dof];
  const double stop = m->jnt_range[2 * hinge_joint + 1] / kDeg;
  const int inflow = static_cast<int>(param(m, "induced_inflow.model"));
  auto scaled = [](double RotorDesign::*field) {
    Variant lo, hi;
    lo.design.*field = 0.8;
    hi.design.*field = 1.2;
    return std::make_pair(lo, hi);
  };
  std::vector<Axis> axes;
  auto add_scaled = [&](const char* name, const char* unit, double nominal, double RotorDesign::*field) {
    const auto [lo, hi] = scaled(field);
    axes.push_back({name, unit, nominal, 0.8 * nominal, 1.2 * nominal, lo, hi});
  };
  add_scaled("blade mass (each, with its grip)", "kg", blade_mass, &RotorDesign::blade_mass_scale);
  add_scaled("blade inertia about its centre of mass (mass kept)", "x", 1.0, &RotorDesign::blade_inertia_scale);
  add_scaled("bell inertia (spin joint armature)", "kg m^2", bell, &RotorDesign::bell_inertia_scale);
  add_scaled("hub body inertia about the shaft", "kg m^2", hub, &RotorDesign::hub_inertia_scale);
  add_scaled("hinge damping", "N m s/rad", damping, &RotorDesign::hinge_damping_scale);
  {
    Variant lo, hi;
    lo.design.hinge_offset_m = 0.8 * offset;
    hi.design.hinge_offset_m = 1.2 * offset;
    axes.push_back({"hinge offset", "m", offset, 0.8 * offset, 1.2 * offset, lo, hi});
  }
  {
    Variant lo, hi;
    lo.design.skew_deg = 40;
    hi.design.skew_deg = 50;
    axes.push_back({"hinge skew from the shaft", "deg", 45, 40, 50, lo, hi});
  }
  {
    Variant lo, hi;
    lo.design.stop_deg = 0.8 * stop;
    hi.design.stop_deg = 1.2 * stop;
    axes.push_back({"hinge stops", "deg", stop, 0.8 * stop, 1.2 * stop, lo, hi});
  }
  {
    Variant lo, hi;
    lo.friction_nm = 0.5 * friction;
    hi.friction_nm = 1.5 * friction;
    axes.push_back({"hinge dry friction", "N m", friction, 0.5 * friction, 1.5 * friction, lo, hi});
  }
  {
    Variant lo, hi;
    lo.inflow_model = 1;  // uniform
    hi.inflow_model = inflow;
    axes.push_back({"inflow model (1 uniform, 2 Pitt-Peters)", "-", static_cast<double>(inflow), 1, static_cast<double>(inflow), lo, hi});
  }
  return axes;
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace

DesignMap run_design_map(const DesignMapOptions& o) {
  ModelPtr base = load_model(o.model.empty() ? bundled_model("test_stand.xml") : o.model);
  for (const auto& ov : o.overlays) apply_overlay_file(base.get(), ov);
  DesignMap map{};
  {
    StandRig rig(copy_model(base.get()));
    map.throttle = find_throttle_for_thrust(rig, o.hover_thrust_n);
  }
  const std::vector<Axis> axes = design_axes(base.get());
  map.bell_scales = o.bell_scales.empty() ? std::vector<double>{0, 0.25, 0.5, 0.75, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.75, 2, 2.5, 3, 4, 5, 6}
                                          : o.bell_scales;
  map.skews_deg = o.skews_deg.empty() ? std::vector<double>{15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75} : o.skews_deg;
  const int n_variants = 1 + 2 * static_cast<int>(axes.size());
  const int n_cells = static_cast<int>(map.bell_scales.size() * map.skews_deg.size());
  Progress progress("hongsim stand --sensitivity", n_variants + n_cells, o.quiet);
  std::vector<DesignOutputs> outputs(n_variants);
  run_parallel(n_variants, o.threads, [&](int k) {
    const Variant v = k == 0 ? Variant{} : (k % 2 ? axes[(k - 1) / 2].at_low : axes[(k - 1) / 2].at_high);
    outputs[k] = measure_outputs(base.get(), v, map.throttle);
    progress.advance();
  });
  map.bundled = outputs[0];
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const Axis& a = axes[i];
    map.variations.push_back({a.parameter, a.unit, a.nominal, a.low, a.high, outputs[1 + 2 * i], outputs[2 + 2 * i]});
  }

  // The map, analytic.
  const RotorRef r = find_rotors(base.get()).at(0);
  const AnalyticRotor mech = analytic_rotor_from_model(base.get(), r);
  const double blades_j = blade_terms(mech.blades[0], 0).j_z + blade_terms(mech.blades[1], 0).j_z;
  const double bell = base->dof_armature[r.spin_dof];
  const double hub_only = mech.hub_inertia - bell;
  for (double k : map.bell_scales) map.inertia_ratio.push_back((hub_only + k * bell) / blades_j);
  map.bundled_ratio = mech.hub_inertia / blades_j;
  map.bundled_skew_deg = 45;
  const std::size_t nx = map.bell_scales.size(), ny = map.skews_deg.size();
  map.k_a.assign(ny, std::vector<double>(nx));
  map.gamma0_deg = map.collective_per_rev = map.k_a;
  run_parallel(n_cells, o.threads, [&](int cell) {
    const std::size_t iy = cell / nx, ix = cell % nx;
    Variant v;
    v.design.bell_inertia_scale = map.bell_scales[ix];
    v.design.skew_deg = map.skews_deg[iy];
    ModelPtr m = variant_model(base.get(), v);
    const AnalyticCyclic a = analytic_cyclic(m.get(), map.throttle);
    map.k_a[iy][ix] = a.k_a_n_m;
    map.gamma0_deg[iy][ix] = a.gamma0_deg;
    map.collective_per_rev[iy][ix] = a.collective.per_rev;
    progress.advance();
  });
  return map;
}

namespace {

nlohmann::json outputs_json(const DesignOutputs& d) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"K_a_Nm", d.k_a_n_m}, {"gamma0_deg", d.gamma0_deg}, {"linear_limit_A", num(d.linear_limit_a)},
          {"thrust_change_at_A01", d.thrust_change_at_a01}, {"analytic_K_a_Nm", d.analytic_k_a_n_m},
          {"analytic_gamma0_deg", d.analytic_gamma0_deg}, {"lag_collective_per_rev", d.collective_per_rev}};
}

// Where gamma0 turns fastest with the hub's inertia: the resonance the map's text points to.
double steepest_gamma0_ratio(const DesignMap& m, std::size_t iy) {
  double best = 0, at = kNaN;
  for (std::size_t ix = 1; ix < m.inertia_ratio.size(); ++ix) {
    const double slope = std::fabs(wrap_deg(m.gamma0_deg[iy][ix] - m.gamma0_deg[iy][ix - 1])) /
                         (m.inertia_ratio[ix] - m.inertia_ratio[ix - 1]);
    if (slope > best) { best = slope; at = 0.5 * (m.inertia_ratio[ix] + m.inertia_ratio[ix - 1]); }
  }
  return at;
}

}  // namespace

nlohmann::json design_map_json(const DesignMap& m) {
  nlohmann::json vars = nlohmann::json::array();
  for (const auto& v : m.variations)
    vars.push_back({{"parameter", v.parameter}, {"unit", v.unit}, {"nominal", v.nominal}, {"low", v.low}, {"high", v.high},
                    {"at_low", outputs_json(v.at_low)}, {"at_high", outputs_json(v.at_high)}});
  return {{"throttle", m.throttle},
          {"bundled", outputs_json(m.bundled)},
          {"variations", vars},
          {"map", {{"bell_scale", m.bell_scales}, {"hub_to_blade_inertia_ratio", m.inertia_ratio}, {"skew_deg", m.skews_deg},
                   {"K_a_Nm", m.k_a}, {"gamma0_deg", m.gamma0_deg}, {"lag_collective_per_rev", m.collective_per_rev},
                   {"bundled_ratio", m.bundled_ratio}, {"bundled_skew_deg", m.bundled_skew_deg}}}};
}

void write_design_map(const DesignMap& m, const std::filesystem::path& dir) {
  io::write_json(dir / "design_map.json", design_map_json(m));
  const DesignOutputs& b = m.bundled;
  std::ostringstream md;
  md << "# What the cyclic moment depends on (`hongsim stand --sensitivity`)\n\n"
     << "The bundled stand rotor at C = " << fmt(m.throttle, 3) << " (hover thrust), every effect on: K_a "
     << fmt(b.k_a_n_m) << " N m, gamma0 " << fmt(b.gamma0_deg) << " deg, linear to A = " << fmt(b.linear_limit_a)
     << ", thrust " << fmt(100 * b.thrust_change_at_a01, 2) << " % at A = 0.1; the analytic model "
     << fmt(b.analytic_k_a_n_m) << " N m, " << fmt(b.analytic_gamma0_deg) << " deg, collective lag mode "
     << fmt(b.collective_per_rev, 4) << " /rev.\n\n"
     << "## Sensitivities\n\nEach parameter at its low and high value (the others bundled). Stand: K_a is the "
        "slope over A <= 0.1, gamma0 the mean over four phases at A = 0.05, the linear range the A where |M|/A "
        "falls 10 % below its value at A = 0.02 (- if not by A = 0.2), the thrust change at A = 0.1. Analytic: "
        "stand/analytic_cyclic.h, which has no friction and no stops.\n\n"
     << "| parameter | low / bundled / high | K_a stand (N m) | gamma0 stand (deg) | linear to A | thrust at A = 0.1 | "
        "K_a analytic | gamma0 analytic | collective (/rev) |\n|---|---|---|---|---|---|---|---|---|\n";
  auto pair = [](double lo, double hi, int digits = 3) { return fmt(lo, digits) + " / " + fmt(hi, digits); };
  for (const auto& v : m.variations)
    md << "| " << v.parameter << " | " << fmt(v.low) << " / " << fmt(v.nominal) << " / " << fmt(v.high) << " " << v.unit
       << " | " << pair(v.at_low.k_a_n_m, v.at_high.k_a_n_m) << " | " << pair(v.at_low.gamma0_deg, v.at_high.gamma0_deg)
       << " | " << pair(v.at_low.linear_limit_a, v.at_high.linear_limit_a) << " | "
       << pair(100 * v.at_low.thrust_change_at_a01, 100 * v.at_high.thrust_change_at_a01, 2) << " % | "
       << pair(v.at_low.analytic_k_a_n_m, v.at_high.analytic_k_a_n_m) << " | "
       << pair(v.at_low.analytic_gamma0_deg, v.at_high.analytic_gamma0_deg) << " | "
       << pair(v.at_low.collective_per_rev, v.at_high.collective_per_rev, 4) << " |\n";

  // The map's reading, from its own numbers.
  std::size_t iy45 = 0, ix1 = 0;
  for (std::size_t iy = 0; iy < m.skews_deg.size(); ++iy)
    if (std::fabs(m.skews_deg[iy] - m.bundled_skew_deg) < std::fabs(m.skews_deg[iy45] - m.bundled_skew_deg)) iy45 = iy;
  for (std::size_t ix = 0; ix < m.inertia_ratio.size(); ++ix)
    if (std::fabs(m.inertia_ratio[ix] - m.bundled_ratio) < std::fabs(m.inertia_ratio[ix1] - m.bundled_ratio)) ix1 = ix;
  const double resonance = steepest_gamma0_ratio(m, iy45);
  md << "\n## The map: hub-to-blade inertia ratio and skew (analytic)\n\n"
     << "Ratio = (hub + bell inertia about the shaft) / (both blades' inertia about it); the bundled rotor: "
     << fmt(m.bundled_ratio) << " at " << fmt(m.bundled_skew_deg) << " deg. At its skew gamma0 turns fastest at a "
     << "ratio of " << fmt(resonance) << ", where the collective lag mode crosses 1/rev: the bundled rotor's mode "
     << "is at " << fmt(b.collective_per_rev, 4) << " /rev, " << fmt(100 * std::fabs(b.collective_per_rev - 1), 2)
     << " % from the resonance.\n\n"
     << "| ratio | bell x | K_a (N m) | gamma0 (deg) | collective (/rev) |\n|---|---|---|---|---|\n";
  for (std::size_t ix = 0; ix < m.inertia_ratio.size(); ++ix)
    md << "| " << fmt(m.inertia_ratio[ix]) << (ix == ix1 ? " (bundled)" : "") << " | " << fmt(m.bell_scales[ix]) << " | "
       << fmt(m.k_a[iy45][ix]) << " | " << fmt(m.gamma0_deg[iy45][ix]) << " | " << fmt(m.collective_per_rev[iy45][ix], 4)
       << " |\n";
  md << "\n![K_a map](design_map_k_a.png)\n![gamma0 map](design_map_gamma0.png)\n"
     << "![collective lag mode map](design_map_lag_mode.png)\n";
  io::write_file_atomically(dir / "design_map.md", md.str());

  io::MapSpec spec;
  spec.xlabel = "hub-to-blade inertia ratio about the shaft";
  spec.ylabel = "hinge skew from the shaft (deg)";
  spec.x = m.inertia_ratio;
  spec.y = m.skews_deg;
  spec.marks = {{m.bundled_ratio, m.bundled_skew_deg}};
  spec.mark_label = "bundled rotor";
  spec.title = "K_a at hover throttle, analytic model";
  spec.zlabel = "K_a (N m)";
  spec.z = m.k_a;
  spec.contours = {1, 2, 4, 6};
  io::plot_map_png(dir / "design_map_k_a.png", spec);
  spec.title = "gamma0 at hover throttle, analytic model";
  spec.zlabel = "gamma0 (deg, in -90...270)";
  spec.z = m.gamma0_deg;
  for (auto& row : spec.z)
    for (double& g : row) g = std::fmod(std::fmod(g + 90, 360.0) + 360.0, 360.0) - 90;  // the lag grows through 180
  spec.contours = {45, 90, 135, 180};
  io::plot_map_png(dir / "design_map_gamma0.png", spec);
  spec.title = "collective lag mode, analytic model (1 /rev: the resonance)";
  spec.zlabel = "per rev";
  spec.z = m.collective_per_rev;
  spec.contours = {0.8, 0.9, 1.0, 1.1, 1.2};
  io::plot_map_png(dir / "design_map_lag_mode.png", spec);
}

}  // namespace hongsim
