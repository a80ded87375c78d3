#include "sweep/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/json_file.h"
#include "sim/progress.h"

extern char** environ;

namespace hongsim::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path jobs_dir(const fs::path& out) { return out / "jobs"; }

json params_json(const Job& j) {
  json p = json::object();
  for (const auto& [k, v] : j.params) p[k] = v;
  return p;
}

json job_record(const Job& j) {
  return {{"id", j.id}, {"params", params_json(j)}, {"seed", j.seed ? json(*j.seed) : json(nullptr)}};
}

// A finished job whose record is this job's (a spec edited in place gives other jobs the same
// ids: refused rather than mixed).
bool finished(const fs::path& out, const Job& j) {
  const fs::path f = jobs_dir(out) / j.id / "job.json";
  if (!fs::exists(f)) return false;
  const json rec = io::read_json(f);
  if (rec.value("params", json()) != params_json(j) || rec.value("seed", json()) != job_record(j)["seed"])
    throw std::runtime_error(f.string() + ": job " + j.id + " was run with other parameters; the spec changed since, "
                             "so use a new --out");
  return rec.value("status", "") == "ok";
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "(no message on stderr)" : last;
}

struct Running {
  Job job;
  fs::path part;
  std::chrono::steady_clock::time_point started;
};

// A job process dies with the sweep (PR_SET_PDEATHSIG): a sweep killed with -9 must not leave
// jobs writing into directories its re-run starts afresh.
pid_t spawn(const fs::path& exe, const std::vector<std::string>& args, const fs::path& part) {
  std::vector<std::string> argv_s = {exe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (part / "stdout.txt").string(), err = (part / "stderr.txt").string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("sweep: fork: ") + std::strerror(errno));
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int in = ::open("/dev/null", O_RDONLY), o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0 || ::dup2(in, 0) < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Ends a job: its record into its directory, the directory renamed into place.
void finish_job(const SweepSpec& spec, const Running& r, bool ok, const fs::path& out) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
  json rec = job_record(r.job);
  rec["wall_s"] = wall;
  rec["status"] = ok ? "ok" : "failed";
  if (ok) {
    try {
      rec["metrics"] = job_metrics(spec, r.part);
    } catch (const std::exception& e) {
      ok = false;
      rec["status"] = "failed";
      rec["error"] = std::string("its outputs: ") + e.what();
    }
  } else {
    rec["error"] = last_line(r.part / "stderr.txt");
  }
  io::write_json(r.part / "job.json", rec);
  const fs::path final_dir = jobs_dir(out) / (ok ? r.job.id : r.job.id + ".failed");
  fs::remove_all(final_dir);
  fs::rename(r.part, final_dir);
  if (ok) fs::remove_all(jobs_dir(out) / (r.job.id + ".failed"));
}

double number_or_nan(const json& v) { return v.is_number() ? v.get<double>() : NAN; }

}  // namespace

json job_metrics(const SweepSpec& spec, const fs::path& dir) {
  json m = json::object();
  if (spec.command == "run") {
    const json j = io::read_json(dir / "metrics.json");
    for (const auto& [k, v] : j.items())
      if (v.is_number() || v.is_null()) m[k] = v;
    return m;
  }
  if (spec.command == "gap-eval") {
    for (const auto& entry : fs::directory_iterator(dir / "cases")) {
      const json score = io::read_json(entry.path() / "score.json");
      if (score.contains("error")) throw std::runtime_error("case " + entry.path().filename().string() + ": " + score["error"].dump());
      for (const auto& [k, v] : score.items()) {
        if (v.is_boolean()) m[k] = v.get<bool>() ? 1 : 0;
        else if (v.is_number() || v.is_null()) m[k] = v;
        else if (k == "statistics")
          for (const auto& [sk, sv] : v.items())
            if (sv.is_number()) m[sk] = sv;
      }
    }
    return m;
  }
  const json j = io::read_json(dir / "stand.json");
  for (const auto& t : j.at("throttles"))
    if (t.at("thrust_fraction_of_hover").get<double>() == 1.0)
      for (const char* k : {"throttle", "K_a_Nm", "gamma0_deg", "analytic_K_a_Nm", "analytic_gamma0_deg", "speed_rad_s", "thrust_N", "linear_r2"})
        m[std::string("hover_") + k] = t.value(k, json(nullptr));
  return m;
}

namespace {

// Runs a program to its end; its stdout. Throws with its stderr's last line if it fails.
std::string capture(const std::vector<std::string>& args) {
  int out_pipe[2];
  if (::pipe(out_pipe) != 0) throw std::runtime_error("sweep: pipe failed");
  const fs::path err = fs::temp_directory_path() / ("hongsim_sweep_" + std::to_string(::getpid()) + ".err");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& x : a) argv.push_back(x.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int e = ::posix_spawnp(&pid, a[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  if (e != 0) {
    ::close(out_pipe[0]);
    throw std::runtime_error("sweep: cannot run " + a[0] + ": " + std::strerror(e) + (e == ENOENT ? " (is Slurm installed?)" : ""));
  }
  std::string text;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(out_pipe[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) text.append(buf, static_cast<std::size_t>(n));
  ::close(out_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string message = last_line(err);
  fs::remove(err);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("sweep: " + a[0] + " failed: " + message);
  return text;
}

std::vector<Job> jobs_to_run(const std::vector<Job>& jobs, const fs::path& out, int& skipped) {
  std::vector<Job> todo;
  skipped = 0;
  for (const Job& j : jobs) {
    if (finished(out, j)) ++skipped;
    else todo.push_back(j);
  }
  return todo;
}

}  // namespace

bool run_sweep_job(const SweepSpec& spec, const SweepOptions& o, int index) {
  const std::vector<Job> jobs = expand_jobs(spec);
  if (index < 0 || index >= static_cast<int>(jobs.size()))
    throw std::runtime_error("sweep: --run-job " + std::to_string(index) + " is not a job of " + spec.file.string() +
                             " (0.." + std::to_string(jobs.size() - 1) + ")");
  const Job& j = jobs[index];
  if (finished(o.out, j)) return true;
  fs::create_directories(jobs_dir(o.out));
  Running r{j, jobs_dir(o.out) / (j.id + ".part"), std::chrono::steady_clock::now()};
  fs::remove_all(r.part);
  fs::create_directories(r.part);
  const pid_t pid = spawn(o.executable, job_arguments(spec, j, r.part), r.part);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  finish_job(spec, r, ok, o.out);
  return ok && fs::exists(jobs_dir(o.out) / j.id);
}

SweepSummary run_sweep_slurm(const SweepSpec& spec, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Job> jobs = expand_jobs(spec);
  SweepSummary s;
  s.total = static_cast<int>(jobs.size());
  const std::vector<Job> todo = jobs_to_run(jobs, o.out, s.skipped);
  if (!todo.empty()) {
    const fs::path slurm = fs::absolute(o.out) / "slurm";
    fs::create_directories(slurm);
    // Array task k runs the k-th job still to run (todo.txt holds their indices).
    std::string list;
    for (const Job& j : todo) list += std::to_string(j.index) + "\n";
    io::write_file_atomically(slurm / "todo.txt", list);
    auto quoted = [](const std::string& x) {
      std::string q = "'";
      for (char c : x) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    const std::string script = "#!/bin/sh\n# hongsim sweep " + spec.name + ": one array task per job still to run\n"
                               "index=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + quoted((slurm / "todo.txt").string()) + ")\n"
                               "exec " + quoted(o.executable.string()) + " sweep " + quoted(fs::absolute(spec.file).string()) +
                               " --out " + quoted(fs::absolute(o.out).string()) + " --run-job \"$index\" --quiet\n";
    io::write_file_atomically(slurm / "array.sh", script);
    fs::permissions(slurm / "array.sh", fs::perms::owner_all, fs::perm_options::add);
    std::vector<std::string> sbatch = {"sbatch", "--parsable", "--job-name=hongsim-" + spec.name,
                                       "--array=0-" + std::to_string(todo.size() - 1) + "%" + std::to_string(std::max(1, o.jobs)),
                                       "--ntasks=1", "--cpus-per-task=1", "--output=" + (slurm / "%A_%a.out").string(),
                                       "--chdir=" + fs::current_path().string()};
    sbatch.insert(sbatch.end(), o.sbatch_args.begin(), o.sbatch_args.end());
    sbatch.push_back((slurm / "array.sh").string());
    std::string id = capture(sbatch);
    id = id.substr(0, id.find_first_of(";\n"));
    if (id.empty()) throw std::runtime_error("sweep: sbatch printed no job id");
    io::write_file_atomically(slurm / "job_id.txt", id + "\n");
    Progress progress("hongsim sweep " + spec.name + " on Slurm (array job " + id + ")", static_cast<int>(todo.size()), o.quiet);
    int reported = 0;
    while (true) {
      const std::string queued = capture({"squeue", "--noheader", "--jobs=" + id, "--format=%i"});
      int done = 0;
      for (const Job& j : todo)
        done += fs::exists(jobs_dir(o.out) / j.id / "job.json") || fs::exists(jobs_dir(o.out) / (j.id + ".failed") / "job.json");
      if (done > reported) {
        progress.advance(done - reported);
        reported = done;
      }
      if (queued.find_first_not_of(" \n") == std::string::npos) break;
      ::usleep(static_cast<useconds_t>(o.poll_s * 1e6));
    }
  }
  for (const Job& j : todo) {
    if (fs::exists(jobs_dir(o.out) / j.id / "job.json")) ++s.ran;
    else ++s.failed;  // failed, or an array task that never ran (cancelled, node lost)
  }
  collect_sweep(spec, o.out);
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

SweepSummary run_sweep_local(const SweepSpec& spec, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(jobs_dir(o.out));
  const std::vector<Job> jobs = expand_jobs(spec);
  SweepSummary s;
  s.total = static_cast<int>(jobs.size());
  const std::vector<Job> todo = jobs_to_run(jobs, o.out, s.skipped);
  Progress progress("hongsim sweep " + spec.name + " (" + std::to_string(s.skipped) + " of " + std::to_string(s.total) +
                        " done before)", static_cast<int>(todo.size()), o.quiet);
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < std::max(1, o.jobs)) {
      const Job& j = todo[next++];
      Running r{j, jobs_dir(o.out) / (j.id + ".part"), std::chrono::steady_clock::now()};
      fs::remove_all(r.part);  // what a killed sweep left
      fs::create_directories(r.part);
      const pid_t pid = spawn(o.executable, job_arguments(spec, j, r.part), r.part);
      running.emplace(pid, std::move(r));
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    finish_job(spec, it->second, ok, o.out);
    if (ok && fs::exists(jobs_dir(o.out) / it->second.job.id)) ++s.ran;
    else ++s.failed;
    running.erase(it);
    progress.advance();
  }
  collect_sweep(spec, o.out);
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

void collect_sweep(const SweepSpec& spec, const fs::path& out) {
  const std::vector<Job> jobs = expand_jobs(spec);
  json list = json::array();
  std::set<std::string> metric_names;
  for (const Job& j : jobs) {
    json rec = job_record(j);
    rec["status"] = "missing";
    for (const fs::path& d : {jobs_dir(out) / j.id, jobs_dir(out) / (j.id + ".failed")})
      if (fs::exists(d / "job.json")) {
        rec = io::read_json(d / "job.json");
        break;
      }
    if (rec.contains("metrics"))
      for (const auto& [k, v] : rec["metrics"].items()) metric_names.insert(k);
    list.push_back(rec);
  }
  int ok = 0, failed = 0;
  for (const auto& r : list) {
    ok += r["status"] == "ok";
    failed += r["status"] == "failed";
  }
  io::write_json(out / "sweep.json", {{"name", spec.name}, {"command", spec.command}, {"spec", spec.file.string()},
                                      {"jobs_total", list.size()}, {"jobs_ok", ok}, {"jobs_failed", failed}, {"jobs", list}});
  std::ostringstream csv;
  csv.precision(17);
  csv << "id,seed";
  for (const Axis& a : spec.axes) csv << ',' << a.key;
  csv << ",status,wall_s";
  // A metric named like one of the sweep's own columns (a gap-eval case's seed and wall time)
  // is headed "metric.<name>".
  std::set<std::string> own = {"id", "seed", "status", "wall_s"};
  for (const Axis& a : spec.axes) own.insert(a.key);
  for (const auto& m : metric_names) csv << ',' << (own.count(m) ? "metric." + m : m);
  csv << '\n';
  auto cell = [](std::string v) {  // a list value holds commas: quoted, as RFC 4180 does
    if (v.find_first_of(",\"") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const json& r = list[k];
    csv << jobs[k].id << ',' << (jobs[k].seed ? std::to_string(*jobs[k].seed) : std::string());
    for (const auto& [key, v] : jobs[k].params) csv << ',' << cell(v);
    csv << ',' << r["status"].get<std::string>() << ',';
    if (r.contains("wall_s")) csv << r["wall_s"].get<double>();
    for (const auto& m : metric_names) {
      csv << ',';
      if (r.contains("metrics") && r["metrics"].contains(m)) {
        const double v = number_or_nan(r["metrics"][m]);
        if (std::isfinite(v)) csv << v;
      }
    }
    csv << '\n';
  }
  io::write_file_atomically(out / "sweep.csv", csv.str());
}

}  // namespace hongsim::sweep
