#pragma once
// `hongsim run`: one scenario from YAML to log.csv (DESIGN §7), log.json, metrics.json and
// plots. The loop per physics step is mj_step1 -> flight software -> effects -> mj_step2;
// the log is flushed row by row, so a diverging run stops with a message and keeps
// everything written until then.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/scenario.h"

namespace hongsim {

class Simulation;
class FlightSoftware;
// last_step: the flight ends with this step (its duration, or the scenario's stop_at_speed).
using RunObserver =
    std::function<void(const Simulation&, const FlightSoftware&, double flight_time, bool last_step)>;

struct RunOptions {
  std::filesystem::path out_dir = "out/run";
  std::optional<std::uint64_t> seed;  // overrides the scenario's
  bool quiet = false;
  bool plots = true;
  // Called after every physics step (e.g. the video recorder); must not modify the data.
  RunObserver observer;
};

struct RunResult {
  std::string name;
  std::vector<MetricResult> metrics;
  double flight_time_s = 0;
  double elevon_saturated_fraction = 0;   // share of log rows with an elevon at its limit
  std::filesystem::path log_csv;
  std::string error;  // set by callers that keep going after a failed run (paper suite)
};

// Throws std::runtime_error on bad input or divergence (after writing what it could).
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace hongsim
