#include "sim/params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/one_line.h"

namespace hongsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Geometry and polar of one lifting surface of wing_aero ("wing_aero.<surface>.*").
void add_surface_params(std::vector<ParamSpec>& c, const std::string& surface, bool placed) {
  const std::string p = "wing_aero." + surface + ".";
  c.push_back({p + "span", 1, 0.01, 5, false, "m, span"});
  c.push_back({p + "chord", 1, 0.005, 2, false, "m, chord"});
  if (placed) {
    c.push_back({p + "x", 1, -1, 1, false, "m, body x of the surface plane"});
    c.push_back({p + "le_z", 1, -2, 2, false, "m, body z of the leading edge"});
  }
  c.push_back({p + "strips", 1, 1, 100, true, "spanwise strips"});
  c.push_back({p + "aspect_ratio", 1, 0.5, 30, false, "for the finite-span lift slope and induced drag"});
  c.push_back({p + "oswald", 1, 0.5, 1, false, "span efficiency e"});
  c.push_back({p + "cl0", 1, -0.5, 1.0, false, "section lift coefficient at alpha 0"});
  c.push_back({p + "cl_alpha", 1, 2.0, 7.0, false, "1/rad, section (2-D) lift slope"});
  c.push_back({p + "alpha_stall_deg", 1, 5, 40, false, "deg, stall angle"});
  c.push_back({p + "stall_width_deg", 1, 0.5, 15, false, "deg, blend width into flat plate"});
  c.push_back({p + "cd0", 1, 0.002, 0.2, false, "profile drag at alpha 0"});
  c.push_back({p + "cd2", 1, 0.0, 5.0, false, "1/rad^2, quadratic profile drag"});
  c.push_back({p + "cd90", 1, 0.8, 2.2, false, "flat-plate normal-force coefficient"});
  c.push_back({p + "post_stall", 1, 0, 1, true, "separated branch: 0 flat plate, 1 Viterna-Corrigan"});
}

std::vector<ParamSpec> build_catalog() {
  auto sw = [](const std::string& effect) {
    return ParamSpec{effect + ".enabled", 1, 0, 1, true, "switch: 1 on, 0 off"};
  };
  return {
      {"air.density", 1, 0.5, 1.5, false, "kg/m^3"},

      sw("blade_element"),
      {"blade_element.n_elements", 1, 4, 40, true, "spanwise elements per blade"},
      {"blade_element.tip_radius", 1, 0.05, 1.0, false, "m, rotor radius R"},
      {"blade_element.root_radius", 1, 0.005, 0.5, false, "m, start of the aerodynamic blade"},
      {"blade_element.chord_root", 1, 0.003, 0.2, false, "m, chord at root_radius"},
      {"blade_element.chord_tip", 1, 0.003, 0.2, false, "m, chord at tip_radius"},
      {"blade_element.geometric_pitch", 1, 0.0, 1.0, false, "m per revolution, helical twist"},
      {"blade_element.collective_offset_deg", 1, -15, 15, false, "deg added to the twist"},
      {"blade_element.cl0", 1, -0.5, 1.0, false, "section lift coefficient at alpha 0"},
      {"blade_element.cl_alpha", 1, 2.0, 7.0, false, "1/rad, pre-stall lift slope"},
      {"blade_element.alpha_stall_deg", 1, 5, 25, false, "deg, stall angle"},
      {"blade_element.stall_width_deg", 1, 0.5, 10, false, "deg, blend width into flat plate"},
      {"blade_element.cd0", 1, 0.002, 0.1, false, "profile drag at alpha 0"},
      {"blade_element.cd2", 1, 0.0, 5.0, false, "1/rad^2, quadratic profile drag"},
      {"blade_element.cd90", 1, 1.0, 2.2, false, "flat-plate normal-force coefficient"},
      {"blade_element.tip_loss", 1, 0, 1, true, "Prandtl tip loss on/off"},

      // The quasi_steady rotor's calibration (physics/quasi_steady_rotor.h), written by
      // sim/quasi_steady_model.h from a `hongsim stand` result, never by hand.
      sw("quasi_steady_rotor"),
      {"quasi_steady_rotor.thrust_coeff", 3, -1, 1, false, "k_T(J) = c0 + c1 J + c2 J^2, N/(rad/s)^2"},
      {"quasi_steady_rotor.torque_coeff", 3, -1, 1, false, "k_Q(J), N m/(rad/s)^2"},
      {"quasi_steady_rotor.speed_rad_s", 0, 1, 1e4, false, "rad/s, abscissa of the tables below"},
      {"quasi_steady_rotor.cyclic_gain", 0, 0, 1e3, false, "N m of moment per N m of 1/rev motor torque"},
      {"quasi_steady_rotor.cyclic_phase_deg", 0, -360, 360, false, "deg, lag of the thrust moment behind the torque phasor"},
      {"quasi_steady_rotor.cyclic_tau_s", 0, 1e-5, 10, false, "s, first-order lag of the moment"},
      {"quasi_steady_rotor.thrust_loss_per_moment2", 0, -10, 10, false, "1/(N m)^2, T *= 1 - c |M|^2"},
      {"quasi_steady_rotor.torque_rise_per_moment2", 0, -10, 10, false, "1/(N m)^2, Q *= 1 + c |M|^2"},
      {"quasi_steady_rotor.cyclic_gain_per_J", 1, -100, 100, false, "relative gain change per inflow ratio"},
      {"quasi_steady_rotor.cyclic_phase_deg_per_J", 1, -1e4, 1e4, false, "deg per inflow ratio"},
      {"quasi_steady_rotor.mean_tau_s", 1, 1e-5, 10, false, "s, the estimator's mean-torque lag"},

      // Flap-compliant blades (physics/blade_flap.h): the switch is read when the MJCF is
      // loaded (sim/blade_flap_model.h generates the flap joints).
      sw("blade_flap"),
      {"blade_flap.stiffness_nm_rad", 1, 1, 3000, false, "N m/rad, equivalent root flap stiffness (stiffer: the 0.1 ms step no longer resolves the flap)"},
      {"blade_flap.damping_nms_rad", 1, 0, 1, false, "N m s/rad, flap damping (structural)"},

      sw("induced_inflow"),
      {"induced_inflow.model", 1, 1, 2, true, "1 uniform momentum, 2 Pitt-Peters dynamic"},

      sw("rotor_ground_effect"),
      {"rotor_ground_effect.min_height_ratio", 1, 0.25, 2.0, false, "clamp of z/R"},

      sw("motor_esc"),
      {"motor_esc.kv_rpm_per_v", 1, 50, 5000, false, "rpm/V"},
      {"motor_esc.resistance_ohm", 1, 0.005, 2.0, false, "ohm, winding + ESC + leads"},
      {"motor_esc.inductance_h", 1, 1e-6, 1e-3, false, "H, phase inductance"},
      {"motor_esc.no_load_current_a", 1, 0.0, 5.0, false, "A"},
      {"motor_esc.current_limit_a", 1, 1.0, 200.0, false, "A, ESC current limit"},
      {"motor_esc.latency_s", 1, 0.0, 0.01, false, "s, command-to-PWM latency"},
      // Effects without an ".enabled" switch: the absent value (0) is "off" and leaves the
      // simulation bit-identical; a model without the parameter behaves as at 0.
      {"esc_lag.tau_s", 1, 0.0, 0.06, false,
       "s, first-order lag of the ESC's throttle filtering after the latency; 0 = off (no switch)"},

      sw("battery"),
      {"battery.cells", 1, 1, 14, true, "series cells"},
      {"battery.capacity_ah", 1, 0.1, 100, false, "Ah"},
      {"battery.internal_resistance_ohm", 1, 0.0, 1.0, false, "ohm, pack + leads"},
      {"battery.initial_soc", 1, 0.0, 1.0, false, "state of charge at reset"},
      {"battery.ocv_soc", 0, 0.0, 1.0, false, "table: state of charge"},
      {"battery.ocv_cell_v", 0, 2.5, 4.4, false, "table: open-circuit cell voltage, V"},

      {"encoder.rate_hz", 1, 50, 10000, false, "Hz, PWM frame rate"},
      {"encoder.bits", 1, 8, 16, true, "resolution"},
      {"encoder.offset_residual_deg", 1, -10, 10, false, "deg, residual after calibration"},
      {"encoder.pwm_latency", 1, 0, 1, true, "1: reading available at the PWM falling edge"},
      {"encoder.filter_delay_s", 1, 0, 0.0025, false,
       "s, AS5600 slow-filter delay: the sampled angle is the one of this long ago; 0 = off (no switch)"},
      {"blade_hinge.frictionloss_nm", 1, 0, 0.02, false,
       "N m, dof_frictionloss of every blade hinge, set at Simulation construction "
       "(no switch; equals the blade_hinge class value of mjcf/rotor.xml in the bundled models)"},
      {"blade_mass_imbalance.delta_kg", 1, 0, 0.004, false,
       "kg, point mass added at rotor 1 blade 1's centre of mass (inertia about it kept); 0 = off (no switch)"},
      {"rotor_thrust_loss.fraction", 2, 0, 0.5, false,
       "per rotor, fraction of the blade-element lift lost (chipped blades; drag kept); 0 = off (no switch)"},

      sw("servo"),
      {"servo.update_hz", 1, 10, 1000, false, "Hz, PWM frame rate"},
      {"servo.rate_limit_deg_s", 1, 10, 5000, false, "deg/s"},
      {"servo.deadband_deg", 1, 0.0, 5.0, false, "deg"},
      {"servo.max_deflection_deg", 1, 1, 60, false, "deg, +- mechanical limit"},

      sw("wing_aero"),
      {"wing_aero.update_hz", 1, 100, 100000, false, "Hz, strip evaluation rate (forces held between)"},
      {"wing_aero.flap_carryover", 1, 0, 1, false,
       "alpha shift per rad of elevon deflection on the wing strips ahead of it"},
      {"wing_aero.flap_section_load", 1, 0, 1, true,
       "1: an elevon carries the flap's share of its section's angle-of-attack load, 0: a plate of its own"},
      sw("propwash"),
      {"propwash.contraction_model", 1, 1, 2, true,
       "1 developing slipstream v_i(1+s/sqrt(R^2+s^2)), 2 fully contracted 2 v_i"},
      {"propwash.edge_width_ratio", 1, 0, 1, false, "slipstream edge width at the disc, fraction of R"},
      {"propwash.edge_growth", 1, 0, 0.5, false, "slipstream edge growth per metre downstream"},
      {"propwash.swirl", 1, 0, 1, false, "fraction of the momentum-theory swirl"},
      {"propwash.swirl_core_ratio", 1, 0.05, 1, false, "solid-body swirl core, fraction of r(s)"},
      {"propwash.wake_skew", 1, 0, 1, false, "fraction of the cross flow convecting the slipstream"},
      {"propwash.upstream_extent", 1, 0, 5, false, "inflow applied up to this many R ahead of the disc"},
      {"propwash.jet_lift_factor", 1, 0, 1, false,
       "share of the 2-D lift from the flow angle that a wing panel immersed in the slipstream carries"},
      sw("elevon_ground_effect"),
      {"elevon_ground_effect.k", 1, 0, 1, false, "loss of elevon slipstream dynamic pressure at the wall"},
      {"elevon_ground_effect.h0", 1, 0.01, 5, false, "impingement-zone thickness above the surface, prop diameters"},
      sw("body_aero"),
      {"body_aero.update_hz", 1, 100, 100000, false, "Hz, evaluation rate (forces held between)"},
      {"body_aero.segment_length", 1, 0.005, 1, false, "m, longest cross-flow segment"},
      {"body_aero.pod.length", 1, 0.01, 3, false, "m, from the nose to where the wing takes the pod over"},
      {"body_aero.pod.cd_crossflow", 1, 0, 3, false, "eta C_dc, viscous cross-flow drag per projected width"},
      {"body_aero.pod.added_mass", 1, 0, 3, false, "2-D added mass of a section / (rho pi a^2), a = half width"},
      {"body_aero.pod.cd_nose", 1, 0, 2, false, "axial drag of the nose face per its area"},
      {"body_aero.gear.cd_crossflow", 1, 0, 3, false, "eta C_dc of the struts (capsules, cylinders)"},
      {"body_aero.gear.cd_sphere", 1, 0, 2, false, "drag of the feet (spheres) per frontal area"},
      sw("com_offset"),
      {"com_offset.offset_B_m", 3, -0.05, 0.05, false, "m, airframe centre of mass shift in the body frame"},
      {"mass_error.delta_kg", 1, 0, 1.0, false,
       "kg, payload the model lacks: point mass at the aircraft's centre of mass; 0 = off (no switch)"},
      sw("ground_pitch_disturbance"),
      {"ground_pitch_disturbance.moment_coeff", 1, -0.1, 0.1, false, "tau_y / (T D) at h = 0"},
      {"ground_pitch_disturbance.stiffness_coeff", 1, -1, 1, false, "tau_y / (T D) per rad of pitch at h = 0"},
      {"ground_pitch_disturbance.h0", 1, 0.01, 5, false, "decay height, prop diameters"},

      {"imu.rate_hz", 1, 100, 8000, false, "Hz"},
      {"imu.gyro_noise_density", 1, 0, 0.1, false, "rad/s/sqrt(Hz)"},
      {"imu.accel_noise_density", 1, 0, 1.0, false, "m/s^2/sqrt(Hz)"},
      {"imu.gyro_bias_sigma", 1, 0, 0.5, false, "rad/s"},
      {"imu.accel_bias_sigma", 1, 0, 2.0, false, "m/s^2"},
      {"imu.gyro_bias_walk", 1, 0, 0.1, false, "rad/s/sqrt(s)"},
      {"imu.accel_bias_walk", 1, 0, 1.0, false, "m/s^2/sqrt(s)"},
      {"imu.gyro_bias_rad_s", 3, -0.1, 0.1, false,
       "rad/s, constant uncalibrated gyro offset, body frame, on top of the random bias; 0 0 0 = off (no switch)"},

      {"wind.steady_m_s", 3, -10, 10, false,
       "m/s, world frame, constant wind added to the scenario's wind field; 0 0 0 = off (no switch)"},
  };
}

std::string_view effect_of(std::string_view name) {
  return name.substr(0, name.find('.'));
}

// <custom><text> parameters: lists of geom names.
const std::vector<std::string>& text_catalog() {
  static const std::vector<std::string> texts = {"body_aero.pod.geoms", "body_aero.gear.geoms"};
  return texts;
}

int text_id(const mjModel* m, std::string_view name) { return mj_name2id(m, mjOBJ_TEXT, std::string(name).c_str()); }

int numeric_id(const mjModel* m, std::string_view name) {
  return mj_name2id(m, mjOBJ_NUMERIC, std::string(name).c_str());
}

void check_values(const ParamSpec& spec, const double* v, int n) {
  if (spec.size > 0 && n != spec.size) {
    std::ostringstream os;
    os << "parameter '" << spec.name << "' has " << n << " values, expected " << spec.size;
    throw std::runtime_error(os.str());
  }
  for (int i = 0; i < n; ++i) {
    const bool whole = std::floor(v[i]) == v[i];
    if (!std::isfinite(v[i]) || v[i] < spec.min || v[i] > spec.max || (spec.integer && !whole)) {
      std::ostringstream os;
      os << "parameter '" << spec.name << "' = " << v[i] << " is out of range ["
         << spec.min << ", " << spec.max << "]" << (spec.integer ? " (whole numbers)" : "")
         << " (" << spec.doc << ")";
      throw std::runtime_error(os.str());
    }
  }
}

}  // namespace

const std::vector<ParamSpec>& param_catalog() {
  static const std::vector<ParamSpec> catalog = [] {
    std::vector<ParamSpec> c = build_catalog();
    add_surface_params(c, "wing", true);
    add_surface_params(c, "canard", true);
    add_surface_params(c, "elevon", false);
    return c;
  }();
  return catalog;
}

const ParamSpec* find_param_spec(std::string_view name) {
  for (const auto& s : param_catalog())
    if (s.name == name) return &s;
  // "mixer.<key>": configuration of the mixer plugins, checked against the keys the chosen
  // plugin declares when it is loaded (src/fsw/plugin_loader.h).
  static const ParamSpec mixer_key{"mixer.*", 1, -1e6, 1e6, false, "mixer plugin configuration"};
  if (name.rfind("mixer.", 0) == 0 && name.size() > 6) return &mixer_key;
  return nullptr;
}

void validate_params(const mjModel* m) {
  std::set<std::string, std::less<>> effects_present;
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string name = m->names + m->name_numericadr[i];
    const ParamSpec* spec = find_param_spec(name);
    if (!spec) throw std::runtime_error("unknown <custom> parameter '" + io::quoted(name) + "'");
    check_values(*spec, m->numeric_data + m->numeric_adr[i], m->numeric_size[i]);
    effects_present.insert(std::string(effect_of(name)));
  }
  for (int i = 0; i < m->ntext; ++i) {
    const std::string name = m->names + m->name_textadr[i];
    const auto& known = text_catalog();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw std::runtime_error("unknown <custom> text '" + io::quoted(name) + "'");
    effects_present.insert(std::string(effect_of(name)));
  }
  // An effect present in the model must be complete: no silent defaults.
  for (const auto& spec : param_catalog()) {
    if (effects_present.count(effect_of(spec.name)) && numeric_id(m, spec.name) < 0)
      throw std::runtime_error("missing <custom> parameter '" + spec.name + "' (" + spec.doc +
                               ")");
  }
  for (const auto& name : text_catalog())
    if (effects_present.count(effect_of(name)) && text_id(m, name) < 0)
      throw std::runtime_error("missing <custom> text '" + name + "' (geom names)");
  if (has_param(m, "battery.ocv_soc") &&
      param_vector(m, "battery.ocv_soc").size() != param_vector(m, "battery.ocv_cell_v").size())
    throw std::runtime_error("battery.ocv_soc and battery.ocv_cell_v differ in length");
}

bool has_param(const mjModel* m, std::string_view name) { return numeric_id(m, name) >= 0; }

std::vector<std::string> param_words(const mjModel* m, std::string_view name) {
  const int id = text_id(m, name);
  if (id < 0) throw std::runtime_error("model has no <custom> text '" + std::string(name) + "'");
  std::istringstream is(std::string(m->text_data + m->text_adr[id], m->text_size[id] - 1));
  std::vector<std::string> words;
  for (std::string w; is >> w;) words.push_back(w);
  return words;
}

bool has_effect_params(const mjModel* m, std::string_view effect) {
  for (int i = 0; i < m->nnumeric; ++i)
    if (effect_of(m->names + m->name_numericadr[i]) == effect) return true;
  return false;
}

double param(const mjModel* m, std::string_view name) {
  const int id = numeric_id(m, name);
  if (id < 0) throw std::runtime_error("model has no <custom> parameter '" + std::string(name) + "'");
  return m->numeric_data[m->numeric_adr[id]];
}

std::vector<double> param_vector(const mjModel* m, std::string_view name) {
  const int id = numeric_id(m, name);
  if (id < 0) throw std::runtime_error("model has no <custom> parameter '" + std::string(name) + "'");
  const double* v = m->numeric_data + m->numeric_adr[id];
  return {v, v + m->numeric_size[id]};
}

bool effect_enabled(const mjModel* m, std::string_view effect) {
  const std::string name = std::string(effect) + ".enabled";
  return has_param(m, name) && param(m, name) != 0.0;
}

void set_param(mjModel* m, std::string_view name, const std::vector<double>& values) {
  const ParamSpec* spec = find_param_spec(name);
  if (!spec) throw std::runtime_error("unknown parameter '" + io::quoted(name) + "'");
  const int id = numeric_id(m, name);
  if (id < 0)
    throw std::runtime_error("parameter '" + io::quoted(name) + "' is not part of this model");
  if (static_cast<int>(values.size()) != m->numeric_size[id]) {
    std::ostringstream os;
    os << "parameter '" << name << "' needs " << m->numeric_size[id] << " values, got "
       << values.size();
    throw std::runtime_error(os.str());
  }
  check_values(*spec, values.data(), static_cast<int>(values.size()));
  std::copy(values.begin(), values.end(), m->numeric_data + m->numeric_adr[id]);
}

}  // namespace hongsim
