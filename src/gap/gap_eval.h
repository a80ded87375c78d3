#pragma once
// `hongsim gap-eval` (issue 12 §5): the gap workflow scored on data with known hidden effects.
// For each library entry and seed, a hidden value drawn from the entry's range is flown on the
// entry's first experiment (`hongsim synth`, plus a held-out flight with another seed), `gap`
// runs on the nominal model (every entry at its absent value) and is scored: named first,
// parameter error, held-out shrink. Also null cases (noise only), pairs (two effects on
// different axes) and out-of-library cases (a change to the model's MJCF parameters that no
// entry models, where the honest answer is "unexplained"). Resumable: a case whose score.json
// holds a result is not run again; one that failed is.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hongsim::gap {

struct GapEvalOptions {
  std::filesystem::path out_dir;
  std::vector<std::string> entries;  // hidden-effect cases for these entries (empty: all)
  std::vector<std::string> library_entries;  // what gap may name (empty: the whole library)
  int seeds = 5;                     // cases per entry
  int null_cases = -1;               // -1: `seeds`
  bool pairs = true, out_of_library = true;
  std::string only = "all";          // all | flight | stand: the cases whose experiment is of this kind
  std::vector<std::string> sets;     // --set on every flight scenario (e.g. duration=5 for a quick run)
  int threads = 2;
  int bootstrap = 100;
  // Flights: the gap runs' re-flown model (GapOptions::model_noise). A flight case scored with
  // the other setting is run again (and counted as still to run by a summary).
  bool model_noise = false;
  bool quiet = false;
  bool summary_only = false;         // score the finished cases only; run nothing (campaigns)
  std::vector<std::string> cases;    // only these cases of the plan, by id (a sweep's jobs)
};

// The ids of the plan's cases, in order (what --case takes).
std::vector<std::string> gap_eval_case_ids(const GapEvalOptions& options);

// Writes DIR/gap_eval.json and DIR/gap_eval.md; returns the JSON.
nlohmann::json run_gap_eval(const GapEvalOptions& options);

}  // namespace hongsim::gap
