#include <cstdio>

#include "cli/commands.h"
#include "gap/synth.h"

namespace hongsim::cli {

void add_synth_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synth", "Measured data with an effect hidden: fly SCENARIO with the truth overlay and write DIR/log.csv as the "
               "real aircraft logs it (mocap, PX4, encoders, battery); the truth goes to DIR/truth/");
  struct Args {
    std::string scenario, out = "out/synth";
    std::vector<std::string> truth, sets;
    std::int64_t seed = 1;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scenario", a->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--truth", a->truth, "model overlay with the hidden effect(s) (repeatable; none: a null case)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", a->seed, "seed of the flight's and the measurement's noise")->capture_default_str();
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--set", a->sets, "override a scenario key: KEY=VALUE (repeatable)");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->callback([a] {
    gap::SynthOptions o;
    o.scenario = a->scenario;
    o.sets = a->sets;
    for (const auto& t : a->truth) o.truth.push_back(t);
    if (a->seed < 0) throw std::runtime_error("synth: --seed must be >= 0");
    o.seed = static_cast<std::uint64_t>(a->seed);
    o.out_dir = a->out;
    o.quiet = a->quiet;
    const auto log = gap::synthesize(o);
    std::printf("synth: measured log %s (truth in %s)\n", log.c_str(), (o.out_dir / "truth").c_str());
  });
}

}  // namespace hongsim::cli
