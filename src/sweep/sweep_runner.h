#pragma once
// Running a sweep (issue 15 §1): each job is one hongsim process writing into DIR/jobs/<id>.part/,
// renamed to DIR/jobs/<id>/ when it succeeded (with job.json: its parameters, status, wall time
// and metrics) or to DIR/jobs/<id>.failed/ when it did not (job.json with the error, its stderr
// kept). So a job directory without ".part" is complete, a killed sweep loses only the jobs in
// flight, and a re-run skips the finished jobs and retries the failed ones. At the end every job's
// metrics go into DIR/sweep.csv and DIR/sweep.json (written atomically).
//   local: a process pool, one simulation per core (--jobs N).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.h"

namespace hongsim::sweep {

struct SweepOptions {
  std::filesystem::path out;
  std::filesystem::path executable;  // the hongsim binary the jobs run
  int jobs = 2;                      // local workers
  bool quiet = false;
};

struct SweepSummary {
  int total = 0, ran = 0, skipped = 0, failed = 0;
  double wall_s = 0;
};

SweepSummary run_sweep_local(const SweepSpec& spec, const SweepOptions& options);

// The job's metrics, flat {name: number or null}: a run's metrics.json; a stand's hover K_a,
// gamma0 (simulated and analytic), speed and thrust.
nlohmann::json job_metrics(const SweepSpec& spec, const std::filesystem::path& job_dir);

// sweep.json and sweep.csv from the job directories as they are (finished, failed, missing).
void collect_sweep(const SweepSpec& spec, const std::filesystem::path& out);

}  // namespace hongsim::sweep
