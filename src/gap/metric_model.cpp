#include "gap/metric_model.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "gap/replay.h"
#include "io/one_line.h"
#include "sim/model_variant.h"
#include "sim/params.h"
#include "sim/runner.h"
#include "stand/quasi_steady_calibration.h"
#include "stand/stand_sweep.h"

namespace hongsim::gap {
namespace {

double wrap_deg(double d) { return d - 360.0 * std::floor((d + 180.0) / 360.0); }

std::filesystem::path stand_mjcf(const MeasuredStand& s) { return s.model.empty() ? bundled_model("test_stand.xml") : s.model; }

struct PointResult { double throttle; StandCyclic cyclic; };

double quantity_of(const PointResult& p, const std::string& q) {
  const StandMeasurement& m = p.cyclic.still;
  if (q == "gamma0_deg") return p.cyclic.gamma0_deg;
  if (q == "k_a_n_m") return p.cyclic.k_a;
  if (q == "thrust_n") return m.thrust_n;
  if (q == "speed_rad_s") return std::fabs(m.speed_rad_s);
  if (q == "speed_rpm") return std::fabs(m.speed_rad_s) * 60 / (2 * M_PI);
  if (q == "shaft_torque_n_m") return std::fabs(m.shaft_torque_n_m);
  if (q == "motor_current_a") return m.motor_current_a;
  if (q == "battery_current_a") return m.battery_current_a;
  if (q == "throttle") return p.throttle;
  throw std::logic_error("metric model: unknown stand quantity " + q);
}

}  // namespace

EffectOverlay overlay_on(const mjModel* m, const EffectOverlay& overlay) {
  EffectOverlay out;
  for (const auto& [effect, params] : overlay)
    for (const auto& [param, values] : params)
      if (has_param(m, effect + "." + param)) out[effect][param] = values;
  return out;
}

MetricModel::MetricModel(MeasuredMetrics metrics, EffectOverlay nominal) : metrics_(std::move(metrics)), nominal_(std::move(nominal)) {
  std::vector<const mjModel*> models;
  if (metrics_.has_stand()) {
    stand_model_ = load_model(stand_mjcf(metrics_.stand));
    models.push_back(stand_model_.get());
  }
  std::map<std::pair<std::string, std::vector<std::string>>, int> flight_index;
  for (const MeasuredMetric& m : metrics_.metrics) {
    if (m.query.source == MetricQuery::Source::stand) {
      flight_of_.push_back(-1);
      continue;
    }
    const auto key = std::make_pair(m.query.scenario.lexically_normal().string(), m.query.sets);
    auto it = flight_index.find(key);
    if (it == flight_index.end()) {
      Flight f{load_scenario(m.query.scenario, m.query.sets), nullptr};
      f.model = load_model(f.scenario.model);
      for (const auto& ov : f.scenario.overlays) apply_overlay_file(f.model.get(), ov);
      it = flight_index.emplace(key, static_cast<int>(flights_.size())).first;
      flights_.push_back(std::move(f));
      models.push_back(flights_.back().model.get());
    }
    const Scenario& s = flights_[it->second].scenario;
    bool found = false;
    std::string ids;
    for (const MetricSpec& spec : s.metrics) {
      found = found || spec.id == m.query.metric;
      ids += (ids.empty() ? "" : ", ") + spec.id;
    }
    if (!found)
      throw std::runtime_error(io::quoted(metrics_.file.string(), 240) + ": metric '" + m.id + "': scenario " +
                               io::quoted(s.file.string(), 240) + " has no metric '" + io::quoted(m.query.metric, 80) +
                               "' (it has: " + io::quoted(ids, 400) + ")");
    flight_of_.push_back(it->second);
  }
  for (const auto& [effect, params] : nominal_)
    for (const auto& [param, values] : params) {
      bool somewhere = false;
      for (const mjModel* mm : models) somewhere = somewhere || has_param(mm, effect + "." + param);
      if (!somewhere) throw std::runtime_error("gap --metrics: the --model overlay sets '" + effect + "." + param + "', which none of the metrics' models has");
    }
}

std::vector<const mjModel*> MetricModel::models() const {
  std::vector<const mjModel*> out;
  if (stand_model_) out.push_back(stand_model_.get());
  for (const Flight& f : flights_) out.push_back(f.model.get());
  return out;
}

std::vector<double> MetricModel::evaluate_stand(const EffectOverlay& extra, const std::vector<bool>& wanted) const {
  const MeasuredStand& st = metrics_.stand;
  ModelPtr model = load_model_with_overlays(stand_mjcf(st), [&](mjModel* m) {
    for (const auto& ov : st.overlays) apply_overlay_file(m, ov);
    apply_overlay(m, overlay_on(m, nominal_), "--model overlays");
    apply_overlay(m, overlay_on(m, extra), "library effects");
  });
  StandRig rig(std::move(model), st.rig);
  std::map<StandOperatingPoint, PointResult> points;
  auto at = [&](const StandOperatingPoint& p) -> const PointResult& {
    auto it = points.find(p);
    if (it != points.end()) return it->second;
    const double c = p.by == StandOperatingPoint::By::thrust_n ? find_throttle_for_thrust(rig, p.value) : p.value;
    return points.emplace(p, PointResult{c, measure_stand_cyclic(rig, c, 0, rig.spin_sign())}).first->second;
  };
  std::vector<double> out(metrics_.metrics.size(), NAN);
  for (std::size_t i = 0; i < metrics_.metrics.size(); ++i) {
    const MetricQuery& q = metrics_.metrics[i].query;
    if (q.source != MetricQuery::Source::stand || !wanted[i]) continue;
    double v = quantity_of(at(q.at), q.quantity);
    if (q.relative_to) {
      v -= quantity_of(at(*q.relative_to), q.quantity);
      if (q.quantity == "gamma0_deg") v = wrap_deg(v);
      if (!q.per.empty()) {
        const double d = quantity_of(at(q.at), q.per) - quantity_of(at(*q.relative_to), q.per);
        if (std::fabs(d) < 1e-12) throw std::runtime_error("metric '" + metrics_.metrics[i].id + "': " + q.per + " does not change between the two points");
        v /= d;
      }
    }
    out[i] = v;
  }
  return out;
}

std::vector<double> MetricModel::evaluate(const EffectOverlay& extra, const std::filesystem::path& work,
                                          const std::vector<int>* only) const {
  const std::size_t n = metrics_.metrics.size();
  std::vector<bool> wanted(n, only == nullptr);
  if (only)
    for (int i : *only) wanted.at(i) = true;
  bool stand_wanted = false;
  std::vector<bool> flight_wanted(flights_.size(), false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!wanted[i]) continue;
    if (flight_of_[i] < 0) stand_wanted = true;
    else flight_wanted[flight_of_[i]] = true;
  }
  std::vector<double> out = stand_wanted ? evaluate_stand(extra, wanted) : std::vector<double>(n, NAN);
  for (std::size_t f = 0; f < flights_.size(); ++f) {
    if (!flight_wanted[f]) continue;
    Scenario s = flights_[f].scenario;
    s.effects = merge_overlays(merge_overlays(s.effects, overlay_on(flights_[f].model.get(), nominal_)),
                               overlay_on(flights_[f].model.get(), extra));
    RunOptions ro;
    ro.out_dir = work / ("run" + std::to_string(f));
    ro.quiet = true;
    ro.plots = false;
    const RunResult r = run_scenario(s, ro);
    for (std::size_t i = 0; i < metrics_.metrics.size(); ++i) {
      if (flight_of_[i] != static_cast<int>(f) || !wanted[i]) continue;
      const MeasuredMetric& m = metrics_.metrics[i];
      for (const MetricResult& mr : r.metrics)
        if (mr.id == m.query.metric) out[i] = mr.value;
      if (!std::isfinite(out[i]))
        throw std::runtime_error("metric '" + m.id + "': " + s.name + " ended before its metric '" + m.query.metric + "' was reached");
    }
    std::error_code ec;
    std::filesystem::remove_all(ro.out_dir, ec);
  }
  return out;
}

double MetricModel::residual(int metric, double simulated) const {
  const MeasuredMetric& m = metrics_.metrics.at(metric);
  const double r = m.value - simulated;
  const bool absolute_angle = m.query.source == MetricQuery::Source::stand && m.query.quantity == "gamma0_deg" && !m.query.relative_to;
  return absolute_angle ? wrap_deg(r) : r;
}

}  // namespace hongsim::gap
