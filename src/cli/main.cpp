// hongsim: MuJoCo testbed for the swashplateless-elevon actuation of the Hong He VTOL.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "io/one_line.h"
#include "sim/mujoco_errors.h"

int main(int argc, char** argv) {
  CLI::App app{"hongsim - MuJoCo testbed for swashplateless-elevon actuation (Hong He tail-sitter)"};
  app.require_subcommand(1);
  hongsim::cli::add_run_command(app);
  hongsim::cli::add_paper_command(app);
  hongsim::cli::add_stand_command(app);
  hongsim::cli::add_sweep_command(app);
  hongsim::cli::add_model_command(app);
  hongsim::cli::add_bench_command(app);
  hongsim::cli::add_synth_command(app);
  hongsim::cli::add_gap_command(app);
  hongsim::cli::add_gap_eval_command(app);
  hongsim::cli::add_render_demo_command(app);
  try {
    hongsim::install_mujoco_handlers();
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hongsim: %s\n", hongsim::io::one_line(e.what()).c_str());
    return 1;
  }
  return 0;
}
