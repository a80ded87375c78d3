#pragma once
// Subcommands of the hongsim CLI; each registers its options and a callback on the app.
#include <CLI/CLI.hpp>

namespace hongsim::cli {

void add_stand_command(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace hongsim::cli
