#include "bench/paper_bench.h"

#include <unistd.h>

#include <filesystem>
#include <string>

#include "experiments/paper_suite.h"

namespace hongsim {

nlohmann::json bench_paper(int threads) {
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("hongsim_bench_paper_" + std::to_string(getpid()));
  nlohmann::json out = {{"threads", threads}};
  double wall[2] = {0, 0};
  int k = 0;
  for (const char* model : {"blade_resolved", "quasi_steady"}) {
    PaperOptions o;
    o.out_dir = scratch / model;
    o.rotor_model = model;
    o.threads = threads;
    o.quiet = true;
    const PaperResult r = run_paper_suite(o);
    for (const RunResult& run : r.runs)
      if (!run.error.empty()) throw std::runtime_error("bench: paper run " + run.name + " failed: " + run.error);
    wall[k++] = r.wall_time_s;
    out[model] = {{"wall_s", r.wall_time_s}, {"runs", r.runs.size()}};
  }
  std::filesystem::remove_all(scratch);
  out["ratio"] = wall[0] / wall[1];
  return out;
}

}  // namespace hongsim
