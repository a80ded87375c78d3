// Interrupted and failing runs (issue 16 §4): `kill -9` of `run`, `paper`, `stand` and `gap` at several points
// of their work. Whatever exists afterwards is either complete or clearly partial: every JSON
// at a final path parses, every PNG has its end chunk, every CSV is a valid prefix (complete
// rows of the header's width, at most one unterminated last line); only temporaries
// ("<file>.tmp.<pid>", never read back) may be left half-written. Then the same command,
// run again into the same directory, succeeds. (`sweep` has its own: tests/sweep_test.cpp.)
// And the disk: an output directory that cannot be written is one error before any
// simulation; a disk that fills up mid-run stops the run with the system's reason, keeping the
// log written so far as a valid prefix.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/hongsim_process.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

using testing_support::ScratchDir;
using testing_support::slurp;
using testing_support::source_path;
using testing_support::spawn_hongsim;

// Every command here runs with --quiet and its stdout discarded.
pid_t spawn(std::vector<std::string> args) {
  args.push_back("--quiet");
  const pid_t pid = spawn_hongsim(args, true);
  EXPECT_GT(pid, 0);
  return pid;
}

// Exit status of `args` run to the end (-1 if it did not exit, e.g. it crashed); its stderr
// into `stderr_file` if given.
int run_to_end(std::vector<std::string> args, const std::filesystem::path& stderr_file = {}) {
  args.push_back("--quiet");
  const pid_t pid = spawn_hongsim(args, true, stderr_file);
  EXPECT_GT(pid, 0);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool is_temporary(const std::filesystem::path& p) { return p.filename().string().find(".tmp.") != std::string::npos; }

// "" if `file` is complete or a clearly partial log, else what is wrong with it.
std::string check_output(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  const std::string text = slurp(file);
  if (ext == ".json") {
    try {
      const nlohmann::json parsed = nlohmann::json::parse(text);
      (void)parsed;
    } catch (const std::exception& e) {
      return "a half-written JSON (" + std::string(e.what()) + ")";
    }
  } else if (ext == ".png") {
    static const std::string kSignature = "\x89PNG\r\n\x1a\n";
    static const std::string kEnd = std::string("IEND\xae\x42\x60\x82", 8);
    if (text.compare(0, kSignature.size(), kSignature) != 0) return "not a PNG";
    if (text.size() < kEnd.size() || text.compare(text.size() - kEnd.size(), kEnd.size(), kEnd) != 0) return "a truncated PNG";
  } else if (ext == ".csv") {
    std::istringstream in(text);
    std::string header, line;
    if (!std::getline(in, header)) return "";  // empty: opened, nothing written yet
    const auto width = std::count(header.begin(), header.end(), ',');
    const bool unterminated = !text.empty() && text.back() != '\n';
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (unterminated && i + 1 == lines.size()) break;  // the row being written: a prefix
      if (std::count(lines[i].begin(), lines[i].end(), ',') != width) return "row " + std::to_string(i + 2) + " is not complete";
    }
  } else if (ext == ".md" || ext == ".yaml") {
    if (text.empty()) return "an empty report";
  }
  return "";
}

struct KillReport {
  int outputs = 0, temporaries = 0;
};

KillReport check_directory(const std::filesystem::path& dir, const std::string& what) {
  KillReport r;
  if (!std::filesystem::exists(dir)) return r;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (is_temporary(e.path())) {
      ++r.temporaries;
      continue;
    }
    ++r.outputs;
    EXPECT_EQ(check_output(e.path()), "") << what << ": " << e.path();
  }
  return r;
}

// Kills `args` after each delay, checks what it left, then runs it to the end in the same
// directory.
void kill_and_rerun(const std::string& name, const std::vector<std::string>& args, const std::filesystem::path& out,
                    const std::vector<double>& delays_s) {
  for (double delay : delays_s) {
    const pid_t pid = spawn(args);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const KillReport r = check_directory(out, name + " killed after " + std::to_string(delay) + " s");
    std::printf("[killed %s] after %.1f s: %d output file(s) valid, %d temporary\n", name.c_str(), delay, r.outputs,
                r.temporaries);
  }
  EXPECT_EQ(run_to_end(args), 0) << name << ": the re-run after the kills failed";
  check_directory(out, name + " re-run");
}

TEST(KilledRuns, RunLeavesACsvPrefixAndRunsAgain) {
  ScratchDir dir("killed_run");
  const auto out = dir.path / "run";
  kill_and_rerun("run", {"run", source_path("scenarios/hover_sea.yaml"), "--set", "duration=3", "--out", out.string()}, out, {0.4, 1.0});
  EXPECT_TRUE(std::filesystem::exists(out / "metrics.json"));
}

TEST(KilledRuns, PaperLeavesCompleteFilesAndRunsAgain) {
  ScratchDir dir("killed_paper");
  // Two of the paper's comparisons on short hovers: the suite's files (runs, figures, report)
  // in a few seconds.
  const auto index = dir.path / "paper.yaml";
  std::ofstream(index) << "comparisons:\n"
                          "  - {id: hover.pos_err_max_m, metric: pos_err_max_m, sea: " << source_path("scenarios/hover_sea.yaml")
                       << ", cea: " << source_path("scenarios/hover_cea.yaml") << ", paper_sea: 0.02, paper_cea: 0.03, better: sea_lower}\n"
                          "  - {id: hover.pitch_err_max_deg, metric: pitch_err_max_deg, sea: " << source_path("scenarios/hover_sea.yaml")
                       << ", cea: " << source_path("scenarios/hover_cea.yaml") << ", paper_sea: 1, paper_cea: 1, better: sea_lower}\n";
  const auto out = dir.path / "paper";
  kill_and_rerun("paper", {"paper", "--index", index.string(), "--set", "duration=3", "--out", out.string()}, out, {0.8, 2.0});
  EXPECT_TRUE(std::filesystem::exists(out / "paper.json"));
}

TEST(KilledRuns, StandLeavesCompleteFilesAndRunsAgain) {
  ScratchDir dir("killed_stand");
  const auto out = dir.path / "stand";
  kill_and_rerun("stand", {"stand", "--quick", "--out", out.string()}, out, {0.5, 2.5, 3.5});
  EXPECT_TRUE(std::filesystem::exists(out / "stand.json"));
}

TEST(KilledRuns, GapLeavesCompleteFilesAndRunsAgain) {
  ScratchDir dir("killed_gap");
  const auto metrics = dir.path / "m.yaml";
  std::ofstream(metrics) << "stand: {revolutions: 6}\nmetrics:\n"
                            "  - {id: g, value: 80, sigma: 2, source: test, stand: gamma0_deg, at: {thrust_n: 9}}\n"
                            "  - {id: k, value: 4, sigma: 0.2, source: test, stand: k_a_n_m, at: {thrust_n: 9}}\n";
  const auto out = dir.path / "gap";
  kill_and_rerun("gap", {"gap", "--metrics", metrics.string(), "--entries", "hinge_friction", "--max-iterations", "2", "--out", out.string()},
                 out, {1.0, 3.0});
  EXPECT_TRUE(std::filesystem::exists(out / "gap.json"));
}

TEST(FailingDisk, AnUnwritableOutputDirectoryIsOneErrorBeforeAnySimulation) {
  ScratchDir dir("unwritable_out");
  std::ofstream(dir.path / "a_file") << "x";
  const auto under_a_file = (dir.path / "a_file" / "out").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", source_path("scenarios/hover_sea.yaml")}, {"stand", "--quick"}, {"paper"},
        {"gap", "--metrics", source_path("measured/pulsar_lag_angle.yaml")}, {"sweep", source_path("scenarios/sweeps/hover_mass_wind.yaml")}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", under_a_file});
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(run_to_end(a), 1) << a[0];
    // Refused up front: well under a second, where the quickest of these simulates for seconds.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0) << a[0];
  }
}

// A 256 kB filesystem of its own (tmpfs; needs the right to mount, else skipped).
struct TinyFilesystem {
  std::filesystem::path path;
  bool mounted = false;
  explicit TinyFilesystem(const std::filesystem::path& p) : path(p) {
    std::filesystem::create_directories(path);
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, "size=256k") == 0;
  }
  ~TinyFilesystem() {
    if (mounted) ::umount(path.c_str());
  }
  // Empties the filesystem, then fills it but for `free_bytes`.
  void leave(std::uintmax_t free_bytes) {
    for (const auto& e : std::filesystem::directory_iterator(path)) std::filesystem::remove_all(e.path());
    struct statvfs st {};
    ASSERT_EQ(::statvfs(path.c_str(), &st), 0);
    const std::uintmax_t avail = static_cast<std::uintmax_t>(st.f_bavail) * st.f_frsize;
    ASSERT_GT(avail, free_bytes);
    std::ofstream(path / "filler", std::ios::binary) << std::string(avail - free_bytes, 'x');
  }
};

TEST(FailingDisk, AFullDiskStopsTheRunKeepingAValidLog) {
  ScratchDir dir("full_disk");
  TinyFilesystem tiny(dir.path / "tiny");
  if (!tiny.mounted) GTEST_SKIP() << "cannot mount a tmpfs here";
  const auto out = tiny.path / "run";
  // A 10 s hover logs about 900 kB: the disk fills a quarter of the way in.
  EXPECT_EQ(run_to_end({"run", source_path("scenarios/hover_sea.yaml"), "--out", out.string(), "--no-plots"}), 1);
  ASSERT_TRUE(std::filesystem::exists(out / "log.csv"));
  EXPECT_GT(std::filesystem::file_size(out / "log.csv"), 100000u);
  EXPECT_EQ(check_output(out / "log.csv"), "");
  EXPECT_FALSE(std::filesystem::exists(out / "metrics.json"));
}

// The stand, the paper suite and the gap workflow on a disk that fills while they write
// (stand.json and its plots at the end, the paper's run logs during the runs, the gap's
// report and plots): each stops with the system's reason in one line, and every file it
// left at a final path is complete or a valid log prefix. (A gnuplot PNG truncated by the
// full disk reached its final path before plots checked gnuplot's output for the end chunk.)
TEST(FailingDisk, AFullDiskStopsStandPaperAndGapWithTheReasonKeepingValidFiles) {
  ScratchDir dir("full_disk_commands");
  TinyFilesystem tiny(dir.path / "tiny");
  if (!tiny.mounted) GTEST_SKIP() << "cannot mount a tmpfs here";
  const auto index = dir.path / "paper.yaml";
  std::ofstream(index) << "comparisons:\n"
                          "  - {id: hover.pos_err_max_m, metric: pos_err_max_m, sea: " << source_path("scenarios/hover_sea.yaml")
                       << ", cea: " << source_path("scenarios/hover_cea.yaml") << ", paper_sea: 0.02, paper_cea: 0.03, better: sea_lower}\n";
  const auto metrics = dir.path / "m.yaml";
  std::ofstream(metrics) << "stand: {revolutions: 6}\nmetrics:\n"
                            "  - {id: g, value: 80, sigma: 2, source: test, stand: gamma0_deg, at: {thrust_n: 9}}\n"
                            "  - {id: k, value: 4, sigma: 0.2, source: test, stand: k_a_n_m, at: {thrust_n: 9}}\n";
  struct Case {
    std::string name;
    std::vector<std::string> args;
    std::uintmax_t free_bytes;  // less than the command writes (measured: stand 290 kB, paper 560 kB, gap 72 kB)
  };
  const std::vector<Case> cases = {
      {"stand", {"stand", "--quick"}, 160 * 1024},
      {"paper", {"paper", "--index", index.string(), "--set", "duration=3"}, 160 * 1024},
      {"gap", {"gap", "--metrics", metrics.string(), "--entries", "hinge_friction", "--max-iterations", "2"}, 40 * 1024},
  };
  for (const Case& c : cases) {
    tiny.leave(c.free_bytes);
    const auto out = tiny.path / c.name;
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--out", out.string()});
    const auto err_file = dir.path / (c.name + ".stderr");
    EXPECT_EQ(run_to_end(args, err_file), 1) << c.name;
    const std::string err = slurp(err_file);
    EXPECT_NE(err.find("No space left on device"), std::string::npos) << c.name << ": " << err;
    const KillReport r = check_directory(out, c.name + " on a full disk");
    std::printf("[full disk] %s: %d output file(s) valid, %d temporary; %s", c.name.c_str(), r.outputs, r.temporaries, err.c_str());
  }
}

}  // namespace
}  // namespace hongsim
