#pragma once
// Measured metrics (issue 14 §1): real data that comes as numbers, not logs — a stand
// calibration, a table in a paper, a flight's summary statistics. Each number carries its
// uncertainty, its source, and how the simulator computes the same quantity; `hongsim gap
// --metrics` (gap/metrics_gap.h) treats them as residual channels. Read strictly: an unknown
// key, a wrong type or an out-of-range value is one line naming the file, the line and the key.
//
//   name: pulsar_lag_angle
//   stand: {revolutions: 20}           # optional: the stand's model, overlays, averaging
//   metrics:
//     - id: gamma0_rise
//       value: 34                       # the measured number
//       sigma: 10                       # its 1-sigma uncertainty (measured or a stated estimate)
//       unit: deg
//       source: PULSAR_PX4 ..., 143 deg at DShot 1050, 177 deg at 1436
//       holdout: false                  # true: kept out of the fit, judges the shrink
//       stand: gamma0_deg               # a stand quantity ...
//       at: {thrust_n: 11.8}            #   at an operating point (thrust_n or throttle)
//       relative_to: {thrust_n: 6.15}   #   optional: minus the same quantity there
//       per: speed_rpm                  #   optional, with relative_to: divided by this one's change
//     - id: hover_current
//       run: ../scenarios/hover.yaml    # ... or a metric of a scenario's run
//       set: [duration=8]               #   --set overrides of the scenario
//       metric: battery_current_mean    #   one of the scenario's metric ids
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stand/stand_rig.h"

namespace hongsim::gap {

// The stand quantities a metric can name, from one operating point's StandCyclic.
const std::vector<std::string>& stand_quantities();

struct StandOperatingPoint {
  enum class By { thrust_n, throttle } by = By::thrust_n;
  double value = 0;
  bool operator<(const StandOperatingPoint& o) const { return by != o.by ? by < o.by : value < o.value; }
  std::string label() const;
};

struct MetricQuery {
  enum class Source { stand, run } source = Source::stand;
  // stand
  std::string quantity;
  StandOperatingPoint at;
  std::optional<StandOperatingPoint> relative_to;
  std::string per;  // empty: not a slope
  // run
  std::filesystem::path scenario;
  std::vector<std::string> sets;
  std::string metric;
  std::string label() const;  // how the simulator computes it, for reports
};

struct MeasuredMetric {
  std::string id, unit, source;
  double value = 0, sigma = 1;
  bool holdout = false;
  MetricQuery query;
};

struct MeasuredStand {
  std::filesystem::path model;                  // resolved; empty: the bundled test_stand.xml
  std::vector<std::filesystem::path> overlays;  // resolved, applied in order
  StandOptions rig;
};

struct MeasuredMetrics {
  std::filesystem::path file;
  std::string name, description;
  MeasuredStand stand;
  std::vector<MeasuredMetric> metrics;
  bool has_stand() const;
  bool has_runs() const;
};

MeasuredMetrics load_measured_metrics(const std::filesystem::path& file);

}  // namespace hongsim::gap
