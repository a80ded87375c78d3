#pragma once
// Subcommands of the hongsim CLI; each registers its options and a callback on the app.
#include <CLI/CLI.hpp>

namespace hongsim::render {
struct ScenarioVideoOptions;
}

namespace hongsim::cli {

// --video/--strobe/--camera/--width/--height/--fps, shared by run and paper.
void add_video_options(CLI::App& cmd, render::ScenarioVideoOptions& options);

void add_stand_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_paper_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_gap_command(CLI::App& app);
void add_gap_eval_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_model_command(CLI::App& app);
void add_render_demo_command(CLI::App& app);  // temporary, until run/paper take --video

}  // namespace hongsim::cli
