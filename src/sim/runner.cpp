#include "sim/runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include "fsw/flight_software.h"
#include "fsw/frames.h"
#include "io/atomic_file.h"
#include "io/flight_log.h"
#include "io/json_file.h"
#include "io/plot.h"
#include "physics/blade_element_rotor.h"
#include "physics/powertrain.h"
#include "physics/servo_effect.h"
#include "sim/flight_rig.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"
#include "sim/progress.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;

// Extra log columns beyond DESIGN §7 (readers accept extra columns).
const std::vector<std::string> kExtraColumns = {"elevon_saturated", "landed", "rotor_thrust1", "rotor_thrust2",
                                                "wind_x", "wind_y", "wind_z",
                                                // The IMU as the flight software read it (rate_*,
                                                // acc_* are MuJoCo's noise-free sensors).
                                                "imu_gyro_x", "imu_gyro_y", "imu_gyro_z",
                                                "imu_acc_x", "imu_acc_y", "imu_acc_z"};

void write_sidecar(const Scenario& s, const RunOptions& o, const FlightRig& rig, std::uint64_t seed,
                   const std::string& status, const std::string& message) {
  const Simulation& sim = rig.sim();
  nlohmann::json j;
  j["scenario"] = s.file.string();
  j["name"] = s.name;
  j["experiment"] = s.experiment;
  j["model"] = s.model.string();
  j["overlays"] = nlohmann::json::array();
  for (const auto& ov : s.overlays) j["overlays"].push_back(ov.string());
  j["actuation"] = s.actuation;
  j["mixer_config"] = rig.mixer_config();
  if (!s.mixer_from_stand.empty()) j["mixer_from_stand"] = s.mixer_from_stand.string();
  j["seed"] = seed;
  const EstimatorParams& e = s.estimator;
  j["estimator"] = {{"mocap_rate_hz", e.mocap_rate_hz}, {"mocap_latency_s", e.mocap_latency_s},
                    {"mocap_noise_m", e.mocap_noise_m}, {"velocity_noise_m_s", e.velocity_noise_m_s},
                    {"velocity_noise_tau_s", e.velocity_noise_tau_s},
                    {"attitude_noise_deg", e.attitude_noise_rad * 180 / M_PI}};
  if (s.stop_at_speed_m_s > 0) j["stop_at_speed_m_s"] = s.stop_at_speed_m_s;
  j["build"] = {{"version", HONGSIM_VERSION}, {"compiler", __VERSION__}, {"mujoco", mj_version()}};
  j["rates_hz"] = {{"physics", 1.0 / sim.model()->opt.timestep}, {"imu", 1000}, {"encoder", 910},
                   {"mixer", 1000}, {"rate_control", 1000}, {"attitude_control", 250},
                   {"position_control", 100}, {"mocap", e.mocap_rate_hz}, {"servo_pwm", 50}, {"log", s.log_rate_hz}};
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
  FlightRig rig(s, seed);
  Simulation& sim = rig.sim();
  const FlightSoftware& fsw = rig.fsw();
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const int airframe = rig.airframe_body();
  const double t0 = rig.t0();
  std::filesystem::create_directories(o.out_dir);

  io::CsvLogWriter log(o.out_dir / "log.csv", io::flight_log_columns(kExtraColumns));
  std::vector<double> row(log.column_count());
  const double elevon_limit = has_param(m, "servo.max_deflection_deg") ? param(m, "servo.max_deflection_deg") * kDeg : 1e9;
  const auto rotors = sim.rotor_aero().rotors();
  const auto elevons = find_elevons(m);

  const int dof = m->jnt_dofadr[m->body_jntadr[airframe]];
  const double* gyro = d->sensordata + m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_gyro")];
  const double* acc = d->sensordata + m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_accel")];
  const double dt = m->opt.timestep;
  const long total_steps = std::lround((t0 + s.duration_s) / dt);
  const long log_every = std::max(1L, std::lround(1.0 / (s.log_rate_hz * dt)));
  Progress progress("hongsim run " + s.name, 100, o.quiet);
  int shown = 0;
  long saturated_rows = 0, rows = 0;
  double flown_s = s.duration_s;
  std::string failure;
  double step_start_ft = rig.flight_time();  // of the step being taken: what a failure names
  try {
    for (long k = 0; k < total_steps; ++k) {
      rig.step();
      const double ft = rig.flight_time();
      step_start_ft = ft;
      const long flight_step = k + 1 - std::lround(t0 / dt);  // 0 at t0
      const bool log_row = flight_step >= 0 && flight_step % log_every == 0;
      // The scenario's speed stop, checked on log rows so the log ends on the row that reached it.
      const bool stop = log_row && s.stop_at_speed_m_s > 0 && mju_norm3(d->qvel + dof) >= s.stop_at_speed_m_s;
      if (o.observer) o.observer(sim, fsw, ft, stop || k + 1 == total_steps);
      if (!log_row) continue;
      // One log row (DESIGN §7): truth for pose, sensors for rates and accelerations.
      const FswTelemetry& tm = fsw.telemetry();
      const Eigen::Quaterniond q_NB = frames::q_NB_from_world(d->xquat + 4 * airframe);
      const Eigen::Vector3d rpy = frames::euler_rpy(q_NB);
      const Eigen::Vector3d sp_W = frames::world_from_ned(tm.sp_p_N);
      double wind[3];
      rig.fans().velocity_W(d->xpos + 3 * airframe, d->time, wind);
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
      for (int i = 0; i < 3; ++i) row[c++] = fsw.gyro_B()[i];
      for (int i = 0; i < 3; ++i) row[c++] = fsw.accel_B()[i];
      log.write_row(row.data());
      ++rows;
      saturated_rows += saturated;
      const int pct = static_cast<int>(100 * ft / s.duration_s);
      if (pct > shown) { progress.advance(pct - shown); shown = pct; }
      if (stop) {
        flown_s = ft;
        break;
      }
    }
  } catch (const SimulationFailure& e) {
    // The message names the simulation time; the log's time is flight time (MuJoCo may have
    // reset mjData's by now).
    std::ostringstream os;
    os << e.what() << " (flight time " << std::fixed << std::setprecision(3) << step_start_ft << " s)";
    failure = os.str();
  }
  log.close();
  if (!failure.empty()) {
    write_sidecar(s, o, rig, seed, "diverged", failure);
    throw std::runtime_error(s.name + ": simulation diverged, log kept in " + (o.out_dir / "log.csv").string() +
                             ": " + failure);
  }
  write_sidecar(s, o, rig, seed, "ok", "");

  RunResult r;
  r.name = s.name;
  r.log_csv = o.out_dir / "log.csv";
  r.flight_time_s = flown_s;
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
