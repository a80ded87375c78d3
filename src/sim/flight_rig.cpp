#include "sim/flight_rig.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "fsw/frames.h"
#include "fsw/plugin_loader.h"
#include "io/json_file.h"
#include "sensors/sensor_config.h"
#include "sim/model_variant.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/quasi_steady_model.h"
#include "sim/wing_chord_model.h"

namespace hongsim {

ModelPtr scenario_model(const Scenario& s) {
  auto apply_overlays = [&](mjModel* m) {
    for (const auto& ov : s.overlays) apply_overlay_file(m, ov);
    apply_overlay(m, s.effects, s.file.string() + ": effects");
  };
  if (s.rotor_model == "quasi_steady") {
    const std::filesystem::path stand = s.rotor_from_stand.empty() ? bundled_stand_result() : s.rotor_from_stand;
    const QuasiSteadyRotorParams params = quasi_steady_params_from_stand(io::read_json(stand), stand.string());
    ModelPtr model = load_quasi_steady_model(s.model, params);
    apply_overlays(model.get());
    if (!wants_planform_variant(model.get())) return model;
    const mjModel* asked = model.get();
    ModelPtr variant = load_quasi_steady_model(s.model, params, kQuasiSteadyTimestep_s, [&](mjcf::Document& doc) {
      set_planform(doc, asked, s.model.string() + ": ");
    });
    apply_overlays(variant.get());
    return variant;
  }
  return load_model_with_overlays(s.model, apply_overlays);
}

namespace {

constexpr double kDeg = M_PI / 180;

// Rotation of the standing pose (body x along world x, tail down) to NED yaw `yaw_deg`.
Eigen::Quaterniond start_attitude_W(double yaw_deg) {
  const Eigen::Quaterniond stand(0, 1, 0, 0);
  return Eigen::Quaterniond(Eigen::AngleAxisd((90.0 - yaw_deg) * kDeg, Eigen::Vector3d::UnitZ())) * stand;
}

// Puts the vehicle at its start: standing on the floor or the pedestal, or held in the air.
// Returns true if held in the air by the weld.
bool place_vehicle(Simulation& sim, const Scenario& s) {
  mjModel* m = sim.mutable_model();
  mjData* d = sim.data();
  const int body = require_id(m, mjOBJ_BODY, "airframe");
  const int qadr = m->jnt_qposadr[m->body_jntadr[body]];
  const Eigen::Quaterniond q = start_attitude_W(s.start_yaw_deg);
  double p[3] = {s.start_position_W[0], s.start_position_W[1], m->qpos0[qadr + 2]};
  if (s.start == "pedestal") {
    const int top = require_id(m, mjOBJ_SITE, "pedestal_top");
    p[0] = m->site_pos[3 * top];
    p[1] = m->site_pos[3 * top + 1];
    p[2] += m->site_pos[3 * top + 2];
  } else if (s.start == "air") {
    p[2] = s.start_position_W[2];
  }
  const double q_WB[4] = {q.w(), q.x(), q.y(), q.z()};
  if (s.start == "air") {
    hold_airframe(m, d, p, q_WB);
    return true;
  }
  mju_copy3(d->qpos + qadr, p);
  mju_copy4(d->qpos + qadr + 3, q_WB);
  mj_forward(m, d);
  return false;
}

control::ControlParams control_params(const Scenario& s) {
  control::ControlParams c = control::default_params();
  for (const auto& [name, value] : s.control) {
    try {
      control::set_param(c, name, value);
    } catch (const std::exception& e) {
      throw std::runtime_error(s.file.string() + ": control." + name + ": " + e.what());
    }
  }
  return c;
}

// K_a and gamma0 that `hongsim stand` measured at the throttle nearest its hover throttle.
void apply_stand_result(const std::filesystem::path& file, PluginConfig& c) {
  const nlohmann::json j = io::read_json(file);
  auto need = [&](const nlohmann::json& o, const char* key) -> double {
    if (!o.contains(key) || !o[key].is_number())
      throw std::runtime_error(file.string() + ": not a hongsim stand result (no number '" + std::string(key) + "')");
    return o[key].get<double>();
  };
  if (!j.contains("hover") || !j.contains("throttles") || j["throttles"].empty())
    throw std::runtime_error(file.string() + ": not a hongsim stand result (needs 'hover' and 'throttles')");
  const double hover = need(j["hover"], "throttle");
  const nlohmann::json* best = nullptr;
  for (const auto& t : j["throttles"])
    if (!best || std::fabs(need(t, "throttle") - hover) < std::fabs(need(*best, "throttle") - hover)) best = &t;
  c["K_a"] = need(*best, "K_a_Nm");
  c["gamma0_deg"] = need(*best, "gamma0_deg");
}

}  // namespace

PluginConfig scenario_mixer_config(const mjModel* m, const Scenario& s) {
  PluginConfig c = plugin_config_from_model(m, "mixer.");
  if (!s.mixer_from_stand.empty()) apply_stand_result(s.mixer_from_stand, c);
  for (const auto& [k, v] : s.mixer) c[k] = v;
  // Each plugin takes exactly the keys it declares: pass those only.
  const std::vector<std::string> keys = mixer_plugin_config_keys(s.actuation);
  PluginConfig out;
  for (const auto& k : keys)
    if (c.count(k)) out[k] = c[k];
  for (const auto& [k, v] : s.mixer)
    if (!out.count(k))
      throw std::runtime_error(s.file.string() + ": mixer." + k + ": not a configuration key of the '" +
                               s.actuation + "' mixer");
  return out;
}

FanWind scenario_fans(const Scenario& s, double t0) {
  FanWind fans;
  for (const FanSpec& f : s.fans) {
    FanJet jet = calibrated_fan_jet(f.position_W, f.direction_W, f.diameter, f.speed_at_1m, 1.0);
    jet.t_on_s = f.on_s <= 0 ? 0.0 : t0 + f.on_s;  // on at flight time 0: blowing through the pre-roll
    jet.t_off_s = t0 + f.off_s;
    jet.ramp_s = f.ramp_s;
    fans.add(jet);
  }
  return fans;
}

FlightRig::FlightRig(const Scenario& s, std::uint64_t seed) : sim_(scenario_model(s), s.name) {
  mjModel* m = sim_.mutable_model();
  mjData* d = sim_.data();
  held_ = place_vehicle(sim_, s);
  release_t_ = kHeld_s;
  t0_ = held_ ? kHeld_s + kFreeHover_s : kSettle_s + kSpool_s;
  idle_ = has_param(m, "mixer.C0") ? param(m, "mixer.C0") : 0.1;
  hold_weld_ = held_ ? require_id(m, mjOBJ_EQUALITY, "hold") : -1;

  fans_ = scenario_fans(s, t0_);
  sim_.set_wind(&fans_);
  if (!s.fault_effect.empty()) sim_.inject_fault({s.fault_effect, t0_ + s.fault_at_s});

  FlightSoftwareConfig cfg;
  cfg.control = control_params(s);
  cfg.mixer = s.actuation;
  mixer_config_ = scenario_mixer_config(m, s);
  cfg.mixer_config = mixer_config_;
  cfg.seed = seed;
  cfg.estimator = s.estimator;
  airframe_ = require_id(m, mjOBJ_BODY, "airframe");
  const Eigen::Vector3d start_W(d->xpos + 3 * airframe_);
  const double start_yaw = frames::euler_rpy(frames::q_NB_from_world(d->xquat + 4 * airframe_)).z();
  fsw_ = std::make_unique<FlightSoftware>(sim_, cfg, Trajectory(s.trajectory, s.control_mode, start_W, start_yaw));
  // Held in the air the flight software runs from the start (trajectory time < 0 holds the
  // first setpoint), so rotors, encoders and filters are settled at t0; on the ground it
  // starts at t0.
  fsw_->reset(t0_);
  // Nothing but the IMU (1 kHz) reads the accelerometer.
  sim_.set_acc_sensor_rate(imu_params_from_model(m).rate_hz);
}

void FlightRig::step() {
  mjModel* m = sim_.mutable_model();
  const mjData* d = sim_.data();
  if (held_ && d->time >= release_t_ - 1e-12 && m->eq_active[hold_weld_]) release_airframe(m);
  sim_.step1();
  if (held_ || d->time >= t0_ - 1e-12) {
    fsw_->step(sim_);
  } else {
    const double u = idle_ * std::clamp((d->time - kSettle_s) / kSpool_s, 0.0, 1.0);
    for (int i = 0; i < sim_.n_rotors(); ++i) sim_.set_throttle(i, u);
  }
  sim_.apply_effects();
  sim_.step2();
}

}  // namespace hongsim
