#include "sim/runner.h"

#include "sensors/sensor_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "fsw/flight_software.h"
#include "fsw/frames.h"
#include "io/atomic_file.h"
#include "io/flight_log.h"
#include "io/json_file.h"
#include "io/plot.h"
#include "physics/blade_element_rotor.h"
#include "physics/powertrain.h"
#include "physics/servo_effect.h"
#include "sensors/sensor_config.h"
#include "sim/fan_wind.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"
#include "sim/progress.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;

// Extra log columns beyond DESIGN §7 (readers accept extra columns).
const std::vector<std::string> kExtraColumns = {"elevon_saturated", "landed", "rotor_thrust1", "rotor_thrust2",
                                                "wind_x", "wind_y", "wind_z"};

// Rotation of the standing pose (body x along world x, tail down) to NED yaw `yaw_deg`.
Eigen::Quaterniond start_attitude_W(double yaw_deg) {
  const Eigen::Quaterniond stand(0, 1, 0, 0);
  return Eigen::Quaterniond(Eigen::AngleAxisd((90.0 - yaw_deg) * kDeg, Eigen::Vector3d::UnitZ())) * stand;
}

struct Placement {
  bool held = false;
};

// Puts the vehicle at its start: standing on the floor or the pedestal, or held in the air.
Placement place_vehicle(Simulation& sim, const Scenario& s) {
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
    return {true};
  }
  mju_copy3(d->qpos + qadr, p);
  mju_copy4(d->qpos + qadr + 3, q_WB);
  mj_forward(m, d);
  return {false};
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

PluginConfig mixer_config(const mjModel* m, const Scenario& s) {
  PluginConfig c = plugin_config_from_model(m, "mixer.");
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

void write_sidecar(const Scenario& s, const RunOptions& o, const Simulation& sim, std::uint64_t seed,
                   const std::string& status, const std::string& message) {
  nlohmann::json j;
  j["scenario"] = s.file.string();
  j["name"] = s.name;
  j["experiment"] = s.experiment;
  j["model"] = s.model.string();
  j["overlays"] = nlohmann::json::array();
  for (const auto& ov : s.overlays) j["overlays"].push_back(ov.string());
  j["actuation"] = s.actuation;
  j["seed"] = seed;
  j["build"] = {{"version", HONGSIM_VERSION}, {"compiler", __VERSION__}, {"mujoco", mj_version()}};
  j["rates_hz"] = {{"physics", 1.0 / sim.model()->opt.timestep}, {"imu", 1000}, {"encoder", 910},
                   {"mixer", 1000}, {"rate_control", 1000}, {"attitude_control", 250},
                   {"position_control", 100}, {"mocap", 100}, {"servo_pwm", 50}, {"log", s.log_rate_hz}};
  j["status"] = status;
  if (!message.empty()) j["message"] = message;
  io::write_json(o.out_dir / "log.json", j);
}

void write_plots(const io::FlightLog& log, const std::filesystem::path& dir, const std::string& title) {
  auto series = [&](const std::string& col, const std::string& label, double scale = 1.0) {
    io::Series s{label, log.column("t"), log.column(col), "lines"};
    for (double& v : s.y) v *= scale;
    return s;
  };
  auto spec = [](std::string t, std::string y) {
    io::PlotSpec p;
    p.title = std::move(t);
    p.xlabel = "t (s)";
    p.ylabel = std::move(y);
    p.width = 800;
    p.height = 360;
    return p;
  };
  io::PlotSpec pos = spec("position (world)", "m");
  for (const char* a : {"x", "y", "z"}) {
    pos.series.push_back(series(std::string("pos_") + a, a));
    pos.series.push_back(series(std::string("sp_pos_") + a, std::string("sp ") + a));
  }
  io::PlotSpec att = spec("attitude (paper convention)", "deg");
  for (const char* a : {"roll", "pitch", "yaw"}) {
    att.series.push_back(series(a, a, 180 / M_PI));
    att.series.push_back(series(std::string("sp_") + a, std::string("sp ") + a, 180 / M_PI));
  }
  io::PlotSpec act = spec("actuators", "throttle / rad");
  for (const char* c : {"U1", "U2", "A1", "servo_cmd1", "servo_cmd2"}) act.series.push_back(series(c, c));
  io::plot_grid_png(dir / "flight.png", {pos, att, act}, 3, 1, title);
}

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& o) {
  const std::uint64_t seed = o.seed.value_or(s.seed);
  ModelPtr model = load_model(s.model);
  for (const auto& ov : s.overlays) apply_overlay_file(model.get(), ov);
  apply_overlay(model.get(), s.effects, s.file.string() + ": effects");
  Simulation sim(std::move(model), s.name);
  mjModel* m = sim.mutable_model();
  mjData* d = sim.data();
  std::filesystem::create_directories(o.out_dir);

  const Placement placement = place_vehicle(sim, s);
  // Before the flight starts (t0): held in the air, the flight software spins the rotors up
  // to hover; on the ground the vehicle settles on its gear, then arms: the ESCs ramp the
  // motors to idle (the thrust model's zero-thrust throttle), as PX4 spools up after arming.
  // Slamming the light hubs from rest to flight throttle would drive the blades into their
  // stops (a real ESC's start-up current limit prevents that).
  // In the air, after the 1.5 s spin-up on the weld the vehicle hovers freely for 3 s before
  // t0, as the paper's flights start from a settled hover: the rate integrators learn the
  // trim (the centre-of-mass offset, a fan already blowing) that the weld was holding.
  const double settle_s = 0.3, spool_s = 0.7, held_s = 1.5, free_hover_s = 3.0;
  const double release_t = held_s;
  const double t0 = placement.held ? held_s + free_hover_s : settle_s + spool_s;
  const double idle = has_param(m, "mixer.C0") ? param(m, "mixer.C0") : 0.1;

  FanWind fans;
  for (const FanSpec& f : s.fans) {
    FanJet jet = calibrated_fan_jet(f.position_W, f.direction_W, f.diameter, f.speed_at_1m, 1.0);
    jet.t_on_s = f.on_s <= 0 ? 0.0 : t0 + f.on_s;  // on at flight time 0: blowing through the pre-roll
    jet.t_off_s = t0 + f.off_s;
    fans.add(jet);
  }
  sim.set_wind(&fans);

  FlightSoftwareConfig cfg;
  cfg.control = control_params(s);
  cfg.mixer = s.actuation;
  cfg.mixer_config = mixer_config(m, s);
  cfg.seed = seed;
  const int airframe = require_id(m, mjOBJ_BODY, "airframe");
  const Eigen::Vector3d start_W(d->xpos + 3 * airframe);
  const double start_yaw = frames::euler_rpy(frames::q_NB_from_world(d->xquat + 4 * airframe)).z();
  FlightSoftware fsw(sim, cfg, Trajectory(s.trajectory, s.control_mode, start_W, start_yaw));
  // Flight time 0 is t0. Held in the air, the flight software already runs during the
  // spin-up (trajectory time < 0 holds the first setpoint) so rotors, encoders and filters
  // are settled at release; on the ground it starts at t0 with the motors off before.
  fsw.reset(t0);
  // Nothing but the IMU (1 kHz) reads the accelerometer; the log's acceleration columns
  // show the latest IMU-tick value.
  sim.set_acc_sensor_rate(imu_params_from_model(m).rate_hz);

  io::CsvLogWriter log(o.out_dir / "log.csv", io::flight_log_columns(kExtraColumns));
  std::vector<double> row(log.column_count());
  const double elevon_limit = has_param(m, "servo.max_deflection_deg") ? param(m, "servo.max_deflection_deg") * kDeg : 1e9;
  const auto rotors = sim.rotor_aero().rotors();
  const auto elevons = find_elevons(m);

  const int hold_weld = placement.held ? require_id(m, mjOBJ_EQUALITY, "hold") : -1;
  const int dof = m->jnt_dofadr[m->body_jntadr[airframe]];
  const double* gyro = d->sensordata + m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_gyro")];
  const double* acc = d->sensordata + m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_accel")];
  const double dt = m->opt.timestep;
  const long total_steps = std::lround((t0 + s.duration_s) / dt);
  const long log_every = std::max(1L, std::lround(1.0 / (s.log_rate_hz * dt)));
  Progress progress("hongsim run " + s.name, 100, o.quiet);
  int shown = 0;
  long saturated_rows = 0, rows = 0;
  std::string failure;
  try {
    for (long k = 0; k < total_steps; ++k) {
      if (placement.held && d->time >= release_t - 1e-12 && m->eq_active[hold_weld]) release_airframe(m);
      sim.step1();
      if (placement.held || d->time >= t0 - 1e-12) {
        fsw.step(sim);
      } else {
        const double u = idle * std::clamp((d->time - settle_s) / spool_s, 0.0, 1.0);
        for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, u);
      }
      sim.apply_effects();
      sim.step2();
      const double ft = d->time - t0;
      if (o.observer) o.observer(sim, fsw, ft);
      const long flight_step = k + 1 - std::lround(t0 / dt);  // 0 at t0
      if (flight_step < 0 || flight_step % log_every != 0) continue;
      // One log row (DESIGN §7): truth for pose, sensors for rates and accelerations.
      const FswTelemetry& tm = fsw.telemetry();
      const Eigen::Quaterniond q_NB = frames::q_NB_from_world(d->xquat + 4 * airframe);
      const Eigen::Vector3d rpy = frames::euler_rpy(q_NB);
      const Eigen::Vector3d sp_W = frames::world_from_ned(tm.sp_p_N);
      double wind[3];
      fans.velocity_W(d->xpos + 3 * airframe, d->time, wind);
      const hsMixerOutput& mo = tm.mixer;
      bool saturated = false;
      for (int j = 0; j < 2; ++j) saturated |= std::fabs(mo.servo[j]) >= elevon_limit - 0.1 * kDeg;
      std::size_t c = 0;
      row[c++] = ft;
      for (int i = 0; i < 3; ++i) row[c++] = d->xpos[3 * airframe + i];
      for (int i = 0; i < 4; ++i) row[c++] = d->xquat[4 * airframe + i];
      for (int i = 0; i < 3; ++i) row[c++] = d->qvel[dof + i];
      for (int i = 0; i < 3; ++i) row[c++] = gyro[i];
      for (int i = 0; i < 3; ++i) row[c++] = acc[i];
      for (int i = 0; i < 3; ++i) row[c++] = rpy[i];
      for (int i = 0; i < 3; ++i) row[c++] = sp_W[i];
      row[c++] = tm.sp_roll;
      row[c++] = tm.sp_pitch;
      row[c++] = tm.sp_yaw;
      row[c++] = tm.thrust_cmd;
      for (int i = 0; i < 3; ++i) row[c++] = tm.tau_cmd_B[i];
      for (int i = 0; i < 2; ++i) row[c++] = mo.nominal[i];
      for (int i = 0; i < 2; ++i) row[c++] = mo.amplitude[i];
      for (int i = 0; i < 2; ++i) row[c++] = mo.phase[i];
      for (int i = 0; i < 2; ++i) row[c++] = mo.throttle[i];
      for (int i = 0; i < 2; ++i)
        row[c++] = std::fmod(rotors[i].spin_sign * d->qpos[rotors[i].spin_qpos] + 20000 * M_PI, 2 * M_PI);
      for (int i = 0; i < 2; ++i) row[c++] = rotors[i].spin_sign * d->qvel[rotors[i].spin_dof];
      for (int j = 0; j < 2; ++j) row[c++] = mo.servo[j];
      for (int j = 0; j < 2; ++j) row[c++] = d->qpos[elevons.at(j).hinge_qpos];
      row[c++] = sim.powertrain().battery_voltage(d);
      row[c++] = sim.powertrain().battery_current(d);
      row[c++] = saturated;
      row[c++] = tm.landed;
      for (int i = 0; i < 2; ++i) row[c++] = sim.rotor_aero().telemetry(d, i)[RotorAeroTelemetry::kThrust];
      for (int i = 0; i < 3; ++i) row[c++] = wind[i];
      log.write_row(row.data());
      ++rows;
      saturated_rows += saturated;
      const int pct = static_cast<int>(100 * ft / s.duration_s);
      if (pct > shown) { progress.advance(pct - shown); shown = pct; }
    }
  } catch (const MujocoWarning& e) {
    failure = e.what();
  }
  log.close();
  if (!failure.empty()) {
    write_sidecar(s, o, sim, seed, "diverged", failure);
    throw std::runtime_error(s.name + ": simulation diverged, log kept in " + (o.out_dir / "log.csv").string() +
                             ": " + failure);
  }
  write_sidecar(s, o, sim, seed, "ok", "");

  RunResult r;
  r.name = s.name;
  r.log_csv = o.out_dir / "log.csv";
  r.flight_time_s = s.duration_s;
  r.elevon_saturated_fraction = rows ? static_cast<double>(saturated_rows) / rows : 0.0;
  const io::FlightLog flight = io::read_flight_log(r.log_csv);
  r.metrics = compute_metrics(flight, s.metrics);
  nlohmann::json mj;
  for (const auto& mr : r.metrics) mj[mr.id] = mr.value;
  mj["elevon_saturated_fraction"] = r.elevon_saturated_fraction;
  io::write_json(o.out_dir / "metrics.json", mj);
  if (o.plots) write_plots(flight, o.out_dir, s.name + " (" + s.actuation + ")");
  return r;
}

}  // namespace hongsim
