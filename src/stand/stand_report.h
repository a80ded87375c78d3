#pragma once
// Outputs of `hongsim stand`: stand.json, the PNG plots and report.md - the hinge-dynamics
// validation of every assumption the paper's SEA mixer makes.
#include <filesystem>

#include "stand/stand_sweep.h"

namespace hongsim {

// Derived per-throttle numbers shared by stand.json and the report.
struct ThrottleSummary {
  double thrust_change_at_a02, speed_droop_at_a02;
  double roll_coupling, yaw_coupling, roll_yaw_coupling;  // at A = 0.1, relative to the moment
  double linear_limit_amplitude;  // first A where |M| falls 10 % below K_a*A (NaN: never)
};
ThrottleSummary summarize(const ThrottleResult& t, double spin_sign);

void write_stand_outputs(const StandSweepResult& r, const StandSweepOptions& o,
                         const std::filesystem::path& out_dir);

}  // namespace hongsim
