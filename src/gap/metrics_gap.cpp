#include "gap/metrics_gap.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Dense>

#include "gap/components.h"
#include "gap/effect_library.h"
#include "gap/fit.h"
#include "gap/metric_model.h"
#include "gap/metrics_report.h"
#include "gap/statistics.h"
#include "io/atomic_file.h"
#include "io/json_file.h"
#include "sim/progress.h"
#include "stand/parallel_jobs.h"

namespace hongsim::gap {
namespace {

constexpr int kScanPoints = 5;      // a scalar entry's range is probed at 6 points (ends included)
constexpr int kFittedPerStep = 3;   // candidates a step fits with the simulator in the loop
constexpr int kMaxSteps = 3;        // entries named at most

// One evaluation of every metric on a model variant; `ok` false if the simulator failed there.
struct Point {
  std::vector<double> sim;
  bool ok = false;
  std::string error;
};

class Evaluator {
 public:
  Evaluator(const MetricModel& model, std::filesystem::path work) : model_(model), work_(std::move(work)) {}
  // `only`: the metrics to compute (nullptr: all).
  Point operator()(const EffectOverlay& extra, const std::vector<int>* only = nullptr) {
    const std::filesystem::path dir = work_ / std::to_string(next_++);
    Point p;
    try {
      p.sim = model_.evaluate(extra, dir, only);
      p.ok = true;
    } catch (const std::exception& e) {
      p.error = e.what();
    }
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    ++count_;
    return p;
  }
  int count() const { return count_; }

 private:
  const MetricModel& model_;
  std::filesystem::path work_;
  std::atomic<int> next_{0}, count_{0};
};

// A candidate of one naming step: an entry added to the ones named so far.
struct Candidate {
  int entry = -1;
  std::vector<int> comps;           // its components
  std::vector<double> start;        // the scan's best values (its components)
  double chi2_scan = NAN;           // at `start` (or the linear prediction, for a vector entry)
  nlohmann::json scan = nlohmann::json::array();
  bool fitted = false;
  FitResult fit;                    // over named + this entry's components
  double chi2_fit = NAN;
  double chi2() const { return fitted ? chi2_fit : chi2_scan; }
};

std::string fmt(double v, int precision = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace

GapResult run_metrics_gap(const GapOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (o.out_dir.empty()) throw std::runtime_error("gap: no output directory");
  EffectLibrary lib = gap_library(o);
  const EffectOverlay model_overlay = nominal_overlay(o);
  const MetricModel mm(load_measured_metrics(o.metrics), model_overlay);
  const auto& metrics = mm.metrics().metrics;
  const int M = static_cast<int>(metrics.size());
  std::vector<int> train, holdout;
  for (int i = 0; i < M; ++i) (metrics[i].holdout ? holdout : train).push_back(i);
  const int n_train = static_cast<int>(train.size()), n_holdout = static_cast<int>(holdout.size());

  std::vector<std::string> not_applicable;
  const std::vector<Component> comps = library_components(lib, mm.models(), true, &not_applicable);
  if (comps.empty()) throw std::runtime_error("gap: no library entry acts on the metrics' models");
  std::filesystem::create_directories(o.out_dir);
  Evaluator evaluate(mm, o.out_dir / "runs");

  auto z_of = [&](const std::vector<double>& sim, const std::vector<int>& idx) {
    Eigen::VectorXd z(idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) z[j] = mm.residual(idx[j], sim[idx[j]]) / metrics[idx[j]].sigma;
    return z;
  };
  auto chi2_of = [&](const std::vector<double>& sim, const std::vector<int>& idx) { return z_of(sim, idx).squaredNorm(); };

  // 1. Compare.
  if (!o.quiet) std::fprintf(stderr, "hongsim gap: %d measured metrics (%d held out), the nominal model\n", M, n_holdout);
  const Point nominal = evaluate({});
  if (!nominal.ok) throw std::runtime_error("gap: the nominal model fails on the metrics: " + nominal.error);
  const double chi2_0 = chi2_of(nominal.sim, train);
  const double p_0 = chi2_p(chi2_0, n_train);
  const double alpha = o.selection.alpha;
  const bool gap_found = p_0 < alpha;

  // 2. Localise: the metrics beyond the Bonferroni bound (two-sided, over all metrics).
  auto two_sided_p = [](double z) { return std::erfc(std::fabs(z) / std::sqrt(2.0)); };

  // 3-4. Name and add.
  std::vector<int> use;         // named components
  std::vector<double> theta;    // their values
  std::vector<int> named_entries;
  std::vector<double> named_confidence;
  double chi2_cur = chi2_0;
  FitResult last_fit;
  nlohmann::json steps = nlohmann::json::array();
  for (int step = 0; gap_found && step < kMaxSteps; ++step) {
    // Scan every entry not named yet, on top of the named ones.
    std::vector<Candidate> cands;
    std::vector<std::string> too_many_parameters;  // would leave no degree of freedom
    for (int e = 0; e < static_cast<int>(lib.entries.size()); ++e) {
      if (std::find(named_entries.begin(), named_entries.end(), e) != named_entries.end()) continue;
      Candidate c;
      c.entry = e;
      for (int k = 0; k < static_cast<int>(comps.size()); ++k)
        if (comps[k].entry == e) c.comps.push_back(k);
      if (c.comps.empty()) continue;
      if (static_cast<int>(use.size() + c.comps.size()) >= n_train) {  // leave a degree of freedom
        too_many_parameters.push_back(lib.entries[e].name);
        continue;
      }
      cands.push_back(c);
    }
    struct Probe { int cand, comp; double value; };
    std::vector<Probe> probes;
    for (int ci = 0; ci < static_cast<int>(cands.size()); ++ci) {
      const Candidate& c = cands[ci];
      for (int j = 0; j < static_cast<int>(c.comps.size()); ++j) {
        const Component& k = comps[c.comps[j]];
        if (c.comps.size() == 1) {
          for (int i = 0; i <= kScanPoints; ++i) probes.push_back({ci, j, k.lo + (k.hi - k.lo) * i / kScanPoints});
        } else {
          // A vector entry: a secant half-way to each end (gap/gap_workflow.cpp explains why both).
          if (k.hi - k.baseline() > 0.05 * (k.hi - k.lo)) probes.push_back({ci, j, k.baseline() + 0.5 * (k.hi - k.baseline())});
          if (k.baseline() - k.lo > 0.05 * (k.hi - k.lo)) probes.push_back({ci, j, k.baseline() - 0.5 * (k.baseline() - k.lo)});
        }
      }
    }
    std::vector<Point> probe_points(probes.size());
    {
      Progress progress("hongsim gap: step " + std::to_string(step + 1) + " scans", static_cast<int>(probes.size()), o.quiet);
      run_parallel(static_cast<int>(probes.size()), o.threads, [&](int i) {
        const Probe& pr = probes[i];
        std::vector<int> u = use;
        std::vector<double> t = theta;
        u.push_back(cands[pr.cand].comps[pr.comp]);
        t.push_back(pr.value);
        probe_points[i] = evaluate(components_overlay(comps, u, t), &train);
        progress.advance();
      });
    }
    // Current model's simulated values (for the secants).
    const Point current = use.empty() ? nominal : evaluate(components_overlay(comps, use, theta), &train);
    if (!current.ok) throw std::runtime_error("gap: the fitted model fails on the metrics: " + current.error);
    const Eigen::VectorXd z_cur = z_of(current.sim, train);
    for (int ci = 0; ci < static_cast<int>(cands.size()); ++ci) {
      Candidate& c = cands[ci];
      const int kc = static_cast<int>(c.comps.size());
      if (kc == 1) {
        const Component& k = comps[c.comps[0]];
        for (std::size_t i = 0; i < probes.size(); ++i) {
          if (probes[i].cand != ci) continue;
          const Point& p = probe_points[i];
          const double chi2 = p.ok ? chi2_of(p.sim, train) : NAN;
          c.scan.push_back({{"value", probes[i].value}, {"chi2", p.ok ? nlohmann::json(chi2) : nlohmann::json()}, {"error", p.error}});
          if (p.ok && !(chi2 >= c.chi2_scan)) {
            c.chi2_scan = chi2;
            c.start = {probes[i].value};
          }
        }
        if (c.start.empty()) c.start = {k.baseline()};
      } else {
        // Secants: z(theta) ~ z_cur - J (theta - baseline); the least-squares step, clipped.
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n_train, kc);
        std::vector<double> best_gain(kc, -1);
        for (std::size_t i = 0; i < probes.size(); ++i) {
          if (probes[i].cand != ci) continue;
          const int j = probes[i].comp;
          const Component& k = comps[c.comps[j]];
          if (!probe_points[i].ok) {
            c.scan.push_back({{"component", k.label()}, {"value", probes[i].value}, {"chi2", nullptr}, {"error", probe_points[i].error}});
            continue;
          }
          const Eigen::VectorXd zp = z_of(probe_points[i].sim, train);
          const double gain = z_cur.squaredNorm() - zp.squaredNorm();
          c.scan.push_back({{"component", k.label()}, {"value", probes[i].value}, {"chi2", zp.squaredNorm()}});
          if (gain > best_gain[j]) {
            best_gain[j] = gain;
            J.col(j) = (z_cur - zp) / (probes[i].value - k.baseline());
          }
        }
        const Eigen::VectorXd d = J.completeOrthogonalDecomposition().solve(z_cur);
        c.start.resize(kc);
        Eigen::VectorXd applied(kc);
        for (int j = 0; j < kc; ++j) {
          const Component& k = comps[c.comps[j]];
          c.start[j] = std::clamp(k.baseline() + d[j], k.lo, k.hi);
          applied[j] = c.start[j] - k.baseline();
        }
        c.chi2_scan = (z_cur - J * applied).squaredNorm();
      }
    }
    // Fit the best few with the simulator in the loop (each fit serial; the fits in parallel).
    std::vector<int> order;
    for (int ci = 0; ci < static_cast<int>(cands.size()); ++ci)
      if (std::isfinite(cands[ci].chi2_scan)) order.push_back(ci);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cands[a].chi2_scan < cands[b].chi2_scan; });
    if (order.size() > kFittedPerStep) order.resize(kFittedPerStep);
    {
      Progress progress("hongsim gap: step " + std::to_string(step + 1) + " fits", static_cast<int>(order.size()), o.quiet);
      run_parallel(static_cast<int>(order.size()), o.threads, [&](int i) {
        Candidate& c = cands[order[i]];
        std::vector<int> u = use;
        u.insert(u.end(), c.comps.begin(), c.comps.end());
        FitProblem fp;
        fp.start = theta;
        fp.start.insert(fp.start.end(), c.start.begin(), c.start.end());
        for (int k : u) {
          fp.lo.push_back(comps[k].lo);
          fp.hi.push_back(comps[k].hi);
          fp.step.push_back(0.01 * (comps[k].hi - comps[k].lo));
        }
        fp.residual = [&, u](const std::vector<double>& t) {
          const Point p = evaluate(components_overlay(comps, u, t), &train);
          if (!p.ok) throw std::runtime_error(p.error);
          return z_of(p.sim, train);
        };
        fp.known_scale = true;
        fp.threads = 1;
        fp.max_iterations = o.max_iterations;
        try {
          c.fit = fit_parameters(fp);
          c.fitted = true;
          c.chi2_fit = 2 * c.fit.cost_final;
        } catch (const std::exception& e) {
          c.fit.message = e.what();
        }
        progress.advance();
      });
    }
    // The step's verdict: the best candidate, if its drop in chi-square is significant.
    int best = -1;
    for (int ci = 0; ci < static_cast<int>(cands.size()); ++ci)
      if (std::isfinite(cands[ci].chi2()) && (best < 0 || cands[ci].chi2() < cands[best].chi2())) best = ci;
    // Akaike weights among "add nothing" and every candidate (its fitted or scanned chi-square).
    double aic_min = chi2_cur;
    for (const Candidate& c : cands)
      if (std::isfinite(c.chi2())) aic_min = std::min(aic_min, c.chi2() + 2.0 * c.comps.size());
    double weight_sum = std::exp(-(chi2_cur - aic_min) / 2);
    for (const Candidate& c : cands)
      if (std::isfinite(c.chi2())) weight_sum += std::exp(-(c.chi2() + 2.0 * c.comps.size() - aic_min) / 2);
    auto weight = [&](const Candidate& c) {
      return std::isfinite(c.chi2()) ? std::exp(-(c.chi2() + 2.0 * c.comps.size() - aic_min) / 2) / weight_sum : 0.0;
    };
    nlohmann::json table = nlohmann::json::array();
    std::vector<int> ranked(cands.size());
    for (std::size_t i = 0; i < cands.size(); ++i) ranked[i] = static_cast<int>(i);
    std::sort(ranked.begin(), ranked.end(), [&](int a, int b) {
      const double ca = cands[a].chi2(), cb = cands[b].chi2();
      return std::isfinite(ca) && (!std::isfinite(cb) || ca < cb);
    });
    for (int ci : ranked) {
      const Candidate& c = cands[ci];
      nlohmann::json j{{"entry", lib.entries[c.entry].name}, {"chi2_scan", c.chi2_scan}, {"scan", c.scan}, {"fitted", c.fitted},
                       {"weight", weight(c)}};
      if (c.comps.size() == 1) j["range"] = {comps[c.comps[0]].lo, comps[c.comps[0]].hi};
      if (c.fitted) {
        j["chi2"] = c.chi2_fit;
        j["drop"] = chi2_cur - c.chi2_fit;
        j["p"] = chi2_p(std::max(0.0, chi2_cur - c.chi2_fit), static_cast<double>(c.comps.size()));
        std::vector<double> values(c.fit.theta.end() - c.comps.size(), c.fit.theta.end());
        std::vector<double> sig(c.fit.sigma.end() - c.comps.size(), c.fit.sigma.end());
        j["values"] = values;
        j["sigma"] = sig;
        j["fit_message"] = c.fit.message;
      } else if (!c.fit.message.empty()) {
        j["fit_error"] = c.fit.message;
      }
      table.push_back(j);
    }
    nlohmann::json step_json{{"chi2_before", chi2_cur}, {"candidates", table}, {"too_many_parameters", too_many_parameters}};
    const bool significant = best >= 0 && cands[best].fitted &&
                             chi2_p(std::max(0.0, chi2_cur - cands[best].chi2_fit), static_cast<double>(cands[best].comps.size())) < alpha;
    step_json["named"] = significant ? nlohmann::json(lib.entries[cands[best].entry].name) : nlohmann::json();
    steps.push_back(step_json);
    if (!significant) break;
    const Candidate& c = cands[best];
    use.insert(use.end(), c.comps.begin(), c.comps.end());
    theta = c.fit.theta;
    last_fit = c.fit;
    named_entries.push_back(c.entry);
    named_confidence.push_back(weight(c));
    chi2_cur = c.chi2_fit;
    const int dof = n_train - static_cast<int>(use.size());
    if (chi2_p(chi2_cur, dof) >= alpha) break;  // the remainder agrees
  }
  const int dof_after = n_train - static_cast<int>(use.size());
  const double p_after = use.empty() ? p_0 : chi2_p(chi2_cur, dof_after);

  // 5. Shrink on the held-out metrics.
  const Point after = use.empty() ? nominal : evaluate(components_overlay(comps, use, theta));
  if (!after.ok) throw std::runtime_error("gap: the fitted model fails on the metrics: " + after.error);
  const double chi2_h0 = n_holdout ? chi2_of(nominal.sim, holdout) : NAN;
  const double chi2_h1 = n_holdout ? chi2_of(after.sim, holdout) : NAN;
  const double excess0 = n_holdout ? std::max(0.0, chi2_h0 - n_holdout) : NAN;
  const double excess1 = n_holdout ? std::max(0.0, chi2_h1 - n_holdout) : NAN;
  const double shrink = n_holdout && excess0 > 0 ? (excess0 - excess1) / excess0 : 0.0;
  const bool holdout_agrees = n_holdout ? chi2_p(chi2_h1, n_holdout) >= alpha : false;

  GapResult result;
  result.verdict = !gap_found ? "none" : (!use.empty() && p_after >= alpha ? "named" : "unexplained");
  result.shrink = shrink;
  // The named entries with their fitted values (the joint fit's last, for every named entry).
  EffectOverlay fitted_overlay;
  {
    for (std::size_t n = 0; n < named_entries.size(); ++n) {
      NamedEffect ne;
      ne.name = lib.entries[named_entries[n]].name;
      ne.confidence = named_confidence[n];
      for (std::size_t k = 0; k < use.size(); ++k)
        if (comps[use[k]].entry == named_entries[n]) {
          ne.keys.push_back(comps[use[k]].label());
          ne.values.push_back(theta[k]);
          ne.sigma.push_back(k < last_fit.sigma.size() ? last_fit.sigma[k] : NAN);
        }
      result.named.push_back(ne);
    }
    if (!use.empty()) fitted_overlay = components_overlay(comps, use, theta);
  }

  // Outputs: gap.json, metrics.csv, overlay.yaml, report.md, metrics.png, scan.png.
  nlohmann::json metrics_json = nlohmann::json::array();
  const double bonferroni = alpha / M;
  // An absolute angle is shown on the measured value's side of the wrap (192.6, not -167.4 deg).
  auto shown = [&](int i, double sim) { return metrics[i].value - mm.residual(i, sim); };
  for (int i = 0; i < M; ++i) {
    const MeasuredMetric& m = metrics[i];
    const double z0 = mm.residual(i, nominal.sim[i]) / m.sigma, z1 = mm.residual(i, after.sim[i]) / m.sigma;
    metrics_json.push_back({{"id", m.id}, {"holdout", m.holdout}, {"unit", m.unit}, {"value", m.value}, {"sigma", m.sigma},
                            {"source", m.source}, {"computed_as", m.query.label()},
                            {"before", {{"simulated", shown(i, nominal.sim[i])}, {"z", z0}, {"disagrees", two_sided_p(z0) < bonferroni}}},
                            {"after", {{"simulated", shown(i, after.sim[i])}, {"z", z1}, {"disagrees", two_sided_p(z1) < bonferroni}}}});
  }
  nlohmann::json named_json = nlohmann::json::array();
  for (const NamedEffect& ne : result.named) {
    nlohmann::json comps_json = nlohmann::json::array();
    for (std::size_t k = 0; k < ne.keys.size(); ++k) {
      const auto it = std::find_if(comps.begin(), comps.end(), [&](const Component& c) { return c.label() == ne.keys[k]; });
      const bool at_bound = it != comps.end() && std::min(ne.values[k] - it->lo, it->hi - ne.values[k]) < 0.01 * (it->hi - it->lo);
      comps_json.push_back({{"key", ne.keys[k]}, {"value", ne.values[k]}, {"sigma", ne.sigma[k]}, {"at_range_bound", at_bound},
                            {"range", {it->lo, it->hi}}});
    }
    named_json.push_back({{"name", ne.name}, {"confidence", ne.confidence}, {"parameters", comps_json}});
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.json = {{"input", "metrics"},
                 {"metrics_file", o.metrics.string()},
                 {"name", mm.metrics().name},
                 {"verdict", result.verdict},
                 {"alpha", alpha},
                 {"compare", {{"chi2", chi2_0}, {"dof", n_train}, {"p", p_0}}},
                 {"metrics", metrics_json},
                 {"steps", steps},
                 {"named", named_json},
                 {"remainder", {{"chi2", chi2_cur}, {"dof", dof_after}, {"p", p_after}}},
                 {"holdout", {{"metrics", n_holdout}, {"chi2_before", chi2_h0}, {"chi2_after", chi2_h1}, {"excess_before", excess0},
                              {"excess_after", excess1}, {"shrink", shrink}, {"agrees_after", holdout_agrees}}},
                 {"not_applicable", not_applicable},
                 {"evaluations", evaluate.count()},
                 {"wall_s", result.wall_s}};
  io::write_json(o.out_dir / "gap.json", result.json);
  if (!use.empty()) {
    std::string comment = "hongsim gap --metrics " + o.metrics.filename().string() + ": verdict " + result.verdict;
    for (const NamedEffect& ne : result.named)
      for (std::size_t k = 0; k < ne.keys.size(); ++k) comment += "\n" + ne.keys[k] + " = " + fmt(ne.values[k]) + " +- " + fmt(ne.sigma[k], 2);
    write_overlay_file(o.out_dir / "overlay.yaml", fitted_overlay, comment);
  }

  write_metrics_report(o.out_dir, result.json, o.plots);
  std::error_code ec;
  std::filesystem::remove_all(o.out_dir / "runs", ec);
  return result;
}

}  // namespace hongsim::gap
