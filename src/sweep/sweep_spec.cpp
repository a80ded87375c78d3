#include "sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "gap/gap_eval.h"
#include "io/one_line.h"
#include "sim/model_overlay.h"
#include "sim/yaml_reader.h"

namespace hongsim::sweep {
namespace {

constexpr int kMaxJobs = 1000000;  // a spec that expands beyond this is a mistake

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// The numbers of a scalar or a list (a random axis's bounds).
std::vector<double> numbers(MapReader& r, const YAML::Node& n, const std::string& key) {
  std::vector<double> out;
  auto one = [&](const YAML::Node& x) {
    try {
      const double v = x.as<double>();
      if (!std::isfinite(v)) throw YAML::Exception(x.Mark(), "not finite");
      out.push_back(v);
    } catch (const YAML::Exception&) {
      r.fail(x, "key '" + r.key_path(key) + "': expected a finite number or a list of them");
    }
  };
  if (n.IsSequence()) {
    for (const auto& x : n) one(x);
  } else {
    one(n);
  }
  if (out.empty()) r.fail(n, "key '" + r.key_path(key) + "': empty");
  return out;
}

}  // namespace

SweepSpec load_sweep_spec(const std::filesystem::path& file) {
  const YAML::Node root = load_yaml_mapping(file, "sweep spec");
  SweepSpec s;
  s.file = file;
  MapReader r(root, file.string(), "");
  s.name = r.text("name", file.stem().string());
  s.command = r.text("command", "", {"run", "stand", "gap-eval"});
  if (s.command.empty()) r.fail(root, "key 'command' is required (run, stand or gap-eval)");
  if (r.has("base")) {
    if (s.command != "run") r.fail(r.get("base"), "key 'base': only a run sweep has a base scenario");
    s.base = file.parent_path() / r.text("base", "");
    if (!path_exists(s.base)) r.fail(r.get("base"), "key 'base': no file " + io::quoted(s.base.string(), 240));
  } else if (s.command == "run") {
    r.fail(root, "key 'base' is required for a run sweep (the scenario)");
  }
  s.set = string_list(r, "set");
  if (!s.set.empty() && s.command != "run") r.fail(r.get("set"), "key 'set': only a run sweep takes scenario overrides");
  s.args = string_list(r, "args");
  s.draw_seed = static_cast<std::uint64_t>(r.number("seed", 1, 0, 9.0e15));
  if (r.has("seeds")) {
    const YAML::Node n = r.get("seeds");
    if (s.command != "run") r.fail(n, "key 'seeds': the stand has no noise to seed");
    if (!n.IsSequence() || n.size() == 0) r.fail(n, "key 'seeds': expected a non-empty list of integers");
    for (const auto& x : n) {
      try {
        s.seeds.push_back(x.as<std::int64_t>());
      } catch (const YAML::Exception&) {
        r.fail(x, "key 'seeds': expected integers");
      }
    }
  } else {
    s.seeds.push_back(std::nullopt);
  }
  if (s.command == "gap-eval") {
    // The gap workflow's evaluation: one job per case of gap-eval's plan (its seeds and --only).
    if (r.has("axes")) r.fail(r.get("axes"), "key 'axes': a gap-eval sweep's jobs are its plan's cases ('cases')");
    gap::GapEvalOptions plan;
    if (r.has("plan")) {
      MapReader p(r.get("plan"), file.string(), "plan");
      plan.seeds = static_cast<int>(p.number("seeds", plan.seeds, 1, 1000));
      plan.only = p.text("only", plan.only, {"all", "flight", "stand"});
      p.finish();
    }
    s.gap_eval_seeds = plan.seeds;
    s.gap_eval_only = plan.only;
    const std::vector<std::string> all = gap::gap_eval_case_ids(plan);
    Axis axis{"case", {}};
    const YAML::Node c = r.get("cases");
    if (!c || (c.IsScalar() && c.Scalar() == "all")) {
      axis.values = all;
    } else if (c.IsSequence()) {
      for (const auto& x : c) {
        if (!x.IsScalar() || std::find(all.begin(), all.end(), x.Scalar()) == all.end())
          r.fail(x, "key 'cases': '" + (x.IsScalar() ? x.Scalar() : std::string("?")) + "' is not a case of the plan (hongsim gap-eval --list-cases)");
        axis.values.push_back(x.Scalar());
      }
    } else {
      r.fail(c, "key 'cases': expected 'all' or a list of case ids");
    }
    if (axis.values.empty()) r.fail(root, "the plan has no cases");
    s.axes.push_back(axis);
    r.finish();
    return s;
  }
  if (!r.has("axes")) r.fail(root, "key 'axes' is required (a list of {key, values} or {key, random})");
  const YAML::Node axes = r.get("axes");
  if (!axes.IsSequence() || axes.size() == 0) r.fail(axes, "key 'axes': expected a non-empty list");
  std::mt19937_64 rng(s.draw_seed);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    MapReader a(axes[i], file.string(), "axes[" + std::to_string(i) + "]");
    Axis axis;
    axis.key = a.text("key", "");
    if (axis.key.empty()) a.fail(axes[i], "key '" + a.key_path("key") + "' is required");
    if (s.command == "stand" && axis.key.rfind("effects.", 0) != 0)
      a.fail(axes[i], "key '" + a.key_path("key") + "' = '" + axis.key + "': a stand sweep varies overlay keys (effects.<effect>.<parameter>)");
    for (const Axis& other : s.axes)
      if (other.key == axis.key) a.fail(axes[i], "key '" + axis.key + "' appears on two axes");
    const bool listed = a.has("values"), drawn = a.has("random");
    if (listed == drawn) a.fail(axes[i], "'" + a.key_path("") + "' needs exactly one of 'values' and 'random'");
    if (listed) {
      const YAML::Node v = a.get("values");
      if (!v.IsSequence() || v.size() == 0) a.fail(v, "key '" + a.key_path("values") + "': expected a non-empty list");
      for (const auto& x : v) axis.values.push_back(flow(x));
    } else {
      MapReader d(a.get("random"), file.string(), a.key_path("random"));
      const int count = static_cast<int>(d.number("count", 0, 1, kMaxJobs));
      const std::vector<double> lo = numbers(d, d.get("lo"), "lo"), hi = numbers(d, d.get("hi"), "hi");
      if (lo.size() != hi.size()) d.fail(d.get("hi"), "keys 'lo' and 'hi' must have the same length");
      for (std::size_t k = 0; k < lo.size(); ++k)
        if (!(hi[k] >= lo[k])) d.fail(d.get("hi"), "key '" + d.key_path("hi") + "': below 'lo'");
      d.finish();
      for (int c = 0; c < count; ++c) {
        std::string v = lo.size() > 1 ? "[" : "";
        for (std::size_t k = 0; k < lo.size(); ++k) {
          const double x = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
          v += (k ? ", " : "") + number_text(x);
        }
        if (lo.size() > 1) v += "]";
        axis.values.push_back(v);
      }
    }
    a.finish();
    s.axes.push_back(axis);
  }
  r.finish();
  double n = static_cast<double>(s.seeds.size());
  for (const Axis& a : s.axes) n *= static_cast<double>(a.values.size());
  if (n > kMaxJobs) r.fail(axes, "the sweep expands to " + number_text(n) + " jobs, more than " + std::to_string(kMaxJobs));
  return s;
}

std::vector<Job> expand_jobs(const SweepSpec& s) {
  std::size_t total = s.seeds.size();
  for (const Axis& a : s.axes) total *= a.values.size();
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total).size()));
  std::vector<Job> jobs;
  jobs.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    Job j;
    j.index = static_cast<int>(k);
    std::string id = std::to_string(k);
    j.id = std::string(width - id.size(), '0') + id;
    std::size_t rest = k;
    j.seed = s.seeds[rest % s.seeds.size()];
    rest /= s.seeds.size();
    std::vector<std::pair<std::string, std::string>> params(s.axes.size());
    for (std::size_t i = s.axes.size(); i-- > 0;) {
      const Axis& a = s.axes[i];
      params[i] = {a.key, a.values[rest % a.values.size()]};
      rest /= a.values.size();
    }
    j.params = params;
    jobs.push_back(j);
  }
  return jobs;
}

std::vector<std::string> job_arguments(const SweepSpec& s, const Job& j, const std::filesystem::path& out) {
  std::vector<std::string> a;
  if (s.command == "gap-eval") {
    a = {"gap-eval", "--out", out.string(), "--seeds", std::to_string(s.gap_eval_seeds), "--only", s.gap_eval_only,
         "--case", j.params.at(0).second, "--quiet"};
  } else if (s.command == "run") {
    a = {"run", s.base.string()};
    for (const auto& set : s.set) { a.push_back("--set"); a.push_back(set); }
    for (const auto& [k, v] : j.params) { a.push_back("--set"); a.push_back(k + "=" + v); }
    if (j.seed) { a.push_back("--seed"); a.push_back(std::to_string(*j.seed)); }
    a.insert(a.end(), {"--out", out.string(), "--quiet", "--no-plots"});
  } else {
    // The job's overlay: effects.<effect>.<parameter> -> {effect: {parameter: value}}.
    EffectOverlay overlay;
    for (const auto& [k, v] : j.params) {
      const std::string rest = k.substr(std::string("effects.").size());
      const auto dot = rest.find('.');
      if (dot == std::string::npos)
        throw std::runtime_error(s.file.string() + ": axis key '" + io::quoted(k) + "' is not effects.<effect>.<parameter>");
      std::vector<double> values;
      const YAML::Node n = YAML::Load(v);
      if (n.IsSequence())
        for (const auto& x : n) values.push_back(x.as<double>());
      else
        values.push_back(n.as<double>());
      overlay[rest.substr(0, dot)][rest.substr(dot + 1)] = values;
    }
    write_overlay_file(out / "overlay.yaml", overlay, "sweep " + s.name + ", job " + j.id);
    a = {"stand", "--overlay", (out / "overlay.yaml").string(), "--out", out.string(), "--quiet"};
  }
  a.insert(a.end(), s.args.begin(), s.args.end());
  return a;
}

}  // namespace hongsim::sweep
