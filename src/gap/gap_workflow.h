#pragma once
// `hongsim gap` (issue 12 §3, DESIGN §9): find where the model and a measured flight disagree,
// name the missing effect from the library, fit it, and show the gap shrink on data the fit
// never saw.
//   1. Compare   - the measured experiment re-flown closed loop in the model (output error),
//                  logged as the aircraft logs; per channel the residual against the noise
//                  floor, the floor being the model's own seed-to-seed spread.
//   2. Localise  - significant channels, the time windows and the regime (height, speed,
//                  throttle, elevon, cyclic, rotor speed, input rate) where the residual lives.
//   3. Name      - sensitivities of the replay to every library entry (finite differences, in
//                  parallel), stepwise selection with partial F and BIC (gap/selection.h).
//   4. Add       - Ceres fit of the named entries with the simulator in the loop (gap/fit.h),
//                  written as a model overlay.
//   5. Shrink    - the gap before and after on the held-out log (or the held-out last part of
//                  the measured one).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gap/effect_library.h"
#include "gap/selection.h"
#include "sim/model_overlay.h"

namespace hongsim::gap {

struct GapOptions {
  std::filesystem::path measured, out_dir;
  // Or: measured metrics (gap/measured_metrics.h) instead of a log; the experiment is then in
  // the file (gap/metrics_gap.h), and scenario, stand_protocol, compare and holdout are unused.
  std::filesystem::path metrics;
  // The experiment the record comes from: a flight scenario, or a stand protocol
  // (gap/stand_protocol.h), whose record is then a stand log (gap/stand_log.h). One of the two.
  std::filesystem::path scenario, stand_protocol;
  // Flights: "output" (re-flown closed loop), "equation" (the model driven along the measured
  // trajectory, gap/equation_error.h) or "both" (their channels side by side).
  std::string compare = "both";
  std::filesystem::path holdout;                     // empty: hold out the measured log's last part
  std::vector<std::filesystem::path> model_overlays; // the nominal model: scenario + these
  std::vector<std::string> sets;                     // --set on the scenario or protocol
  std::filesystem::path library;                     // empty: the bundled gap/library.yaml
  std::vector<std::string> entries;                  // restrict the library to these (empty: all)
  int threads = 2;
  std::uint64_t model_seed = 7001;  // the replays' noise; never the measured run's (unknown) seed
  // Flights: true re-flies the model with sensor and estimator noise from model_seed, false
  // (default) without (gap/flight_experiment.h).
  bool model_noise = false;
  double grid_rate_hz = 50;         // comparison grid
  double holdout_fraction = 0.3;    // without --holdout
  SelectionOptions selection;
  // A significant remainder of more than this share of the first excess makes a fit
  // "unexplained": the share an entry must remove to be named (selection.min_share), so a
  // remainder that would have been named, had an entry explained it, is not waved through.
  double unexplained_fraction = 0.05;
  int max_iterations = 8;
  bool quiet = false, plots = true;
};

struct NamedEffect {
  std::string name;
  std::vector<std::string> keys;    // one per fitted component ("com_offset.offset_B_m[0]")
  std::vector<double> values, sigma;
  double confidence = 0;
};

struct GapResult {
  std::string verdict;              // named | none | unexplained
  std::vector<NamedEffect> named;
  double shrink = 0;
  double wall_s = 0;
  nlohmann::json json;              // what gap.json holds
};

// Throws std::runtime_error with a one-line reason on bad input.
GapResult run_gap(const GapOptions& options);

// What both workflows start from: the options' library (the bundled one unless given),
// restricted to options.entries; and the nominal model's overlay (the --model files, in order).
EffectLibrary gap_library(const GapOptions& options);
EffectOverlay nominal_overlay(const GapOptions& options);

}  // namespace hongsim::gap
