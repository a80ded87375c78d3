#pragma once
// Running a sweep (issue 15 §1): each job is one hongsim process writing into DIR/jobs/<id>.part/,
// renamed to DIR/jobs/<id>/ when it succeeded (with job.json: its parameters, status, wall time
// and metrics) or to DIR/jobs/<id>.failed/ when it did not (job.json with the error, its stderr
// kept). So a job directory without ".part" is complete, a killed sweep loses only the jobs in
// flight, and a re-run skips the finished jobs and retries the failed ones. At the end every job's
// metrics go into DIR/sweep.csv and DIR/sweep.json (written atomically).
//   local: a process pool, one simulation per core (--jobs N).
//   slurm: an sbatch job array (DIR/slurm/array.sh, one array task per job still to run, at most
//          --jobs at a time), each task running `hongsim sweep SPEC --out DIR --run-job INDEX`,
//          which runs that job exactly as the local backend does; followed with squeue until the
//          array has left the queue. DIR must be on a filesystem the nodes share.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.h"

namespace hongsim::sweep {

struct SweepOptions {
  std::filesystem::path out;
  std::filesystem::path executable;  // the hongsim binary the jobs run
  int jobs = 2;                      // local workers; slurm: array tasks at a time
  bool quiet = false;
  std::vector<std::string> sbatch_args;  // slurm: further sbatch options (--partition=..., --time=...)
  double poll_s = 2;                     // slurm: squeue interval
};

struct SweepSummary {
  int total = 0, ran = 0, skipped = 0, failed = 0;
  double wall_s = 0;
};

SweepSummary run_sweep_local(const SweepSpec& spec, const SweepOptions& options);
SweepSummary run_sweep_slurm(const SweepSpec& spec, const SweepOptions& options);
// One job (a Slurm array task's work): true if it succeeded.
bool run_sweep_job(const SweepSpec& spec, const SweepOptions& options, int index);

// The job's metrics, flat {name: number or null}: a run's metrics.json; a stand's hover K_a,
// gamma0 (simulated and analytic), speed and thrust.
nlohmann::json job_metrics(const SweepSpec& spec, const std::filesystem::path& job_dir);

// sweep.json and sweep.csv from the job directories as they are (finished, failed, missing).
void collect_sweep(const SweepSpec& spec, const std::filesystem::path& out);

}  // namespace hongsim::sweep
