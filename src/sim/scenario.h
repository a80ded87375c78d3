#pragma once
// A scenario is data (DESIGN §3): which model and overlays, which actuation (mixer plugin),
// controller parameters by PX4 name, initial state, setpoint schedule, disturbances,
// duration, seed and the metrics to compute. Loaded from YAML; every unknown key, wrong
// type or out-of-range value is an error naming the file, the line and the key.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fsw/state_estimator.h"
#include "sim/model_overlay.h"

namespace hongsim {

struct FanSpec {
  std::array<double, 3> position_W{0, 0, 1};   // jet exit centre, m
  std::array<double, 3> direction_W{1, 0, 0};  // blowing direction (normalised on load)
  double speed_at_1m = 4.5;                    // m/s on the axis, 1 m from the exit (paper)
  double diameter = 0.4;                       // m, exit diameter
  double on_s = 0, off_s = 1e9;                // switched on/off at these times
  // Spin-up/down: the exit velocity ramps over this long. Estimate: a 0.45 m AC desk fan
  // (shaded-pole or PSC motor driving ~0.3 kg of blades) reaches full speed in 2-3 s.
  double ramp_s = 2.0;
};

struct Waypoint {
  double t;                           // s, the setpoint jumps here
  std::array<double, 3> position_W;   // m
  double yaw_deg;                     // paper yaw of the body (NED), deg
};

struct TrajectorySpec {
  // hold | steps | figure8 | takeoff | transition | cruise
  std::string type = "hold";
  std::vector<Waypoint> waypoints;    // hold (one) and steps
  // figure8: length along world x, width along y, centre, cycles, period, slow first/last cycles
  std::array<double, 3> center_W{0, 0, 1};
  double length = 2.0, width = 1.0, period = 5.0, ramp_period = 7.5, start_s = 2.0;
  int cycles = 4;
  bool yaw_along_velocity = false;
  // takeoff: climb to height from the ground in climb_s (position mode), or a manual
  // throttle ramp to throttle_end over ramp_s (attitude mode)
  double height = 1.0, climb_s = 4.0, throttle_end = 0.7, ramp_s = 2.0;
  // transition: pitch to pitch_deg starting at start_s at pitch_rate_deg_s, then fly on
  double pitch_deg = -65, pitch_rate_deg_s = 30;
  // cruise (position mode): from start_s accelerate along the start heading to `speed` over
  // accel_s (smoothstep in speed), then fly on at it, level
  double speed = 9.0, accel_s = 4.0;
};

struct MetricSpec {
  std::string id;        // e.g. "yaw_err_median_deg"
  std::string signal;    // pos_err_norm, x_err, y_err, z_err, roll_err, pitch_err, yaw_err, speed, pitch, elevon_saturated
  std::string stat;      // median_abs, max_abs, max, min, final, mean, rms
  double from_s = 0, to_s = 1e9;
  double scale = 1;      // unit conversion of the value (e.g. 100 for cm)
};

struct Scenario {
  std::filesystem::path file;
  std::string name, experiment;
  std::filesystem::path model;                 // resolved path
  std::vector<std::filesystem::path> overlays; // resolved paths
  EffectOverlay effects;                       // inline overlay
  std::string actuation = "sea";               // mixer plugin name
  std::map<std::string, double> mixer;         // plugin config overrides
  // `hongsim stand` output (stand.json): its K_a and gamma0 at the throttle nearest hover
  // replace the MJCF's mixer.K_a / mixer.gamma0_deg (the scenario's `mixer:` still wins).
  std::filesystem::path mixer_from_stand;
  // The rotor model (DESIGN §10): blade_resolved (the jointed hubs) or quasi_steady (the
  // mixer's own assumptions, sim/quasi_steady_model.h), calibrated by the `hongsim stand`
  // result rotor_from_stand (default: the bundled mjcf/stand.json).
  std::string rotor_model = "blade_resolved";
  std::filesystem::path rotor_from_stand;
  std::map<std::string, double> control;       // PX4 parameter overrides
  EstimatorParams estimator;                   // `estimator:` (mocap/EKF stand-in noise)
  std::string control_mode = "position";       // position | attitude
  std::string start = "ground";                // ground | pedestal | air
  std::array<double, 3> start_position_W{0, 0, 0};  // x, y (z from the start surface or given for air)
  double start_yaw_deg = 0;
  double duration_s = 10;
  // > 0: the flight ends when the vehicle's speed first reaches this (m/s), before the
  // duration if so: an experiment the paper ended at a speed (the transition, 9.6 m/s).
  double stop_at_speed_m_s = 0;
  double log_rate_hz = 200;
  std::uint64_t seed = 1;
  // A fault injected for reliability tests (issue 16 §4, `fault: {effect: wing_aero, at: 1.0}`):
  // from `fault_at_s` of flight time on, the named effect writes a NaN force; the run must stop
  // with a message naming it and the time, and keep its log. Empty: none.
  std::string fault_effect;
  double fault_at_s = 0;
  TrajectorySpec trajectory;
  std::vector<FanSpec> fans;
  std::vector<MetricSpec> metrics;
};

// Loads a scenario. `overrides` are KEY=VALUE strings (--set), KEY a dotted path into the
// YAML document (e.g. control.MC_PITCHRATE_P=0.2, duration=5); they are applied before
// validation. Relative model/overlay paths resolve against the scenario file's directory,
// then the bundled mjcf/ folder.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace hongsim
