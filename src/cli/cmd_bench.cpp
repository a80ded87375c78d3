#include "cli/commands.h"

namespace hongsim::cli {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Real-time factor of the test stand and of Hong He with all effects on "
                                          "vs bare mj_step on the same model");
  cmd->callback([] { throw std::runtime_error("bench: not implemented yet"); });
}

}  // namespace hongsim::cli
