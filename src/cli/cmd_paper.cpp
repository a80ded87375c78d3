#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "experiments/paper_suite.h"
#include "experiments/rotor_fidelity.h"
#include "io/json_file.h"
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
    std::string out = "out/paper", index, rotor, against;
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
  cmd->add_option("--rotor", a->rotor,
                  "rotor model of every scenario: blade_resolved | quasi_steady | both (both: each suite into "
                  "OUT/<model>/, then OUT/fidelity.md side by side)")
      ->check(CLI::IsMember({"blade_resolved", "quasi_steady", "both"}));
  cmd->add_option("--against", a->against,
                  "with --rotor quasi_steady: a blade-resolved `hongsim paper` output to compare with (OUT/fidelity.md)")
      ->check(CLI::ExistingDirectory);
  cmd->callback([a] {
    io::require_writable_directory(a->out);
    if (!a->against.empty() && a->rotor != "quasi_steady")
      throw CLI::ValidationError("--against", "compares a quasi_steady run with a blade-resolved one: needs --rotor quasi_steady");
    // One suite at one rotor model into `out`, videos into `video_dir`.
    auto run_suite = [&](const std::string& rotor_model, const std::filesystem::path& out,
                         const std::filesystem::path& video_dir) {
      PaperOptions o;
      o.index = a->index;
      o.out_dir = out;
      o.overrides = a->sets;
      o.rotor_model = rotor_model;
      o.threads = a->threads;
      o.quiet = a->quiet;
      // --video DIR: one MP4 and one strobe still per scenario, DIR/<scenario>.mp4 / .png.
      std::mutex mutex;
      std::map<std::string, std::unique_ptr<render::ScenarioVideo>> videos;
      if (!video_dir.empty()) {
        // One scenario at a time: two OSMesa contexts rendering on two threads crashed in
        // MuJoCo 2.2.2's renderer (its GL state is process-wide).
        o.threads = 1;
        o.observer_for = [&](const Scenario& s) -> RunObserver {
          render::ScenarioVideoOptions v = a->video;
          v.strobe = video_dir / (s.name + ".png");
          v.video = video_dir / (s.name + ".mp4");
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
      std::printf("paper%s: %zu runs, %d of %d comparisons go the paper's way -> %s/report.md\n",
                  rotor_model.empty() ? "" : (" (" + rotor_model + ")").c_str(), r.runs.size(), matches, counted,
                  out.string().c_str());
    };
    const std::filesystem::path out = a->out, video = a->video.video;
    std::filesystem::path blade, reduced;
    if (a->rotor == "both") {
      for (const char* model : {"blade_resolved", "quasi_steady"})
        run_suite(model, out / model, video.empty() ? video : video / model);
      blade = out / "blade_resolved";
      reduced = out / "quasi_steady";
    } else {
      run_suite(a->rotor, out, video);
      if (!a->against.empty()) {
        blade = a->against;
        reduced = out;
      }
    }
    if (!blade.empty()) {
      const int changed = write_rotor_fidelity_comparison(io::read_json(blade / "paper.json"),
                                                          io::read_json(reduced / "paper.json"), out);
      std::printf("paper: %d verdicts change between the rotor models -> %s/fidelity.md\n", changed,
                  out.string().c_str());
    }
  });
}

}  // namespace hongsim::cli
