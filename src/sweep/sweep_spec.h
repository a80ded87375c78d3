#pragma once
// A parameter sweep is data (issue 15 §1): a hongsim command, a base scenario, fixed overrides,
// and axes over scenario keys and model-overlay keys, crossed with seeds. Read with the
// scenarios' strictness (sim/yaml_reader.h): an unknown key, a wrong type or an out-of-range value
// is one line naming the file, the line and the key.
//
//   name: hover_mass
//   command: run                  # run (a scenario) | stand (the test stand, overlay axes only)
//                                 # | gap-eval (one job per case: `plan: {seeds: 5, only: flight}`,
//                                 #   `cases: all` or a list of ids; no axes)
//   base: ../hover_sea.yaml       # run: the scenario, relative to this file
//   set: [duration=5]             # run: --set overrides of every job
//   args: [--quick]               # further arguments of every job's command line
//   seeds: [1, 2]                 # run: each point once per seed (default: the scenario's)
//   seed: 7                       # of the random draws
//   axes:                         # the jobs are the cartesian product of the axes
//     - {key: effects.mass_error.delta_kg, values: [0, 0.1]}
//     - {key: effects.wind.steady_m_s, random: {count: 3, lo: [-2, -2, 0], hi: [2, 2, 0]}}
//
// A value is written as YAML (a number, or a list in flow style), as `--set KEY=VALUE` would
// take it. For `stand`, every key is effects.<effect>.<parameter>, written into the job's own
// overlay file.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hongsim::sweep {

struct Axis {
  std::string key;
  std::vector<std::string> values;  // YAML text of each value (drawn ones included)
};

struct SweepSpec {
  std::filesystem::path file;
  std::string name;
  std::string command;               // "run" | "stand"
  std::filesystem::path base;        // run: the scenario (resolved)
  std::vector<std::string> set;      // fixed --set overrides
  std::vector<std::string> args;     // extra arguments
  std::vector<std::optional<std::int64_t>> seeds;  // nullopt: the scenario's own
  std::uint64_t draw_seed = 1;
  std::vector<Axis> axes;
  int gap_eval_seeds = 5;             // gap-eval: the plan's seeds per entry
  std::string gap_eval_only = "all";  // gap-eval: the plan's --only
};

struct Job {
  int index;
  std::string id;                                 // zero-padded index: the job's directory
  std::vector<std::pair<std::string, std::string>> params;  // axis key -> value (YAML text)
  std::optional<std::int64_t> seed;
};

// Throws std::runtime_error (one line: file, line, key) on a bad spec.
SweepSpec load_sweep_spec(const std::filesystem::path& file);
// Every job of the spec in a fixed order (the axes' product, the first axis slowest, then seeds).
std::vector<Job> expand_jobs(const SweepSpec& spec);
// The hongsim command line of a job (without the executable), writing into `out_dir`; for stand
// jobs the overlay the job needs is written into out_dir first.
std::vector<std::string> job_arguments(const SweepSpec& spec, const Job& job, const std::filesystem::path& out_dir);

}  // namespace hongsim::sweep
