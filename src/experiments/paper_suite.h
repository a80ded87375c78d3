#pragma once
// `hongsim paper`: every experiment of the paper (scenarios/paper.yaml) for SEA and CEA,
// compared with the paper's numbers using the paper's metric definitions, with plots in the
// style of its figures and the measured elevon saturation behind its explanation.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/runner.h"

namespace hongsim {

struct PaperComparison {
  std::string id, metric, better;                 // better: sea_lower | sea_higher | "" (SEA only)
  std::filesystem::path sea, cea;                 // scenario files (cea may be empty)
  std::optional<double> paper_sea, paper_cea;
  std::optional<double> sim_sea, sim_cea;
  std::optional<bool> direction_matches;
  // Issue 3's required outcome, when it names one: cea/sea >= cea_over_sea_min,
  // sea/cea <= sea_over_cea_max, (SEA only) sim_sea within [sea_min, sea_max], the direction
  // itself (required_direction), or a third run's value >= reference_over_cea_min x CEA's
  // (the attitude take-off: CEA on the ground against CEA on the pedestal).
  std::optional<double> cea_over_sea_min, sea_over_cea_max, sea_min, sea_max;
  bool required_direction = false;
  std::filesystem::path reference;  // scenario file of the third run
  std::optional<double> reference_over_cea_min, sim_reference;
  std::optional<bool> requirement_met;
  // A check of the model against a number of the paper that is not a SEA/CEA comparison
  // (Table I's currents): it agrees when sim_sea is within this fraction of paper_sea.
  std::optional<double> agree_within;
  std::optional<bool> agrees;
  std::string why;  // where the simulation disagrees with the paper: the measured reason
};

struct PaperOptions {
  std::filesystem::path index = "";   // default: bundled scenarios/paper.yaml
  std::filesystem::path out_dir = "out/paper";
  std::vector<std::string> overrides; // --set, applied to every scenario
  std::string rotor_model;            // blade_resolved | quasi_steady; "" = as each scenario says
  int threads = 2;
  bool quiet = false;
  // Optional per-scenario hook (video recording): returns an observer for that run.
  std::function<RunObserver(const Scenario&)> observer_for;
  std::function<void(const Scenario&)> on_run_finished;  // on the thread that ran it
};

struct PaperResult {
  std::vector<PaperComparison> comparisons;
  std::vector<RunResult> runs;
  double wall_time_s = 0;  // the whole suite
};

std::vector<PaperComparison> read_paper_index(const std::filesystem::path& index);
PaperResult run_paper_suite(const PaperOptions& options);

}  // namespace hongsim
