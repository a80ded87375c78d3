#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "gap/stand_protocol.h"
#include "gap/synth.h"

namespace hongsim::cli {

void add_synth_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synth", "Measured data with an effect hidden: fly SCENARIO with the truth overlay and write DIR/log.csv as the "
               "real aircraft logs it (mocap, PX4, encoders, battery); the truth goes to DIR/truth/. With --stand "
               "PROTOCOL.yaml instead: fly a test-stand protocol and write the stand's record (commands, encoder, "
               "6-axis load cell, supply)");
  struct Args {
    std::string scenario, stand, out = "out/synth";
    std::vector<std::string> truth, sets;
    std::int64_t seed = 1;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* scenario = cmd->add_option("scenario", a->scenario, "scenario YAML file")->check(CLI::ExistingFile);
  auto* stand = cmd->add_option("--stand", a->stand, "test-stand protocol YAML file (instead of a scenario)")
                    ->check(CLI::ExistingFile);
  scenario->excludes(stand);
  cmd->add_option("--truth", a->truth, "model overlay with the hidden effect(s) (repeatable; none: a null case)")
      ->check(CLI::ExistingFile);
  auto* seed = cmd->add_option("--seed", a->seed, "seed of the flight's and the measurement's noise (--stand: "
                                                  "default the protocol's seed)")->capture_default_str();
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--set", a->sets, "override a scenario (or protocol) key: KEY=VALUE (repeatable)");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->callback([a, seed] {
    io::require_writable_directory(a->out);
    if (a->seed < 0) throw std::runtime_error("synth: --seed must be >= 0");
    if (!a->stand.empty()) {
      gap::StandSynthOptions o;
      o.protocol = a->stand;
      o.sets = a->sets;
      for (const auto& t : a->truth) o.truth.push_back(t);
      o.seed = seed->count() ? static_cast<std::uint64_t>(a->seed) : gap::load_stand_protocol(o.protocol, o.sets).seed;
      o.out_dir = a->out;
      const auto log = gap::synthesize_stand(o);
      std::printf("synth: stand log %s (truth in %s)\n", log.c_str(), (o.out_dir / "truth").c_str());
      return;
    }
    if (a->scenario.empty()) throw std::runtime_error("synth: give a SCENARIO or --stand PROTOCOL");
    gap::SynthOptions o;
    o.scenario = a->scenario;
    o.sets = a->sets;
    for (const auto& t : a->truth) o.truth.push_back(t);
    o.seed = static_cast<std::uint64_t>(a->seed);
    o.out_dir = a->out;
    o.quiet = a->quiet;
    const auto log = gap::synthesize(o);
    std::printf("synth: measured log %s (truth in %s)\n", log.c_str(), (o.out_dir / "truth").c_str());
  });
}

}  // namespace hongsim::cli
