#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_spec.h"

namespace hongsim::cli {

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Run a parameter sweep (scenarios/sweeps/): one hongsim job per point of its axes "
                                          "and seed, resumable; DIR/sweep.csv and sweep.json with every job's metrics");
  struct Args {
    std::string spec, out = "out/sweep", backend = "local";
    int jobs = 2, run_job = -1;
    bool quiet = false;
    std::vector<std::string> sbatch_args;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("spec", args->spec, "sweep spec YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output directory (DIR/jobs/<id>/, sweep.csv, sweep.json)")->capture_default_str();
  cmd->add_option("--backend", args->backend, "where the jobs run: a local process pool, or a Slurm job array (DIR on a shared filesystem)")
      ->check(CLI::IsMember({"local", "slurm"}))->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "local: workers (one simulation per core); slurm: array tasks at a time")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--sbatch-arg", args->sbatch_args, "slurm: a further sbatch option, e.g. --sbatch-arg=--partition=short (repeatable)");
  cmd->add_option("--run-job", args->run_job, "run this one job of the spec and stop (what a Slurm array task runs)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  cmd->callback([args] {
    io::require_writable_directory(args->out);
    const sweep::SweepSpec spec = sweep::load_sweep_spec(args->spec);
    sweep::SweepOptions o;
    o.out = args->out;
    o.jobs = args->jobs;
    o.quiet = args->quiet;
    o.executable = std::filesystem::read_symlink("/proc/self/exe");
    o.sbatch_args = args->sbatch_args;
    if (args->run_job >= 0) {
      if (!sweep::run_sweep_job(spec, o, args->run_job)) throw CLI::RuntimeError(1);
      return;
    }
    const sweep::SweepSummary s = args->backend == "slurm" ? sweep::run_sweep_slurm(spec, o) : sweep::run_sweep_local(spec, o);
    std::printf("sweep %s: %d jobs, %d run, %d done before, %d failed, %.1f s -> %s/sweep.csv\n", spec.name.c_str(), s.total,
                s.ran, s.skipped, s.failed, s.wall_s, args->out.c_str());
    if (s.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace hongsim::cli
