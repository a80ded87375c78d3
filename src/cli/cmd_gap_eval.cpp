#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "gap/gap_eval.h"

namespace hongsim::cli {

void add_gap_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "gap-eval", "Score the gap workflow on hidden effects: per library entry a hidden value on its experiment, plus "
                  "null, pair and out-of-library cases; resumable (finished cases are kept)");
  struct Args {
    std::string out = "out/gap_eval", only = "all", model_noise = "off";
    std::vector<std::string> entries, library, sets, cases;
    int seeds = 5, nulls = -1, threads = 2, bootstrap = 100;
    bool no_pairs = false, no_ool = false, quiet = false, summary_only = false, list_cases = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--entries", a->entries, "only these entries' hidden-effect cases (default: all)");
  cmd->add_option("--library-entries", a->library, "what gap may name (default: the whole library)");
  cmd->add_option("--seeds", a->seeds, "cases per entry (and per pair / out-of-library case)")->capture_default_str()->check(CLI::Range(0, 1000));
  cmd->add_option("--nulls", a->nulls, "null cases (default: --seeds)")->check(CLI::Range(0, 1000));
  cmd->add_flag("--no-pairs", a->no_pairs, "skip the pair cases");
  cmd->add_flag("--no-out-of-library", a->no_ool, "skip the out-of-library cases");
  cmd->add_option("--only", a->only, "only the cases on flights or on the stand")
      ->capture_default_str()->check(CLI::IsMember({"all", "flight", "stand"}));
  cmd->add_option("--set", a->sets, "override a key of every flight scenario: KEY=VALUE (e.g. duration=5; stand protocols run as shipped)");
  cmd->add_option("--threads", a->threads, "parallel replays inside each gap run")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--bootstrap", a->bootstrap, "bootstrap resamples per gap run")->capture_default_str()->check(CLI::Range(0, 100000));
  cmd->add_option("--model-noise", a->model_noise, "flights: the gap runs' re-flown model with noise (on) or without (off)")
      ->capture_default_str()->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_flag("--summary-only", a->summary_only, "score the cases finished in --out so far; run none (a campaign's table)");
  cmd->add_option("--case", a->cases, "only this case of the plan, by id (repeatable; a sweep's job)");
  cmd->add_flag("--list-cases", a->list_cases, "print the plan's case ids, one per line, and stop");
  cmd->callback([a] {
    io::require_writable_directory(a->out);
    gap::GapEvalOptions o;
    o.out_dir = a->out;
    o.entries = a->entries;
    o.library_entries = a->library;
    o.seeds = a->seeds;
    o.null_cases = a->nulls;
    o.pairs = !a->no_pairs;
    o.out_of_library = !a->no_ool;
    o.only = a->only;
    o.sets = a->sets;
    o.threads = a->threads;
    o.bootstrap = a->bootstrap;
    o.model_noise = a->model_noise == "on";
    o.quiet = a->quiet;
    o.summary_only = a->summary_only;
    o.cases = a->cases;
    if (a->list_cases) {
      for (const auto& id : gap::gap_eval_case_ids(o)) std::printf("%s\n", id.c_str());
      return;
    }
    const auto j = gap::run_gap_eval(o);
    std::printf("gap-eval: %s\n  -> %s/gap_eval.json, gap_eval.md\n", j["requirements"].dump().c_str(), a->out.c_str());
  });
}

}  // namespace hongsim::cli
