#include "gap/measured_metrics.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/one_line.h"
#include "sim/model.h"
#include "sim/yaml_reader.h"

namespace hongsim::gap {
namespace {

StandOperatingPoint read_point(MapReader& parent, const std::string& key) {
  const YAML::Node n = parent.get(key);
  MapReader r(n, parent.file(), parent.key_path(key));
  const bool thrust = r.has("thrust_n"), throttle = r.has("throttle");
  if (thrust == throttle) r.fail(n, "key '" + parent.key_path(key) + "': give the operating point as thrust_n or throttle");
  StandOperatingPoint p;
  if (thrust) {
    p.by = StandOperatingPoint::By::thrust_n;
    p.value = r.number("thrust_n", 0, 0.5, 40);  // the stand's rotor: 2.5 N (idle) .. its 30 N maximum
  } else {
    p.by = StandOperatingPoint::By::throttle;
    p.value = r.number("throttle", 0, 0.05, 1);
  }
  r.finish();
  return p;
}

MeasuredMetric read_metric(const YAML::Node& n, const std::string& file, const std::string& where,
                           const std::filesystem::path& dir) {
  MapReader r(n, file, where);
  MeasuredMetric m;
  for (const char* required : {"id", "value", "sigma", "source"})
    if (!r.has(required)) r.fail(n, "key '" + r.key_path(required) + "' is missing");
  m.id = r.text("id", "");
  if (m.id.empty() || m.id.size() > 80 || m.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    r.fail(r.get("id"), "key '" + r.key_path("id") + "': expected lower-case letters, digits and _ (at most 80)");
  m.value = r.number("value", 0, -1e9, 1e9);
  m.sigma = r.number("sigma", 1, 1e-12, 1e9);
  if (!(m.sigma > 0)) r.fail(r.get("sigma"), "key '" + r.key_path("sigma") + "' must be > 0 (a stated uncertainty)");
  m.unit = r.text("unit", "");
  m.source = r.text("source", "");
  if (m.source.empty()) r.fail(r.get("source"), "key '" + r.key_path("source") + "': say where the number comes from");
  m.holdout = r.flag("holdout", false);

  MetricQuery& q = m.query;
  const bool stand = r.has("stand"), run = r.has("run");
  if (stand == run) r.fail(n, "metric '" + io::quoted(m.id, 80) + "': give how the simulator computes it: stand: QUANTITY or run: SCENARIO");
  if (stand) {
    q.source = MetricQuery::Source::stand;
    const auto& allowed = stand_quantities();
    q.quantity = r.text("stand", "", std::set<std::string>(allowed.begin(), allowed.end()));
    if (!r.has("at")) r.fail(n, "key '" + r.key_path("at") + "' is missing (the operating point: {thrust_n: ...} or {throttle: ...})");
    q.at = read_point(r, "at");
    if (r.has("relative_to")) q.relative_to = read_point(r, "relative_to");
    q.per = r.text("per", "", std::set<std::string>(allowed.begin(), allowed.end()));
    if (!q.per.empty() && !q.relative_to) r.fail(r.get("per"), "key '" + r.key_path("per") + "' needs relative_to (a slope between two points)");
    if (q.relative_to && !(q.at < *q.relative_to) && !(*q.relative_to < q.at))
      r.fail(r.get("relative_to"), "key '" + r.key_path("relative_to") + "': the same operating point as 'at'");
  } else {
    q.source = MetricQuery::Source::run;
    q.scenario = dir / r.text("run", "");
    if (!path_exists(q.scenario)) r.fail(r.get("run"), "key '" + r.key_path("run") + "': no file " + io::quoted(q.scenario.string(), 240));
    q.sets = string_list(r, "set");
    if (!r.has("metric")) r.fail(n, "key '" + r.key_path("metric") + "' is missing (one of the scenario's metric ids)");
    q.metric = r.text("metric", "");
  }
  r.finish();
  return m;
}

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

const std::vector<std::string>& stand_quantities() {
  static const std::vector<std::string> q{"gamma0_deg", "k_a_n_m", "thrust_n", "speed_rad_s", "speed_rpm",
                                          "shaft_torque_n_m", "motor_current_a", "battery_current_a", "throttle"};
  return q;
}

std::string StandOperatingPoint::label() const {
  return by == By::thrust_n ? number_text(value) + " N" : "C " + number_text(value);
}

std::string MetricQuery::label() const {
  if (source == Source::run) {
    std::string s = "run " + scenario.filename().string() + ": " + metric;
    for (const auto& set : sets) s += " [" + set + "]";
    return s;
  }
  std::string s = "stand " + quantity + " at " + at.label();
  if (relative_to) s += " - at " + relative_to->label();
  if (!per.empty()) s += ", per change of " + per;
  return s;
}

bool MeasuredMetrics::has_stand() const {
  return std::any_of(metrics.begin(), metrics.end(), [](const auto& m) { return m.query.source == MetricQuery::Source::stand; });
}
bool MeasuredMetrics::has_runs() const {
  return std::any_of(metrics.begin(), metrics.end(), [](const auto& m) { return m.query.source == MetricQuery::Source::run; });
}

MeasuredMetrics load_measured_metrics(const std::filesystem::path& file) {
  const std::string f = io::quoted(file.string(), 240);
  const YAML::Node root = load_yaml_mapping(file, "measured-metrics");
  const std::filesystem::path dir = file.parent_path();
  MapReader r(root, f, "");
  MeasuredMetrics mm;
  mm.file = file;
  mm.name = r.text("name", file.stem().string());
  mm.description = r.text("description", "");
  if (r.has("stand")) {
    MapReader s(r.get("stand"), f, "stand");
    if (s.has("model")) {
      mm.stand.model = resolve_data_path(dir, s.text("model", ""));
      if (!path_exists(mm.stand.model)) s.fail(s.get("model"), "model file not found: " + io::quoted(mm.stand.model.string(), 240));
    }
    mm.stand.overlays = overlay_file_list(s, "overlays", dir);
    mm.stand.rig.revolutions = static_cast<int>(s.number("revolutions", mm.stand.rig.revolutions, 4, 200));
    mm.stand.rig.settle_s = s.number("settle_s", mm.stand.rig.settle_s, 0.05, 5);
    mm.stand.rig.spin_up_s = s.number("spin_up_s", mm.stand.rig.spin_up_s, 0.1, 10);
    s.finish();
  }
  if (!r.has("metrics")) r.fail(root, "key 'metrics' is missing (a list of measured quantities)");
  const YAML::Node list = r.get("metrics");
  if (!list.IsSequence() || list.size() == 0) r.fail(list, "key 'metrics': expected a non-empty list");
  if (list.size() > 1000) r.fail(list, "key 'metrics': more than 1000 metrics");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    mm.metrics.push_back(read_metric(list[i], f, "metrics[" + std::to_string(i) + "]", dir));
    if (!ids.insert(mm.metrics.back().id).second)
      r.fail(list[i], "metric id '" + io::quoted(mm.metrics.back().id, 80) + "' appears twice");
  }
  r.finish();
  const auto train = std::count_if(mm.metrics.begin(), mm.metrics.end(), [](const auto& m) { return !m.holdout; });
  if (train == 0) r.fail(list, "every metric is held out: the fit needs at least one");
  return mm;
}

}  // namespace hongsim::gap
