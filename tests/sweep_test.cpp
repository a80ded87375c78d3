// hongsim sweep (sweep/sweep_spec.h, sweep/sweep_runner.h): a spec expands to the product of its
// axes and seeds in a fixed order with reproducible random draws, bad specs are one-line errors,
// and the local backend runs each job as the CLI would (its log bit-identical to a direct run),
// keeps a failing job from stopping the others, and resumes: finished jobs are skipped, failed
// ones retried.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/json_file.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/hongsim_process.h"
#include "support/scratch_dir.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_spec.h"


namespace hongsim::sweep {
namespace {

using testing_support::ScratchDir;
using testing_support::slurp;

std::filesystem::path write_spec(const ScratchDir& dir, const std::string& name, const std::string& body) {
  const auto p = dir.path / (name + ".yaml");
  std::ofstream(p) << body;
  return p;
}

const std::string kBase = "base: " + std::string(HONGSIM_SOURCE_DIR) + "/scenarios/hover_sea.yaml\n";

TEST(Sweep, SpecExpandsToTheProductOfItsAxesAndSeeds) {
  ScratchDir dir("sweep_spec");
  const auto f = write_spec(dir, "s", "name: s\ncommand: run\n" + kBase + "seeds: [1, 2]\nseed: 3\naxes:\n"
                                      "  - {key: effects.mass_error.delta_kg, values: [0, 0.1, 0.2]}\n"
                                      "  - {key: effects.wind.steady_m_s, random: {count: 2, lo: [-1, -1, 0], hi: [1, 1, 0]}}\n");
  const SweepSpec s = load_sweep_spec(f);
  const auto jobs = expand_jobs(s);
  ASSERT_EQ(jobs.size(), 12u);
  EXPECT_EQ(jobs[0].id, "0000");
  EXPECT_EQ(jobs[11].id, "0011");
  // First axis slowest, seeds fastest.
  EXPECT_EQ(jobs[0].params[0].second, "0");
  EXPECT_EQ(*jobs[0].seed, 1);
  EXPECT_EQ(*jobs[1].seed, 2);
  EXPECT_EQ(jobs[1].params, jobs[0].params);
  EXPECT_NE(jobs[2].params[1].second, jobs[0].params[1].second);
  EXPECT_EQ(jobs[4].params[0].second, "0.1");
  // The draws: lists in flow style, within the bounds, the same for the same seed, not for another.
  const std::string w = jobs[0].params[1].second;
  EXPECT_EQ(w.front(), '[');
  EXPECT_EQ(load_sweep_spec(f).axes[1].values, s.axes[1].values);
  const auto g = write_spec(dir, "g", slurp(f).replace(slurp(f).find("seed: 3"), 7, "seed: 4"));
  EXPECT_NE(load_sweep_spec(g).axes[1].values, s.axes[1].values);
  const auto args = job_arguments(s, jobs[3], dir.path / "j");
  EXPECT_EQ(args[0], "run");
  EXPECT_NE(std::find(args.begin(), args.end(), "effects.mass_error.delta_kg=0"), args.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "--seed"), args.end());
}

TEST(Sweep, BadSpecsAreOneLineErrors) {
  ScratchDir dir("sweep_bad");
  auto error = [&](const std::string& body) {
    return testing_support::error_of([&] { load_sweep_spec(write_spec(dir, "bad", body)); });
  };
  EXPECT_CONTAINS(error("command: run\n" + kBase + "axes: [{key: a, values: [1]}]\nspeed: 3\n"), "unknown key 'speed'");
  EXPECT_CONTAINS(error(kBase + "axes: [{key: a, values: [1]}]\n"), "key 'command' is required");
  EXPECT_CONTAINS(error("command: fly\n" + kBase + "axes: [{key: a, values: [1]}]\n"), "expected one of gap-eval, run, stand");
  EXPECT_CONTAINS(error("command: stand\naxes: [{key: duration, values: [1]}]\n"), "a stand sweep varies overlay keys");
  EXPECT_CONTAINS(error("command: run\n" + kBase + "axes: [{key: a, values: [1], random: {count: 1, lo: 0, hi: 1}}]\n"),
                  "needs exactly one of 'values' and 'random'");
  EXPECT_CONTAINS(error("command: run\n" + kBase + "axes: [{key: a, random: {count: 2, lo: 1, hi: 0}}]\n"), "below 'lo'");
  EXPECT_CONTAINS(error("command: run\n" + kBase + "axes: []\n"), "expected a non-empty list");
  EXPECT_CONTAINS(error("command: run\nbase: nowhere.yaml\naxes: [{key: a, values: [1]}]\n"), "no file");
}

// gap-eval through a sweep: one job per case of the plan, checked against the plan's ids.
TEST(Sweep, GapEvalSpecHasOneJobPerCaseOfThePlan) {
  ScratchDir dir("sweep_gap_eval");
  const SweepSpec all = load_sweep_spec(write_spec(dir, "all", "command: gap-eval\nplan: {seeds: 2, only: stand}\ncases: all\n"));
  ASSERT_EQ(all.axes.size(), 1u);
  EXPECT_EQ(all.axes[0].key, "case");
  EXPECT_NE(std::find(all.axes[0].values.begin(), all.axes[0].values.end(), "esc_lag_2"), all.axes[0].values.end());
  EXPECT_EQ(std::find(all.axes[0].values.begin(), all.axes[0].values.end(), "esc_lag_3"), all.axes[0].values.end());
  const SweepSpec two = load_sweep_spec(write_spec(dir, "two", "command: gap-eval\ncases: [esc_lag_1, null_stand_1]\n"));
  const auto jobs = expand_jobs(two);
  ASSERT_EQ(jobs.size(), 2u);
  const auto args = job_arguments(two, jobs[1], dir.path / "j");
  EXPECT_EQ(args[0], "gap-eval");
  EXPECT_NE(std::find(args.begin(), args.end(), "null_stand_1"), args.end());
  EXPECT_CONTAINS(testing_support::error_of([&] { load_sweep_spec(write_spec(dir, "bad", "command: gap-eval\ncases: [no_such_case]\n")); }),
                  "'no_such_case' is not a case of the plan");
  EXPECT_CONTAINS(testing_support::error_of([&] {
                    load_sweep_spec(write_spec(dir, "axes", "command: gap-eval\naxes: [{key: a, values: [1]}]\n"));
                  }),
                  "a gap-eval sweep's jobs are its plan's cases");
}

int run_cli(const std::vector<std::string>& args) {
  const pid_t pid = testing_support::spawn_hongsim(args, false);
  if (pid < 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Sweep, LocalBackendRunsJobsAsTheCliDoesAndResumes) {
  ScratchDir dir("sweep_local");
  // Job 1's mass is out of range: it fails, the others run.
  const auto f = write_spec(dir, "s", "name: tiny\ncommand: run\n" + kBase + "set: [duration=0.4]\nseeds: [3]\naxes:\n"
                                      "  - {key: effects.mass_error.delta_kg, values: [0, -99, 0.1]}\n");
  const SweepSpec spec = load_sweep_spec(f);
  SweepOptions o;
  o.out = dir.path / "out";
  o.executable = HONGSIM_EXECUTABLE;
  o.jobs = 2;
  o.quiet = true;
  const SweepSummary first = run_sweep_local(spec, o);
  EXPECT_EQ(first.total, 3);
  EXPECT_EQ(first.ran, 2);
  EXPECT_EQ(first.failed, 1);
  const auto jobs = o.out / "jobs";
  ASSERT_TRUE(std::filesystem::exists(jobs / "0000" / "job.json"));
  ASSERT_TRUE(std::filesystem::exists(jobs / "0001.failed" / "job.json"));
  EXPECT_CONTAINS(io::read_json(jobs / "0001.failed" / "job.json").at("error").get<std::string>(), "mass_error");
  const nlohmann::json sweep = io::read_json(o.out / "sweep.json");
  EXPECT_EQ(sweep.at("jobs_ok"), 2);
  EXPECT_EQ(sweep.at("jobs_failed"), 1);
  const std::string csv = slurp(o.out / "sweep.csv");
  EXPECT_CONTAINS(csv, "id,seed,effects.mass_error.delta_kg,status,wall_s");
  EXPECT_CONTAINS(csv, "0001,3,-99,failed");
  // The job's log is what the CLI writes on its own, bit for bit.
  ASSERT_EQ(run_cli({"run", spec.base.string(), "--set", "duration=0.4", "--set", "effects.mass_error.delta_kg=0.1", "--seed", "3",
                     "--out", (dir.path / "direct").string(), "--quiet", "--no-plots"}), 0);
  EXPECT_EQ(slurp(jobs / "0002" / "log.csv"), slurp(dir.path / "direct" / "log.csv"));
  // Resume: the finished jobs are kept as they are, the failed one is retried.
  const auto stamp = std::filesystem::last_write_time(jobs / "0000" / "job.json");
  const SweepSummary again = run_sweep_local(spec, o);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(again.failed, 1);
  EXPECT_EQ(std::filesystem::last_write_time(jobs / "0000" / "job.json"), stamp);
  EXPECT_FALSE(std::filesystem::exists(jobs / "0001.part"));
  // A spec edited in place is refused rather than mixed into the old results.
  const auto edited = write_spec(dir, "s", slurp(f).replace(slurp(f).find("0.1]"), 4, "0.2]"));
  EXPECT_CONTAINS(testing_support::error_of([&] { run_sweep_local(load_sweep_spec(edited), o); }), "the spec changed since");
}

// kill -9 of a running sweep: what exists afterwards is finished jobs and ".part" directories
// (never a half-written job at its final path), its job processes die with it, and the re-run
// finishes the rest.
TEST(Sweep, KilledSweepLeavesCompleteJobsOnlyAndResumes) {
  ScratchDir dir("sweep_killed");
  const auto f = write_spec(dir, "s", "name: killed\ncommand: run\n" + kBase + "set: [duration=0.6]\nseeds: [1, 2, 3]\naxes:\n"
                                      "  - {key: effects.mass_error.delta_kg, values: [0, 0.1]}\n");
  const auto out = dir.path / "out";
  const pid_t pid = testing_support::spawn_hongsim({"sweep", f.string(), "--out", out.string(), "--jobs", "2", "--quiet"}, false);
  ASSERT_GT(pid, 0);
  const auto jobs = out / "jobs";
  for (int k = 0; k < 600 && !std::filesystem::exists(jobs / "0000" / "job.json"); ++k) usleep(50000);
  ASSERT_TRUE(std::filesystem::exists(jobs / "0000" / "job.json"));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  usleep(300000);  // a job that outlived its sweep would still be writing now
  int complete = 0, partial = 0;
  for (const auto& e : std::filesystem::directory_iterator(jobs)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 5 && name.substr(name.size() - 5) == ".part") {
      ++partial;
      // (A job killed before its process opened its files has none.)
      if (!std::filesystem::exists(e.path() / "stdout.txt")) continue;
      const auto before = std::filesystem::last_write_time(e.path() / "stdout.txt");
      usleep(300000);
      EXPECT_EQ(std::filesystem::last_write_time(e.path() / "stdout.txt"), before) << name << " is still being written";
    } else {
      ASSERT_TRUE(std::filesystem::exists(e.path() / "job.json")) << name;
      ++complete;
    }
  }
  EXPECT_GE(complete, 1);
  std::printf("[sweep killed] after kill -9: %d complete job(s), %d partial\n", complete, partial);
  SweepOptions o;
  o.out = out;
  o.executable = HONGSIM_EXECUTABLE;
  o.quiet = true;
  const SweepSummary resumed = run_sweep_local(load_sweep_spec(f), o);
  EXPECT_EQ(resumed.skipped, complete);
  EXPECT_EQ(resumed.ran + resumed.skipped, 6);
  EXPECT_EQ(resumed.failed, 0);
  for (const auto& e : std::filesystem::directory_iterator(jobs))
    EXPECT_EQ(e.path().extension(), "") << e.path().filename();
  // The resumed sweep's results are the uninterrupted sweep's, bit for bit (issue 16 §5).
  SweepOptions clean = o;
  clean.out = dir.path / "clean";
  ASSERT_EQ(run_sweep_local(load_sweep_spec(f), clean).failed, 0);
  for (const auto& e : std::filesystem::directory_iterator(jobs))
    EXPECT_EQ(slurp(e.path() / "log.csv"), slurp(clean.out / "jobs" / e.path().filename() / "log.csv")) << e.path().filename();
}

}  // namespace
}  // namespace hongsim::sweep
