// Long flights and memory (issue 16 §3), label long (a "Long" test name): a 1-hour SEA hover
// in the fans' gusts, blade-resolved, and a 200-job sweep. Memory stays flat: the peak resident
// set grows by less than 1 MB from the first minute of flight to its last row (from the 20th
// job to the last). No warning:
// a MuJoCo warning would stop the run. The results repeat bit for bit when run again.
// Measured from outside, as a user would: the process's VmRSS sampled from /proc.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/hongsim_process.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

using testing_support::ScratchDir;
using testing_support::slurp;
using testing_support::source_path;
using testing_support::spawn_hongsim;

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

struct Sample { double wall_s; long rss_kb; std::uintmax_t progress; };

// Runs hongsim with `args`, sampling its resident set and `progress()` every 0.2 s.
struct Watched {
  int exit_code = -1;
  std::vector<Sample> samples;
};
template <typename Progress>
Watched run_watched(const std::vector<std::string>& args, Progress progress) {
  Watched w;
  const pid_t pid = spawn_hongsim(args, false);
  if (pid < 0) return w;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    const long rss = rss_kb(pid);
    if (rss > 0) w.samples.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), rss, progress()});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  w.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return w;
}

// Peak resident set while `progress` lies in [baseline_at, end_at), minus the resident set when
// it first reached baseline_at.
long growth_kb(const std::vector<Sample>& samples, std::uintmax_t baseline_at, std::uintmax_t end_at, long* baseline_kb) {
  long base = -1, peak = -1;
  for (const Sample& s : samples) {
    if (s.progress < baseline_at || s.progress >= end_at) continue;
    if (base < 0) base = s.rss_kb;
    peak = std::max(peak, s.rss_kb);
  }
  *baseline_kb = base;
  return base < 0 ? -1 : peak - base;
}

std::uintmax_t size_or_zero(const std::filesystem::path& p) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(p, ec);
  return ec ? 0 : n;
}

TEST(LongFlight, OneHourHoverInGustsKeepsMemoryFlatAndRepeats) {
  ScratchDir dir("long_flight");
  std::vector<std::string> logs;
  for (int pass = 0; pass < 2; ++pass) {
    const auto out = dir.path / ("run" + std::to_string(pass));
    const Watched w = run_watched({"run", source_path("scenarios/long/hover_gusts_1h.yaml"), "--out", out.string(), "--quiet", "--no-plots"},
                                  [&] { return size_or_zero(out / "log.csv"); });
    ASSERT_EQ(w.exit_code, 0) << "the hour did not fly to its end";
    // The first minute: 1200 of the log's 72,000 rows (20 Hz), by the log's size.
    const std::string log = slurp(out / "log.csv");
    const auto rows = static_cast<std::uintmax_t>(std::count(log.begin(), log.end(), '\n') - 1);
    ASSERT_GE(rows, 72000u);
    long base = 0;
    // Until the last row: then the run reads its 75 MB log back for the metrics (the one
    // allocation of the run that grows with the flight, once, after it).
    const long growth = growth_kb(w.samples, log.size() * 1200 / rows, log.size(), &base);
    std::printf("[long flight] pass %d: %.0f s wall for 3600 s, RSS %ld kB after the first minute, peak growth after it %ld kB, "
                "%zu samples\n", pass + 1, w.samples.empty() ? 0.0 : w.samples.back().wall_s, base, growth, w.samples.size());
    ASSERT_GE(growth, 0) << "no sample after the first minute";
    EXPECT_LT(growth, 1024);
    logs.push_back(log);
  }
  EXPECT_TRUE(logs[0] == logs[1]) << "the re-run's log differs";
}

TEST(LongSweep, TwoHundredJobsKeepTheDriversMemoryFlatAndRepeat) {
  ScratchDir dir("long_sweep");
  std::ostringstream seeds;
  for (int s = 1; s <= 200; ++s) seeds << (s > 1 ? ", " : "") << s;
  const auto spec = dir.path / "long.yaml";
  std::ofstream(spec) << "name: long\ncommand: run\nbase: " << source_path("scenarios/hover_sea.yaml")
                      << "\nset: [duration=0.3]\nseeds: [" << seeds.str() << "]\naxes:\n  - {key: effects.mass_error.delta_kg, values: [0]}\n";
  std::vector<std::string> tables;
  for (int pass = 0; pass < 2; ++pass) {
    const auto out = dir.path / ("sweep" + std::to_string(pass));
    const auto jobs = out / "jobs";
    const Watched w = run_watched({"sweep", spec.string(), "--out", out.string(), "--jobs", "2", "--quiet"}, [&] {
      std::error_code ec;
      std::uintmax_t done = 0;
      for (std::filesystem::directory_iterator it(jobs, ec), end; !ec && it != end; it.increment(ec))
        done += it->path().extension() != ".part";
      return done;
    });
    ASSERT_EQ(w.exit_code, 0);
    long base = 0;
    const long growth = growth_kb(w.samples, 20, 200, &base);
    std::printf("[long sweep] pass %d: 200 jobs in %.0f s, driver RSS %ld kB after 20 jobs, peak growth after it %ld kB\n", pass + 1,
                w.samples.empty() ? 0.0 : w.samples.back().wall_s, base, growth);
    ASSERT_GE(growth, 0);
    EXPECT_LT(growth, 1024);
    // Every job's log repeats (sweep.csv also holds wall times, which do not).
    std::string all;
    for (int j = 0; j < 200; ++j) {
      char id[8];
      std::snprintf(id, sizeof id, "%04d", j);
      all += slurp(jobs / id / "log.csv");
    }
    ASSERT_GT(all.size(), 200u * 1000);
    tables.push_back(all);
  }
  EXPECT_TRUE(tables[0] == tables[1]) << "the re-run's job logs differ";
}

}  // namespace
}  // namespace hongsim
