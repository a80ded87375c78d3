#include "bench/sweep_bench.h"

#include <unistd.h>

#include <string>

#include "sweep/sweep_runner.h"

namespace hongsim {

nlohmann::json bench_sweep(const std::filesystem::path& executable) {
  const sweep::SweepSpec spec = sweep::load_sweep_spec(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" /
                                                       "sweeps" / "hover_mass_wind.yaml");
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("hongsim_bench_sweep_" + std::to_string(getpid()));
  nlohmann::json out = {{"spec", "scenarios/sweeps/hover_mass_wind.yaml"}};
  double throughput[3] = {0, 0, 0};
  for (int workers : {1, 2}) {
    sweep::SweepOptions o;
    o.out = scratch / std::to_string(workers);
    o.executable = executable;
    o.jobs = workers;
    o.quiet = true;
    std::filesystem::remove_all(o.out);
    const sweep::SweepSummary s = sweep::run_sweep_local(spec, o);
    if (s.failed > 0) throw std::runtime_error("bench: the sweep had failed jobs (" + o.out.string() + ")");
    throughput[workers] = s.ran / s.wall_s;
    out["workers_" + std::to_string(workers)] = {{"jobs", s.ran}, {"wall_s", s.wall_s},
                                                 {"jobs_per_min", 60 * throughput[workers]}};
  }
  std::filesystem::remove_all(scratch);
  out["scaling"] = throughput[2] / throughput[1];
  out["scaling_min"] = 1.8;
  out["met"] = throughput[2] / throughput[1] >= 1.8;
  return out;
}

}  // namespace hongsim
