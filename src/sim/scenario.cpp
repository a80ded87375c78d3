#include "sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/one_line.h"
#include "sim/model.h"
#include "sim/yaml_reader.h"

namespace hongsim {
namespace {

Waypoint read_waypoint(const YAML::Node& n, const std::string& file, const std::string& where) {
  MapReader r(n, file, where);
  Waypoint w{r.number("t", 0, 0), r.vec3("position", {0, 0, 1}), r.number("yaw_deg", 0, -360, 360)};
  r.finish();
  return w;
}

// Mappings merge key by key (the derived file wins); anything else is replaced.
YAML::Node merge(const YAML::Node& base, const YAML::Node& derived) {
  if (!base.IsMap() || !derived.IsMap()) return YAML::Clone(derived);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : derived) {
    const std::string k = kv.first.as<std::string>();
    out[k] = out[k] ? merge(out[k], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

YAML::Node load_yaml(const std::filesystem::path& file, int depth) {
  if (depth > 8) throw std::runtime_error(io::quoted(file.string(), 240) + ": 'base' chain too deep (a cycle?)");
  YAML::Node root = load_yaml_mapping(file, "scenario");
  // A scenario may derive from others ("base: [common/sea.yaml, figure8.yaml]", merged in
  // order) and change a few keys.
  if (const YAML::Node base = root["base"]) {
    std::vector<std::string> files;
    if (base.IsSequence())
      for (const auto& b : base) files.push_back(b.as<std::string>());
    else
      files.push_back(base.as<std::string>());
    YAML::Node merged(YAML::NodeType::Map);
    for (const auto& b : files) merged = merge(merged, load_yaml(file.parent_path() / b, depth + 1));
    merged = merge(merged, root);
    merged.remove("base");
    return merged;
  }
  return root;
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml(file, 0);
  for (const auto& o : overrides) apply_override(root, o, file.string());

  const std::string f = file.string();
  const std::filesystem::path dir = file.parent_path();
  MapReader r(root, f, "");
  Scenario s;
  s.file = file;
  s.name = r.text("name", file.stem().string());
  s.experiment = r.text("experiment", s.name);
  s.model = resolve_data_path(dir, r.text("model", "hong_he.xml"));
  if (!path_exists(s.model)) r.fail(r.get("model"), "model file not found: " + io::quoted(s.model.string(), 240));
  if (r.has("overlays")) {
    for (const auto& n : r.get("overlays")) s.overlays.push_back(resolve_data_path(dir, n.as<std::string>()));
  }
  s.effects = read_inline_effects(r, "effects");
  s.actuation = r.text("actuation", "sea");
  s.mixer = number_map(r, "mixer");
  if (r.has("mixer_from_stand")) {
    // Relative to the scenario's folder, else to the working directory (a fresh stand run).
    const std::filesystem::path given = r.text("mixer_from_stand", "");
    s.mixer_from_stand = given.is_absolute() || path_exists(dir / given) ? dir / given : given;
    if (!path_exists(s.mixer_from_stand))
      r.fail(r.get("mixer_from_stand"), "stand result not found: " + io::quoted(s.mixer_from_stand.string(), 240));
  }
  s.rotor_model = r.text("rotor_model", "blade_resolved", {"blade_resolved", "quasi_steady"});
  if (r.has("rotor_from_stand")) {
    const std::filesystem::path given = r.text("rotor_from_stand", "");
    s.rotor_from_stand = given.is_absolute() || path_exists(dir / given) ? dir / given : given;
    if (!path_exists(s.rotor_from_stand))
      r.fail(r.get("rotor_from_stand"), "stand result not found: " + io::quoted(s.rotor_from_stand.string(), 240));
    if (s.rotor_model != "quasi_steady")
      r.fail(r.get("rotor_from_stand"), "calibrates the quasi_steady rotor: needs rotor_model: quasi_steady");
  }
  s.control = number_map(r, "control");
  if (r.has("estimator")) {
    MapReader e(r.get("estimator"), f, "estimator");
    EstimatorParams& p = s.estimator;
    p.mocap_rate_hz = e.number("mocap_rate_hz", p.mocap_rate_hz, 1, 1000);
    p.mocap_latency_s = e.number("mocap_latency_s", p.mocap_latency_s, 0, 0.05);  // history 64 ms
    p.mocap_noise_m = e.number("mocap_noise_m", p.mocap_noise_m, 0, 0.1);
    p.velocity_noise_m_s = e.number("velocity_noise_m_s", p.velocity_noise_m_s, 0, 1);
    p.velocity_noise_tau_s = e.number("velocity_noise_tau_s", p.velocity_noise_tau_s, 0, 10);
    p.attitude_noise_rad = e.number("attitude_noise_deg", p.attitude_noise_rad * 180 / M_PI, 0, 10) * M_PI / 180;
    e.finish();
  }
  s.control_mode = r.text("control_mode", "position", {"position", "attitude"});
  s.duration_s = r.number("duration", 10, 0.01, 3600);
  s.stop_at_speed_m_s = r.number("stop_at_speed", 0, 0, 100);
  s.log_rate_hz = r.number("log_rate_hz", 200, 1, 1000);
  s.seed = static_cast<std::uint64_t>(r.number("seed", 1, 0, 1e15));
  if (r.has("fault")) {
    MapReader fr(r.get("fault"), f, "fault");
    s.fault_effect = fr.text("effect", "", {"blade_element", "quasi_steady_rotor", "motor_esc", "servo", "wing_aero", "body_aero",
                                            "ground_pitch_disturbance"});
    if (s.fault_effect.empty()) fr.fail(r.get("fault"), "key 'fault.effect' is missing (the effect that fails)");
    s.fault_at_s = fr.number("at", 0, 0, 3600);
    fr.finish();
  }

  if (r.has("start")) {
    MapReader st(r.get("start"), f, "start");
    s.start = st.text("on", "ground", {"ground", "pedestal", "air"});
    s.start_position_W = st.vec3("position", {0, 0, 0});
    s.start_yaw_deg = st.number("yaw_deg", 0, -360, 360);
    st.finish();
  }

  if (r.has("trajectory")) {
    MapReader t(r.get("trajectory"), f, "trajectory");
    TrajectorySpec& tr = s.trajectory;
    tr.type = t.text("type", "hold", {"hold", "steps", "figure8", "takeoff", "transition", "cruise"});
    if (t.has("waypoints")) {
      int i = 0;
      for (const auto& n : t.get("waypoints"))
        tr.waypoints.push_back(read_waypoint(n, f, "trajectory.waypoints[" + std::to_string(i++) + "]"));
    }
    tr.center_W = t.vec3("center", tr.center_W);
    tr.length = t.number("length", tr.length, 0, 100);
    tr.width = t.number("width", tr.width, 0, 100);
    tr.period = t.number("period", tr.period, 0.5, 600);
    tr.ramp_period = t.number("ramp_period", tr.ramp_period, 0.5, 600);
    tr.start_s = t.number("start", tr.start_s, 0, 3600);
    tr.cycles = static_cast<int>(t.number("cycles", tr.cycles, 1, 100));
    tr.yaw_along_velocity = t.flag("yaw_along_velocity", tr.yaw_along_velocity);
    tr.height = t.number("height", tr.height, 0, 100);
    tr.climb_s = t.number("climb_time", tr.climb_s, 0.1, 600);
    tr.throttle_end = t.number("throttle_end", tr.throttle_end, 0, 1);
    tr.ramp_s = t.number("ramp_time", tr.ramp_s, 0.01, 600);
    tr.pitch_deg = t.number("pitch_deg", tr.pitch_deg, -90, 90);
    tr.pitch_rate_deg_s = t.number("pitch_rate_deg_s", tr.pitch_rate_deg_s, 1, 1000);
    tr.speed = t.number("speed", tr.speed, 0, 40);
    tr.accel_s = t.number("accel_time", tr.accel_s, 0.1, 600);
    t.finish();
    if ((tr.type == "hold" || tr.type == "steps") && tr.waypoints.empty())
      t.fail(r.get("trajectory"), "trajectory '" + tr.type + "' needs waypoints");
  }

  if (r.has("fans")) {
    int i = 0;
    for (const auto& n : r.get("fans")) {
      MapReader fr(n, f, "fans[" + std::to_string(i++) + "]");
      FanSpec fan;
      fan.position_W = fr.vec3("position", fan.position_W);
      fan.direction_W = fr.vec3("direction", fan.direction_W);
      const double norm = std::hypot(fan.direction_W[0], fan.direction_W[1], fan.direction_W[2]);
      if (norm < 1e-9) fr.fail(n, "fan direction must not be zero");
      for (double& c : fan.direction_W) c /= norm;
      fan.speed_at_1m = fr.number("speed_at_1m", fan.speed_at_1m, 0, 50);
      fan.diameter = fr.number("diameter", fan.diameter, 0.05, 3);
      fan.on_s = fr.number("on", 0, 0);
      fan.off_s = fr.number("off", 1e9, 0);
      fan.ramp_s = fr.number("ramp", fan.ramp_s, 0, 30);
      fr.finish();
      s.fans.push_back(fan);
    }
  }

  if (r.has("metrics")) {
    int i = 0;
    for (const auto& n : r.get("metrics")) {
      MapReader mr(n, f, "metrics[" + std::to_string(i++) + "]");
      MetricSpec m;
      m.id = mr.text("id", "");
      if (m.id.empty()) mr.fail(n, "metric needs an id");
      m.signal = mr.text("signal", "", {"pos_err_norm", "x_err", "y_err", "z_err", "roll_err", "pitch_err",
                                        "yaw_err", "speed", "pitch", "roll", "yaw", "elevon_saturated",
                                        "pos_x", "pos_y", "pos_z", "battery_a", "thrust_cmd"});
      m.stat = mr.text("stat", "", {"median_abs", "max_abs", "max", "min", "final", "mean", "rms"});
      m.from_s = mr.number("from", 0, 0);
      m.to_s = mr.number("to", 1e9, 0);
      m.scale = mr.number("scale", 1, 1e-6, 1e6);
      mr.finish();
      s.metrics.push_back(m);
    }
  }
  r.finish();
  return s;
}

}  // namespace hongsim
