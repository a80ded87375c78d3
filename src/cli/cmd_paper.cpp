#include <cstdio>

#include "cli/commands.h"
#include "experiments/paper_suite.h"
#include "render/scenario_video.h"
#include "sim/scenario.h"

#include <map>
#include <memory>
#include <mutex>

namespace hongsim::cli {

void add_paper_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("paper", "Run every experiment of the paper for SEA and CEA; paper.json, "
                                          "report.md and figures side by side with the paper's numbers");
  struct Args {
    std::string out = "out/paper", index;
    std::vector<std::string> sets;
    int threads = 2;
    bool quiet = false;
    render::ScenarioVideoOptions video;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--index", a->index, "experiment index (default: scenarios/paper.yaml)")->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "override a key in every scenario: KEY=VALUE");
  cmd->add_option("--threads", a->threads, "scenarios run in parallel")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  add_video_options(*cmd, a->video);
  cmd->callback([a] {
    PaperOptions o;
    o.index = a->index;
    o.out_dir = a->out;
    o.overrides = a->sets;
    o.threads = a->threads;
    o.quiet = a->quiet;
    // --video DIR: one MP4 and one strobe still per scenario, DIR/<scenario>.mp4 / .png.
    std::mutex mutex;
    std::map<std::string, std::unique_ptr<render::ScenarioVideo>> videos;
    if (!a->video.video.empty()) {
      // One scenario at a time: two OSMesa contexts rendering on two threads crashed in
      // MuJoCo 2.2.2's renderer (its GL state is process-wide).
      o.threads = 1;
      o.observer_for = [&](const Scenario& s) -> RunObserver {
        render::ScenarioVideoOptions v = a->video;
        v.strobe = a->video.video / (s.name + ".png");
        v.video = a->video.video / (s.name + ".mp4");
        auto rec = std::make_unique<render::ScenarioVideo>(s, v);
        RunObserver obs = rec->observer();
        std::lock_guard<std::mutex> lock(mutex);
        videos[s.name] = std::move(rec);
        return obs;
      };
      o.on_run_finished = [&](const Scenario& s) {
        std::lock_guard<std::mutex> lock(mutex);
        videos.at(s.name)->finish();
        videos.erase(s.name);
      };
    }
    const PaperResult r = run_paper_suite(o);
    int matches = 0, counted = 0;
    for (const auto& c : r.comparisons)
      if (c.direction_matches) { ++counted; matches += *c.direction_matches; }
    std::printf("paper: %zu runs, %d of %d comparisons go the paper's way -> %s/report.md\n", r.runs.size(), matches,
                counted, a->out.c_str());
  });
}

}  // namespace hongsim::cli
