#include <cstdio>
#include <stdexcept>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "gap/gap_workflow.h"

namespace hongsim::cli {

void add_gap_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "gap", "Find where the model and a measured flight or stand log disagree, name the missing effect from gap/library.yaml, fit it "
             "(Ceres, simulator in the loop), write it as a model overlay and show the gap shrink on held-out data");
  struct Args {
    std::string measured, metrics, scenario, stand, holdout, out = "out/gap", library, compare = "both", model_noise = "off";
    std::vector<std::string> models, sets, entries;
    int threads = 2, bootstrap = 200, max_iterations = 8;
    double alpha = 1e-3, rate = 50;
    std::int64_t model_seed = 7001;
    bool quiet = false, no_plots = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--measured", a->measured,
                  "measured flight log (CSV, DESIGN 7 columns; servo_pos optional), or with --stand a stand log "
                  "(t, C, A, phi, rotor_angle, rotor_speed, force_xyz, torque_xyz, battery_v, battery_a)")
      ->check(CLI::ExistingFile);
  auto* metrics = cmd->add_option("--metrics", a->metrics,
                                  "or: measured metrics (YAML: value, sigma, source and how the simulator computes each; "
                                  "measured/*.yaml), the experiments named in the file")
                      ->check(CLI::ExistingFile);
  auto* scenario = cmd->add_option("--scenario", a->scenario, "the flight the log comes from (scenario YAML)")->check(CLI::ExistingFile);
  auto* stand = cmd->add_option("--stand", a->stand, "or: the stand protocol the stand log comes from (YAML)")->check(CLI::ExistingFile);
  scenario->excludes(stand);
  stand->excludes(scenario);
  metrics->excludes(scenario)->excludes(stand);
  cmd->add_option("--compare", a->compare,
                  "flights: output (re-flown closed loop), equation (model driven along the measured trajectory) or both")
      ->capture_default_str()->check(CLI::IsMember({"output", "equation", "both"}));
  cmd->add_option("--model", a->models, "model overlay(s) over the scenario: the nominal model (repeatable)")->check(CLI::ExistingFile);
  cmd->add_option("--holdout", a->holdout, "a second measured log of the same experiment for the shrink (else: the last 30 %)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--set", a->sets, "override a scenario or protocol key: KEY=VALUE (repeatable)");
  cmd->add_option("--library", a->library, "effect library (default: the bundled gap/library.yaml)")->check(CLI::ExistingFile);
  cmd->add_option("--entries", a->entries, "only these library entries");
  cmd->add_option("--threads", a->threads, "parallel replays")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--alpha", a->alpha, "significance level")->capture_default_str()->check(CLI::Range(1e-12, 0.5));
  cmd->add_option("--bootstrap", a->bootstrap, "bootstrap resamples for the confidences")->capture_default_str()->check(CLI::Range(0, 100000));
  cmd->add_option("--max-iterations", a->max_iterations, "Ceres iterations")->capture_default_str()->check(CLI::Range(1, 100));
  cmd->add_option("--grid-rate", a->rate, "comparison grid, Hz")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--model-seed", a->model_seed, "noise seed of the model's replays")->capture_default_str()->check(CLI::Range(0, 1 << 30));
  cmd->add_option("--model-noise", a->model_noise,
                  "flights: on re-flies the model with sensor and estimator noise (the replays' seed), off without")
      ->capture_default_str()->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_flag("--no-plots", a->no_plots, "skip the PNG plots");
  cmd->callback([a] {
    io::require_writable_directory(a->out);
    gap::GapOptions o;
    o.measured = a->measured;
    o.metrics = a->metrics;
    if (a->measured.empty() == a->metrics.empty()) throw std::runtime_error("gap: give the measured data with --measured or --metrics");
    if (!a->metrics.empty() && !a->holdout.empty())
      throw std::runtime_error("gap: --holdout is for logs; held-out metrics are marked 'holdout: true' in the metrics file");
    if (a->measured.size() && a->scenario.empty() && a->stand.empty())
      throw std::runtime_error("gap: give the experiment with --scenario or --stand");
    o.scenario = a->scenario;
    o.stand_protocol = a->stand;
    o.compare = a->compare;
    o.model_noise = a->model_noise == "on";
    o.holdout = a->holdout;
    o.out_dir = a->out;
    for (const auto& m : a->models) o.model_overlays.push_back(m);
    o.sets = a->sets;
    o.library = a->library;
    o.entries = a->entries;
    o.threads = a->threads;
    o.selection.alpha = a->alpha;
    o.selection.bootstrap = a->bootstrap;
    o.max_iterations = a->max_iterations;
    o.grid_rate_hz = a->rate;
    o.model_seed = static_cast<std::uint64_t>(a->model_seed);
    o.quiet = a->quiet;
    o.plots = !a->no_plots;
    const gap::GapResult r = gap::run_gap(o);
    std::printf("gap: verdict %s", r.verdict.c_str());
    for (const auto& e : r.named) {
      std::printf("; %s", e.name.c_str());
      for (std::size_t i = 0; i < e.keys.size(); ++i) std::printf(" %s = %.4g +- %.2g", e.keys[i].c_str(), e.values[i], e.sigma[i]);
      std::printf(" (confidence %.2f)", e.confidence);
    }
    std::printf("\n  held-out gap shrink %.1f %%, %.1f s\n  -> %s/report.md, gap.json, overlay.yaml\n", 100 * r.shrink, r.wall_s,
                a->out.c_str());
  });
}

}  // namespace hongsim::cli
