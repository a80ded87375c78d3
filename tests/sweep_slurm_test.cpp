// hongsim sweep --backend slurm against a real single-node Slurm started for the test (Debian's
// slurmctld, slurmd and munged; configuration, state, sockets and logs in a temporary directory,
// loopback only, ports from the test's PID): a 4-job sweep runs as a job array, 2 tasks at a time
// on the node's 2 CPUs, and every job's log equals the local backend's bit for bit. The test
// stops every daemon it started, by PID. Skipped where Slurm is not installed or the test is not
// root (slurmd runs jobs as their user).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "io/json_file.h"
#include "support/scratch_dir.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_spec.h"

extern char** environ;

namespace hongsim::sweep {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDir;
using testing_support::slurp;

// Runs a program to its end; its exit status (stdout to `out` if given).
int run(std::vector<std::string> args, const fs::path& out = "/dev/null") {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  const int e = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (e != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// munged, slurmctld and slurmd for one node, torn down (by PID) when it goes.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(const fs::path& dir) : dir_(dir) {
    for (const char* d : {"state", "spool", "log"}) fs::create_directories(dir_ / d);
    {
      std::ofstream key(dir_ / "munge.key", std::ios::binary);
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::vector<char> bytes(1024);
      random.read(bytes.data(), bytes.size());
      key.write(bytes.data(), bytes.size());
    }
    fs::permissions(dir_ / "munge.key", fs::perms::owner_read, fs::perm_options::replace);
    const int port = 17000 + 2 * (getpid() % 4000);
    std::ofstream conf(dir_ / "slurm.conf");
    conf << "ClusterName=hongsimtest\nSlurmctldHost=localhost(127.0.0.1)\nSlurmctldPort=" << port << "\nSlurmdPort=" << port + 1
         << "\nSlurmUser=root\nAuthType=auth/munge\nAuthInfo=socket=" << (dir_ / "munge.sock").string()
         << "\nCredType=cred/munge\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
            "SelectTypeParameters=CR_Core\nSchedulerType=sched/backfill\nMpiDefault=none\nReturnToService=2\n"
            "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
         << "StateSaveLocation=" << (dir_ / "state").string() << "\nSlurmdSpoolDir=" << (dir_ / "spool").string()
         << "\nSlurmctldPidFile=" << (dir_ / "slurmctld.pid").string() << "\nSlurmdPidFile=" << (dir_ / "slurmd.pid").string()
         << "\nSlurmctldLogFile=" << (dir_ / "log/slurmctld.log").string() << "\nSlurmdLogFile=" << (dir_ / "log/slurmd.log").string()
         << "\nNodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\nPartitionName=main Nodes=localhost Default=YES "
            "MaxTime=INFINITE State=UP\n";
    conf.close();
    ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
    ok_ = run({"munged", "--socket=" + (dir_ / "munge.sock").string(), "--pid-file=" + (dir_ / "munged.pid").string(),
               "--log-file=" + (dir_ / "munged.log").string(), "--seed-file=" + (dir_ / "munge.seed").string(),
               "--key-file=" + (dir_ / "munge.key").string()}) == 0 &&
          run({"slurmctld", "-c"}) == 0 && run({"slurmd", "-c"}) == 0;
    for (int k = 0; ok_ && k < 60; ++k) {  // up to 30 s for the node to report idle
      run({"sinfo", "--noheader", "--format=%t"}, dir_ / "sinfo.txt");
      if (slurp(dir_ / "sinfo.txt").find("idle") != std::string::npos) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ok_ = false;
  }
  ~SingleNodeSlurm() {
    for (const char* f : {"slurmd.pid", "slurmctld.pid", "munged.pid"}) {
      std::ifstream in(dir_ / f);
      pid_t pid = 0;
      if (!(in >> pid) || pid <= 1) continue;
      ::kill(pid, SIGTERM);
      for (int k = 0; k < 100 && ::kill(pid, 0) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (::kill(pid, 0) == 0) ::kill(pid, SIGKILL);
    }
    ::unsetenv("SLURM_CONF");
  }
  bool ok() const { return ok_; }
  std::string logs() const { return slurp(dir_ / "log/slurmctld.log") + slurp(dir_ / "log/slurmd.log"); }

 private:
  fs::path dir_;
  bool ok_ = false;
};

TEST(SweepSlurm, JobArrayOnARealSingleNodeSlurmEqualsTheLocalBackend) {
  if (::getuid() != 0) GTEST_SKIP() << "slurmd runs jobs as their user: the test needs root";
  if (run({"sh", "-c", "command -v slurmctld && command -v slurmd && command -v munged && command -v sbatch"}) != 0)
    GTEST_SKIP() << "Slurm is not installed (scripts/setup.sh installs slurm-wlm and munge)";
  ScratchDir dir("sweep_slurm");
  const fs::path spec_file = dir.path / "s.yaml";
  std::ofstream(spec_file) << "name: slurm_tiny\ncommand: run\nbase: " << HONGSIM_SOURCE_DIR
                           << "/scenarios/hover_sea.yaml\nset: [duration=0.3]\nseeds: [1, 2]\naxes:\n"
                              "  - {key: effects.mass_error.delta_kg, values: [0, 0.1]}\n";
  const SweepSpec spec = load_sweep_spec(spec_file);
  SweepOptions local;
  local.out = dir.path / "local";
  local.executable = HONGSIM_EXECUTABLE;
  local.quiet = true;
  ASSERT_EQ(run_sweep_local(spec, local).ran, 4);

  SingleNodeSlurm slurm(dir.path / "cluster");
  ASSERT_TRUE(slurm.ok()) << slurm.logs();
  SweepOptions on_slurm = local;
  on_slurm.out = dir.path / "slurm";
  on_slurm.poll_s = 0.5;
  const SweepSummary s = run_sweep_slurm(spec, on_slurm);
  EXPECT_EQ(s.ran, 4) << slurm.logs();
  EXPECT_EQ(s.failed, 0);
  for (const Job& j : expand_jobs(spec))
    EXPECT_EQ(slurp(on_slurm.out / "jobs" / j.id / "log.csv"), slurp(local.out / "jobs" / j.id / "log.csv")) << j.id;
  EXPECT_EQ(io::read_json(on_slurm.out / "sweep.json").at("jobs_ok"), 4);
  // Resumed: nothing left to submit.
  EXPECT_EQ(run_sweep_slurm(spec, on_slurm).skipped, 4);
}

}  // namespace
}  // namespace hongsim::sweep
