#include "sweep/sweep_runner.h"

#include <fcntl.h>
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

pid_t spawn(const fs::path& exe, const std::vector<std::string>& args, const fs::path& part) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = (part / "stdout.txt").string(), err = (part / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_s = {exe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int e = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (e != 0) throw std::runtime_error("sweep: cannot run " + exe.string() + ": " + std::strerror(e));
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
  const json j = io::read_json(dir / "stand.json");
  for (const auto& t : j.at("throttles"))
    if (t.at("thrust_fraction_of_hover").get<double>() == 1.0)
      for (const char* k : {"throttle", "K_a_Nm", "gamma0_deg", "analytic_K_a_Nm", "analytic_gamma0_deg", "speed_rad_s", "thrust_N", "linear_r2"})
        m[std::string("hover_") + k] = t.value(k, json(nullptr));
  return m;
}

SweepSummary run_sweep_local(const SweepSpec& spec, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(jobs_dir(o.out));
  const std::vector<Job> jobs = expand_jobs(spec);
  SweepSummary s;
  s.total = static_cast<int>(jobs.size());
  std::vector<Job> todo;
  for (const Job& j : jobs) {
    if (finished(o.out, j)) {
      ++s.skipped;
    } else {
      todo.push_back(j);
    }
  }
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
  for (const auto& m : metric_names) csv << ',' << m;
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
