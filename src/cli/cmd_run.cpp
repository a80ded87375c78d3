#include <cmath>
#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "render/scenario_video.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace hongsim::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Fly one scenario: log.csv (DESIGN 7), log.json, metrics.json, plots");
  struct Args {
    std::string scenario, out = "out/run";
    std::vector<std::string> sets;
    std::int64_t seed = -1;
    bool quiet = false, no_plots = false;
    render::ScenarioVideoOptions video;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scenario", a->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--set", a->sets, "override a scenario key: KEY=VALUE (dotted path, repeatable)");
  cmd->add_option("--seed", a->seed, "random seed (overrides the scenario's)");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_flag("--no-plots", a->no_plots, "skip the PNG plots");
  add_video_options(*cmd, a->video);
  cmd->callback([a] {
    io::require_writable_directory(a->out);
    const Scenario s = load_scenario(a->scenario, a->sets);
    RunOptions o;
    o.out_dir = a->out;
    o.quiet = a->quiet;
    o.plots = !a->no_plots;
    if (a->seed >= 0) o.seed = static_cast<std::uint64_t>(a->seed);
    std::unique_ptr<render::ScenarioVideo> video;
    if (!a->video.video.empty() || !a->video.strobe.empty()) {
      video = std::make_unique<render::ScenarioVideo>(s, a->video);  // checks outputs first
      o.observer = video->observer();
    }
    const RunResult r = run_scenario(s, o);
    if (video) video->finish();
    std::printf("run %s: %.1f s flown, elevons saturated %.1f %% of the time\n", r.name.c_str(), r.flight_time_s,
                100 * r.elevon_saturated_fraction);
    for (const auto& m : r.metrics) {
      if (std::isnan(m.value))
        std::printf("  %-32s %10s (the flight ended before its window)\n", m.id.c_str(), "-");
      else
        std::printf("  %-32s %10.4f\n", m.id.c_str(), m.value);
    }
    std::printf("  -> %s\n", a->out.c_str());
  });
}

}  // namespace hongsim::cli
