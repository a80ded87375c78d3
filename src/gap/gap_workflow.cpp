#include "gap/gap_workflow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

#include "gap/channels.h"
#include "gap/components.h"
#include "gap/effect_library.h"
#include "gap/fit.h"
#include "gap/flight_experiment.h"
#include "gap/gap_report.h"
#include "gap/localise.h"
#include "gap/metrics_gap.h"
#include "gap/replay.h"
#include "gap/scan_plan.h"
#include "gap/scan_vertex.h"
#include "gap/stand_experiment.h"
#include "gap/statistics.h"
#include "io/json_file.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/progress.h"
#include "sim/scenario.h"
#include "stand/parallel_jobs.h"

namespace hongsim::gap {
namespace {

constexpr int kNullRecords = 3;      // records the nominal model makes for the noise floor
constexpr double kBlock_s = 1.0;     // bootstrap block and localisation window length
constexpr int kMaxRefusals = 3;      // entries the fit may refuse before naming stops
constexpr int kStepIterations = 4;   // Ceres iterations of a stepwise step's fit
constexpr int kCoarseIterations = 12; // ... of a fit on the coarse channels alone (replays are cheap there)
constexpr int kMaxRivals = 2;        // further candidates a step may fit besides the linear best
constexpr double kRivalShare = 0.8;  // ... if each explains this share of the best's, linearly

struct ChannelStats {
  double scale = 0;       // normalisation: the rms of a model-vs-model difference
  double n_eff = 1;       // effective samples of the null difference (train rows)
  double weight = 1;      // sqrt(n_eff / rows): each channel counts its effective samples
  bool active = false;
};

double mean_square(const Eigen::Ref<const Eigen::VectorXd>& v) { return v.size() ? v.squaredNorm() / v.size() : 0; }

// Rows of `m` where mask is true.
Eigen::MatrixXd rows_where(const Eigen::MatrixXd& m, const std::vector<bool>& mask) {
  const long n = std::count(mask.begin(), mask.end(), true);
  Eigen::MatrixXd out(n, m.cols());
  long k = 0;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    if (mask[r]) out.row(k++) = m.row(r);
  return out;
}

// Stacks the active channels' columns of a (rows x channels) matrix, each divided by its scale
// and weighted (gap/selection.h).
Eigen::VectorXd stack(const Eigen::MatrixXd& m, const std::vector<ChannelStats>& st) {
  std::vector<double> v;
  for (std::size_t c = 0; c < st.size(); ++c)
    if (st[c].active)
      for (Eigen::Index r = 0; r < m.rows(); ++r) v.push_back(m(r, c) * st[c].weight / st[c].scale);
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Per channel mean square of the normalised residual; E = the excess over the floor (1), averaged
// over channels with their effective samples as weights: the single number the shrink is in.
struct Gap {
  std::map<std::string, double> ms;     // normalised mean square per channel
  std::map<std::string, double> rms;    // physical units
  double excess = 0;
};
Gap gap_of(const Eigen::MatrixXd& resid, const std::vector<ChannelStats>& st, const std::vector<ChannelInfo>& ch) {
  Gap g;
  double weights = 0;
  for (std::size_t c = 0; c < st.size(); ++c) {
    if (!st[c].active) continue;
    const double ms = mean_square(resid.col(c)) / (st[c].scale * st[c].scale);
    g.ms[ch[c].name] = ms;
    g.rms[ch[c].name] = std::sqrt(mean_square(resid.col(c)));
    g.excess += st[c].n_eff * std::max(0.0, ms - 1);
    weights += st[c].n_eff;
  }
  if (weights > 0) g.excess /= weights;
  return g;
}

std::unique_ptr<Experiment> make_experiment(const GapOptions& o, const EffectOverlay& model_overlay) {
  if (o.scenario.empty() == o.stand_protocol.empty())
    throw std::runtime_error("gap: give the experiment as either a scenario or a stand protocol");
  if (!o.stand_protocol.empty()) {
    StandProtocol p = load_stand_protocol(o.stand_protocol, o.sets);
    p.effects = merge_overlays(p.effects, model_overlay);
    return std::make_unique<StandExperiment>(std::move(p));
  }
  Scenario s = load_scenario(o.scenario, o.sets);
  s.effects = merge_overlays(s.effects, model_overlay);
  return std::make_unique<FlightExperiment>(std::move(s), flight_comparison(o.compare), o.model_noise);
}

}  // namespace

EffectLibrary gap_library(const GapOptions& o) {
  EffectLibrary lib = load_library(o.library.empty() ? bundled_library_path() : o.library);
  if (!o.entries.empty()) {
    std::vector<LibraryEntry> kept;
    for (const auto& name : o.entries) kept.push_back(lib.entry(name));
    lib.entries = kept;
  }
  return lib;
}

EffectOverlay nominal_overlay(const GapOptions& o) {
  EffectOverlay overlay;
  for (const auto& f : o.model_overlays) overlay = merge_overlays(overlay, read_overlay_file(f));
  return overlay;
}

GapResult run_gap(const GapOptions& o) {
  if (!o.metrics.empty()) return run_metrics_gap(o);
  const auto wall_start = std::chrono::steady_clock::now();
  // Wall time per phase, for gap.json: where the budget goes.
  nlohmann::json phases = nlohmann::json::object();
  auto phase_start = wall_start;
  auto end_phase = [&](const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    phases[name] = phases.value(name, 0.0) + std::chrono::duration<double>(now - phase_start).count();
    phase_start = now;
  };
  if (o.out_dir.empty()) throw std::runtime_error("gap: no output directory");
  EffectLibrary lib = gap_library(o);
  const EffectOverlay model_overlay = nominal_overlay(o);
  const std::unique_ptr<Experiment> experiment = make_experiment(o, model_overlay);
  const Experiment& ex = *experiment;
  const auto& ch = ex.channels();
  const int C = static_cast<int>(ch.size());

  const io::FlightLog measured = ex.read_record(o.measured);
  const bool have_holdout = !o.holdout.empty();
  io::FlightLog holdout;
  if (have_holdout) holdout = ex.read_record(o.holdout);
  std::filesystem::create_directories(o.out_dir);
  const std::filesystem::path work = o.out_dir / "replays";

  // The nominal model (the experiment's model with the --model overlays): where the library's
  // baselines and the held parameters' values come from.
  ModelPtr nominal_model = ex.nominal_model();
  std::vector<std::string> not_applicable;
  const std::vector<Component> comps = library_components(lib, {nominal_model.get()}, ex.kind() == "stand", &not_applicable);
  if (comps.empty()) throw std::runtime_error("gap: no library entry acts on this " + ex.kind() + " experiment");
  const int P = static_cast<int>(comps.size());
  // Probes of each component: a vector component (an offset, a wind, a bias) gets a secant point
  // half-way to each end of its range, and the one that explains more is used; a scalar entry can
  // act through a saturation or a threshold (a ground-effect loss, a lag, a deadband), so its
  // range is scanned and the secant goes through the point that explains the residual best. The
  // scan is flown in passes (gap/scan_plan.h): the ends first, the rest where they move the model.
  struct Probe { int k; double value; };
  std::vector<Probe> probes;
  std::vector<bool> scanned(P, false);
  std::vector<std::vector<double>> nearest_scan(P), coarse_scan(P), fine_scan(P);  // passes not flown yet
  for (int k = 0; k < P; ++k) {
    const Component& c = comps[k];
    scanned[k] = lib.entries[c.entry].fitted_size() == 1;
    if (scanned[k]) {
      ScanPlan plan = scan_plan(c.lo, c.hi, c.baseline(), kScanIntervals);
      for (double v : plan.ends) probes.push_back({k, v});
      nearest_scan[k] = std::move(plan.nearest);
      coarse_scan[k] = std::move(plan.coarse);
      fine_scan[k] = std::move(plan.fine);
    } else {
      // Both sides: a response can be even in the component (a vibration level grows with the
      // centre of mass's distance from the IMU either way), and a one-sided secant then points
      // the wrong way for half the truths (a hidden offset of -0.019 m was not found at all).
      const double up = c.hi - c.baseline(), down = c.baseline() - c.lo;
      if (up > 0.05 * (c.hi - c.lo)) probes.push_back({k, c.baseline() + 0.5 * up});
      if (down > 0.05 * (c.hi - c.lo)) probes.push_back({k, c.baseline() - 0.5 * down});
    }
  }

  const std::vector<double> grid = ex.grid(measured, o.grid_rate_hz);
  const Eigen::MatrixXd y_meas = ex.data_channels(measured, grid);
  std::vector<bool> train(grid.size(), true);
  if (!have_holdout) {
    const double cut = grid.front() + (1 - o.holdout_fraction) * (grid.back() - grid.front());
    for (std::size_t r = 0; r < grid.size(); ++r) train[r] = grid[r] < cut;
  }
  std::vector<bool> test(grid.size());
  for (std::size_t r = 0; r < grid.size(); ++r) test[r] = !train[r];

  // 1. Compare. Runs, all in parallel: the nominal model (0), the noise floor's records made by
  // the nominal model with other seeds (1..kNullRecords), and the sensitivity probes.
  const int first_probe = 1 + kNullRecords;
  int n_runs = first_probe + static_cast<int>(probes.size());  // grows by the fine scans
  std::vector<Eigen::MatrixXd> y(n_runs);        // model channels on the measured grid
  std::vector<io::FlightLog> null_records(kNullRecords);
  std::vector<std::string> run_error(n_runs);
  Experiment::ModelRun nominal_run;
  auto fly = [&](int i) {
    const auto dir = work / std::to_string(i);
    try {
      if (i == 0) {
        y[0] = ex.run_and_read({}, o.model_seed, dir, measured, grid, o.threads, nominal_run);
      } else if (i < first_probe) {
        null_records[i - 1] = ex.simulate({}, o.model_seed + i, dir);
      } else {
        const Probe& pr = probes[i - first_probe];
        Experiment::ModelRun run;
        y[i] = ex.run_and_read(components_overlay(comps, {pr.k}, {pr.value}), o.model_seed, dir, measured, grid, o.threads, run);
      }
    } catch (const std::exception& e) {
      if (i < first_probe) throw;
      run_error[i] = e.what();
    }
  };
  {
    Progress progress("hongsim gap: " + ex.kind() + " replays (nominal, floor, sensitivities)", n_runs, o.quiet);
    run_parallel(n_runs, o.threads, [&](int i) {
      fly(i);
      progress.advance();
    });
  }
  // Runs the probes added since `first_new` (a later pass of the scans).
  auto fly_new_probes = [&](std::size_t first_new, const std::string& what) {
    const int n_new = static_cast<int>(probes.size() - first_new);
    n_runs += n_new;
    y.resize(n_runs);
    run_error.resize(n_runs);
    Progress progress("hongsim gap: " + ex.kind() + " replays (" + what + ")", n_new, o.quiet || n_new == 0);
    run_parallel(n_new, o.threads, [&](int j) {
      fly(first_probe + static_cast<int>(first_new) + j);
      progress.advance();
    });
  };
  end_phase("nominal_floor_scan_ends");

  // Noise floor per channel: the nominal model against records it made itself.
  std::vector<ChannelStats> st(C);
  std::vector<Eigen::MatrixXd> null_diffs(kNullRecords);
  run_parallel(kNullRecords, o.threads, [&](int k) {
    const io::FlightLog& rec = null_records[k];
    null_diffs[k] = rows_where(experiment_residual(ch, ex.data_channels(rec, grid), ex.model_channels(nominal_run, rec, grid)), train);
  });
  for (int c = 0; c < C; ++c) {
    double ms = 0, ne = 0;
    for (const auto& d : null_diffs) { ms += mean_square(d.col(c)); ne += effective_samples(d.col(c)); }
    ms /= null_diffs.size();
    ne /= null_diffs.size();
    // The record's own level, over the rows it has (equation error leaves contact windows and
    // the log's ends NaN; a NaN level silently switched those channels off until session 9).
    const double level = std::sqrt(mean_square(y_meas.col(c).unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; })));
    st[c].scale = std::sqrt(ms);
    st[c].n_eff = ne;
    // A channel the model reproduces exactly (a signal without noise) or that is identically
    // zero (A1 under CEA) cannot be judged against a floor.
    st[c].active = st[c].scale > 1e-9 * std::max(level, 1e-300) && st[c].scale > 0;
  }
  std::vector<int> active;
  for (int c = 0; c < C; ++c)
    if (st[c].active) active.push_back(c);
  if (active.empty()) throw std::runtime_error("gap: no channel has a measurable noise floor");

  // Normalised null differences: effective channel count and samples of the whole stack.
  Eigen::MatrixXd null_norm(null_diffs[0].rows(), active.size());
  for (std::size_t j = 0; j < active.size(); ++j) null_norm.col(j) = null_diffs[0].col(active[j]) / st[active[j]].scale;
  const double m_eff = effective_channels(null_norm);
  const double train_rows = static_cast<double>(null_diffs[0].rows());
  double floor_ss = 0;
  for (int c : active) {
    st[c].weight = std::sqrt(st[c].n_eff / train_rows);
    floor_ss += st[c].n_eff;
  }
  const double kappa = active.size() / m_eff;
  const double n_eff_stack = floor_ss / kappa;

  const Eigen::MatrixXd resid0 = experiment_residual(ch, y_meas, y[0]);
  const Eigen::MatrixXd resid0_train = rows_where(resid0, train);
  const Eigen::VectorXd r0 = stack(resid0_train, st);
  const double n_rows = static_cast<double>(r0.size());
  const double ms0 = r0.squaredNorm() / floor_ss;  // 1 where the model is right
  // The floor's own degrees of freedom: every null pair counts.
  const double n_eff_floor = n_eff_stack * null_diffs.size();
  const double p_overall0 = f_test_p(ms0, n_eff_stack, n_eff_floor);

  auto probe_delta = [&](std::size_t i) {  // how the probe moves the model, stacked like r0
    return Eigen::VectorXd(stack(rows_where(experiment_residual(ch, y[first_probe + i], y[0]), train), st));
  };
  auto probe_change_of = [&](std::size_t i) { return probe_delta(i).squaredNorm(); };
  auto probe_cost_of = [&](std::size_t i) { return (r0 - probe_delta(i)).squaredNorm() / floor_ss; };
  // The scans of the entries whose range ends move the model by more than one effective
  // sample's noise (kappa in the stack's units): below that, no setting of the entry can be told
  // from noise on this record. First the points nearest the baseline, then every second point on
  // the sides where a point flown so far improves on the nominal model; the others wait for the
  // fine pass, so an entry that gets one is scanned at all its points as before.
  nlohmann::json scan_end_change = nlohmann::json::object();
  {
    std::vector<double> change(P, 0.0);
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (scanned[probes[i].k] && run_error[first_probe + i].empty())
        change[probes[i].k] = std::max(change[probes[i].k], probe_change_of(i));
    const std::size_t first_nearest = probes.size();
    for (int k = 0; k < P; ++k) {
      if (!scanned[k]) continue;
      scan_end_change[comps[k].label()] = change[k] / kappa;
      if (change[k] > kappa) {
        for (double v : nearest_scan[k]) probes.push_back({k, v});
      } else {
        coarse_scan[k].clear();  // not scanned further
        fine_scan[k].clear();
      }
    }
    fly_new_probes(first_nearest, "scans next to the nominal model");
    auto side_improves = [&](int k, double v) {
      const bool above = v > comps[k].baseline();
      for (std::size_t i = 0; i < probes.size(); ++i)
        if (probes[i].k == k && run_error[first_probe + i].empty() && (probes[i].value > comps[k].baseline()) == above &&
            probe_cost_of(i) < ms0)
          return true;
      return false;
    };
    const std::size_t first_coarse = probes.size();
    for (int k = 0; k < P; ++k) {
      for (double v : coarse_scan[k]) {
        if (side_improves(k, v)) probes.push_back({k, v});
        else fine_scan[k].push_back(v);
      }
      coarse_scan[k].clear();
    }
    fly_new_probes(first_coarse, "coarse scans");
  }
  end_phase("coarse_scans");
  // The fine scans of the kFineScans scanned entries whose scan explains the residual best
  // (below the nominal model's cost): where a fit may start from a scan's vertex.
  {
    std::vector<std::pair<double, int>> best_coarse;  // (cost, component)
    for (int k = 0; k < P; ++k) {
      if (fine_scan[k].empty()) continue;
      double best = ms0;
      for (std::size_t i = 0; i < probes.size(); ++i)
        if (probes[i].k == k && run_error[first_probe + i].empty()) best = std::min(best, probe_cost_of(i));
      if (best < ms0) best_coarse.push_back({best, k});
    }
    std::sort(best_coarse.begin(), best_coarse.end());
    const std::size_t first_fine = probes.size();
    for (std::size_t n = 0; n < best_coarse.size() && n < kFineScans; ++n)
      for (double v : fine_scan[best_coarse[n].second]) probes.push_back({best_coarse[n].second, v});
    fly_new_probes(first_fine, "fine scans");
  }
  end_phase("fine_scans");

  // Per-channel significance (Bonferroni over the active channels) and whiteness.
  const double alpha = o.selection.alpha;
  nlohmann::json channels_json = nlohmann::json::array();
  std::vector<int> significant;
  for (int c : active) {
    const Eigen::VectorXd rc = resid0_train.col(c) / st[c].scale;
    const double ms = mean_square(rc);
    const double p = f_test_p(ms, st[c].n_eff, st[c].n_eff * null_diffs.size());
    const WhitenessTest lb = ljung_box(rc, 20);
    const bool sig = p < alpha / active.size();
    if (sig) significant.push_back(c);
    channels_json.push_back({{"name", ch[c].name}, {"unit", ch[c].unit}, {"floor_rms", st[c].scale},
                             {"rms", std::sqrt(mean_square(resid0_train.col(c)))}, {"ms_over_floor", ms},
                             {"n_eff", st[c].n_eff}, {"p", p}, {"significant", sig},
                             {"ljung_box", {{"q", lb.q}, {"p", lb.p}, {"lags", lb.lags}}}});
  }
  std::sort(significant.begin(), significant.end(), [&](int a, int b) {
    return mean_square(resid0_train.col(a)) / (st[a].scale * st[a].scale) >
           mean_square(resid0_train.col(b)) / (st[b].scale * st[b].scale);
  });

  // 2. Localise the significant channels.
  std::vector<double> grid_train;
  for (std::size_t r = 0; r < grid.size(); ++r)
    if (train[r]) grid_train.push_back(grid[r]);
  const std::vector<Regressor> regressors = ex.regressors(measured, grid_train);
  nlohmann::json localisation = nlohmann::json::array();
  std::vector<LocalisedChannel> localised;
  for (int c : significant) {
    const Eigen::VectorXd rc = resid0_train.col(c) / st[c].scale;
    localised.push_back(localise(ch[c].name, rc, grid_train, regressors, st[c].n_eff / rc.size(), kBlock_s, alpha));
    localisation.push_back(localised.back().json());
  }

  // 3. Name: sensitivities and stepwise selection.
  SelectionProblem sp;
  sp.r = r0;
  sp.S = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n_rows), P);
  nlohmann::json failed_runs = nlohmann::json::array();
  nlohmann::json scans = nlohmann::json::object();
  std::vector<bool> has_sensitivity(P, false);
  // Per component the probe whose secant is used: the best one of a scan if any improves on the
  // nominal model's `nominal_cost`, else the one nearest the baseline (the local slope).
  auto choose_probes = [&](const std::vector<double>& cost, double nominal_cost) {
    std::vector<int> chosen_by_cost(P, -1);
    for (std::size_t i = 0; i < probes.size(); ++i) {
      if (!run_error[first_probe + i].empty()) continue;
      const int k = probes[i].k, j = chosen_by_cost[k];
      auto key = [&](std::size_t q) {  // improving probes first, by cost; then by nearness
        const bool improves = cost[q] < nominal_cost;
        return std::make_pair(improves ? 0 : 1, improves ? cost[q] : std::fabs(probes[q].value - comps[k].baseline()));
      };
      if (j < 0 || key(i) < key(j)) chosen_by_cost[k] = static_cast<int>(i);
    }
    return chosen_by_cost;
  };
  std::vector<double> probe_cost(probes.size(), 0.0);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const Probe& pr = probes[i];
    const Component& c = comps[pr.k];
    if (!run_error[first_probe + i].empty()) {
      failed_runs.push_back({{"parameter", c.label()}, {"value", pr.value}, {"error", run_error[first_probe + i]}});
      continue;
    }
    probe_cost[i] = probe_cost_of(i);
    scans[c.label()].push_back({{"value", pr.value}, {"ms_over_floor", probe_cost[i]}});
  }
  const std::vector<int> chosen_probe = choose_probes(probe_cost, ms0);
  for (int k = 0; k < P; ++k) {
    const int i = chosen_probe[k];
    if (i < 0) continue;
    has_sensitivity[k] = true;
    // The model's sensitivity d y / d theta: r = y_meas - y(theta) ~ r0 - S dtheta, so the
    // least-squares fit of r0 by S gives the parameter change dtheta itself.
    sp.S.col(k) = probe_delta(static_cast<std::size_t>(i)) / (probes[i].value - comps[k].baseline());
  }
  sp.groups.assign(lib.entries.size(), {});
  for (int k = 0; k < P; ++k)
    if (has_sensitivity[k]) sp.groups[comps[k].entry].push_back(k);
  // Blocks: kBlock_s of time, all channels of those rows together.
  {
    const long rows_t = static_cast<long>(resid0_train.rows());
    sp.block.resize(static_cast<std::size_t>(n_rows));
    std::size_t i = 0;
    for (int c : active) {
      (void)c;
      for (long r = 0; r < rows_t; ++r) sp.block[i++] = static_cast<int>((grid_train[r] - grid_train.front()) / kBlock_s);
    }
  }
  sp.floor_ss = floor_ss;
  sp.kappa = kappa;
  sp.reference_excess = std::max(0.0, r0.squaredNorm() - floor_ss);
  const Screening screening = screen_entries(sp);

  // Uncertainty. Ceres's covariance assumes the residual's correlation is what the weights say;
  // the model's own noise realisation (one seed, like the measured flight's unknown one) acts
  // through events (a lift-off a few ms earlier) that the weights do not see. So each floor record
  // is fitted as if it were the measured flight (linearly, with the sensitivities): its
  // estimate is pure noise, and the spread of those estimates is an empirical 1-sigma of the
  // components `use_k` fitted together.
  auto records_sigma = [&](const std::vector<int>& use_k) {
    std::vector<double> sigma(use_k.size(), 0.0);
    if (use_k.empty()) return sigma;
    Eigen::MatrixXd S_use(sp.S.rows(), use_k.size());
    for (std::size_t j = 0; j < use_k.size(); ++j) S_use.col(j) = sp.S.col(use_k[j]);
    const auto qr = S_use.colPivHouseholderQr();
    for (const auto& d : null_diffs) {
      const Eigen::VectorXd dtheta = qr.solve(stack(d, st));
      for (std::size_t j = 0; j < use_k.size(); ++j) sigma[j] += dtheta[j] * dtheta[j] / null_diffs.size();
    }
    for (double& v : sigma) v = std::sqrt(v);
    return sigma;
  };

  // 3-4. Name and add, alternating: a linear step names the entry that best explains the
  // residual left so far, then the named entries are fitted together with the simulator in
  // the loop, and the next step is taken on what that fit leaves.
  std::atomic<int> fit_calls{0};
  int fit_replays = 0;
  // The lowest-cost replay of the current fit, kept so the fitted model's run is not flown again.
  struct BestRun {
    std::mutex mutex;
    double cost = 1e300;
    std::vector<double> theta;
    Eigen::VectorXd r;
    Experiment::ModelRun run;
  } best_run;
  // The coarse channels alone (ChannelInfo::coarse): where a fit may start.
  std::vector<ChannelStats> st_coarse = st;
  double floor_ss_coarse = 0;
  for (std::size_t c = 0; c < st.size(); ++c) {
    st_coarse[c].active = st[c].active && ch[c].coarse;
    if (st_coarse[c].active) floor_ss_coarse += st[c].n_eff;
  }
  // The coarse channels' own linear picture. Far from the truth the other channels' cost can be
  // rugged: a stand with a Kv 1.3 % off (474 hidden, scan points 456 and 480) leaves the lead-lag
  // transients as far off as 6 % does (1.6e5 x the floor either way), so no scan point's secant
  // explains anything on all channels, and a battery's resistance was named instead. On the
  // revolution means the scan point nearest the truth shows. Each step also fits the entry this
  // picture ranks first, if the full one has not put it among the candidates.
  SelectionProblem sp_coarse;
  std::vector<bool> coarse_row;  // per stacked row: of a coarse channel
  for (int c : active) coarse_row.insert(coarse_row.end(), static_cast<std::size_t>(resid0_train.rows()), st_coarse[c].active);
  auto coarse_rows = [&](const Eigen::VectorXd& v) {
    std::vector<double> out;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (coarse_row[static_cast<std::size_t>(i)]) out.push_back(v[i]);
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())));
  };
  if (floor_ss_coarse > 0) {
    const Eigen::VectorXd r0_coarse = coarse_rows(r0);
    std::vector<double> coarse_cost(probes.size(), 0.0);
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (run_error[first_probe + i].empty()) coarse_cost[i] = (r0_coarse - coarse_rows(probe_delta(i))).squaredNorm();
    const std::vector<int> coarse_probe = choose_probes(coarse_cost, r0_coarse.squaredNorm());
    sp_coarse.S = Eigen::MatrixXd::Zero(r0_coarse.size(), P);
    for (int k = 0; k < P; ++k)
      if (const int i = coarse_probe[k]; i >= 0)
        sp_coarse.S.col(k) = coarse_rows(probe_delta(static_cast<std::size_t>(i))) / (probes[i].value - comps[k].baseline());
    for (std::size_t i = 0; i < sp.block.size(); ++i)
      if (coarse_row[i]) sp_coarse.block.push_back(sp.block[i]);
    sp_coarse.floor_ss = floor_ss_coarse;
    sp_coarse.kappa = kappa;
  }
  auto replay_at = [&](const std::vector<int>& use_k, const std::vector<double>& theta, Experiment::ModelRun& run,
                       const std::vector<ChannelStats>& stats) {
    const int id = fit_calls++;
    const Eigen::MatrixXd y_run = ex.run_and_read(components_overlay(comps, use_k, theta), o.model_seed,
                                                  work / ("fit" + std::to_string(id)), measured, grid, o.threads, run);
    return Eigen::VectorXd(stack(rows_where(experiment_residual(ch, y_meas, y_run), train), stats));
  };
  auto evaluate = [&](const std::vector<int>& use_k, const std::vector<double>& theta, const std::vector<ChannelStats>& stats) {
    Experiment::ModelRun run;
    Eigen::VectorXd r = replay_at(use_k, theta, run, stats);
    std::lock_guard<std::mutex> lock(best_run.mutex);
    if (r.squaredNorm() < best_run.cost) {
      best_run.cost = r.squaredNorm();
      best_run.theta = theta;
      best_run.r = r;
      best_run.run = std::move(run);
    }
    return r;
  };
  // Fits the components `free` (indices into `use_k`) from `start`, the others held at `theta`;
  // returns the fit over all of use_k (sigma 0 for held ones), its residual and its run.
  struct Fitted {
    FitResult fit;
    Eigen::VectorXd r;
    Experiment::ModelRun run;
  };
  // `stats` picks the channels fitted (st: all of them; st_coarse).
  auto fit_some = [&](const std::vector<int>& use_k, std::vector<double> theta, const std::vector<int>& free,
                      const std::vector<double>& start, int max_iterations, const std::vector<ChannelStats>& stats) {
    FitProblem fp;
    const std::vector<double> sigma_known = records_sigma(use_k);
    for (std::size_t j = 0; j < free.size(); ++j) {
      const Component& c = comps[use_k[free[j]]];
      fp.sigma_floor.push_back(sigma_known[free[j]]);
      fp.start.push_back(std::clamp(start[j], c.lo, c.hi));
      fp.lo.push_back(c.lo);
      fp.hi.push_back(c.hi);
      fp.step.push_back(0.02 * (c.hi - c.lo));
    }
    auto full = [theta, free](const std::vector<double>& x) {
      std::vector<double> t = theta;
      for (std::size_t j = 0; j < free.size(); ++j) t[free[j]] = x[j];
      return t;
    };
    fp.residual = [&, use_k, full](const std::vector<double>& x) { return evaluate(use_k, full(x), stats); };
    fp.kappa = kappa;
    fp.floor_ss = floor_ss;
    fp.threads = o.threads;
    fp.max_iterations = max_iterations;
    {
      std::lock_guard<std::mutex> lock(best_run.mutex);
      best_run.cost = 1e300;
    }
    Fitted out;
    const FitResult f = fit_parameters(fp);
    fit_replays += f.evaluations;
    out.fit = f;
    out.fit.theta = full(f.theta);
    out.fit.sigma.assign(use_k.size(), 0.0);
    for (std::size_t j = 0; j < free.size(); ++j) out.fit.sigma[free[j]] = f.sigma[j];
    if (best_run.theta == out.fit.theta) {
      out.r = best_run.r;
      out.run = std::move(best_run.run);
    } else {  // the solver ended elsewhere than its best replay (a bound, a failed step)
      out.r = replay_at(use_k, out.fit.theta, out.run, stats);
      ++fit_replays;
    }
    return out;
  };
  // A start for the fit of `free` from `start`: first on the coarse channels alone, where the
  // experiment has them. On the stand the in-plane channels carry the lead-lag transients, and
  // their residual is a narrow valley around the truth on a plateau (a pack resistance 12 % off:
  // the moment's residual 0.034 N m, 4 % off: 0.005, 15 % off: 0.04), on which a fit from a scan
  // point does not move; the revolution means of thrust, speed and the electrics are smooth. The
  // coarse fit's end is taken if it removed half of those channels' excess.
  auto coarse_start = [&](const std::vector<int>& use_k, const std::vector<double>& theta, const std::vector<int>& free,
                          std::vector<double> start) {
    if (floor_ss_coarse <= 0) return start;
    const Fitted coarse = fit_some(use_k, theta, free, start, kCoarseIterations, st_coarse);
    const double excess = 2 * coarse.fit.cost_start - floor_ss_coarse;
    if (excess > floor_ss_coarse && 2 * (coarse.fit.cost_start - coarse.fit.cost_final) > 0.5 * excess)
      for (std::size_t j = 0; j < free.size(); ++j) start[j] = coarse.fit.theta[free[j]];
    return start;
  };
  GapResult result;
  std::vector<SelectionStep> steps_taken;
  std::vector<int> chosen, use;  // entries named, their components
  std::vector<double> theta_fit;
  FitResult fit;
  Experiment::ModelRun fitted_run = nominal_run;
  Eigen::VectorXd r_now = r0;
  std::vector<std::string> rejected;  // named by the linear step, refused by the simulator
  nlohmann::json step_trials = nlohmann::json::array();  // every step fit, for gap.json
  const std::vector<std::vector<int>> all_groups = sp.groups;
  // The fitted model's own floor, per channel as a ratio to the nominal one (at least 1): a
  // named effect that pushes the closed loop towards an authority limit (a centre of mass 1.8 cm
  // off takes half the cyclic in hover) makes the same noise move the flight more, and against
  // the nominal floor a right fit of com_offset still left 1.8x. Costs kNullRecords replays.
  auto fitted_floor_ratio = [&](const std::vector<int>& use_k, const std::vector<double>& theta,
                                const Experiment::ModelRun& run, const std::string& tag) {
    std::vector<double> ratio(C, 1.0);
    if (use_k.empty()) return ratio;
    const EffectOverlay extra = components_overlay(comps, use_k, theta);
    std::vector<Eigen::MatrixXd> diffs(kNullRecords);
    run_parallel(kNullRecords, o.threads, [&](int k) {
      const io::FlightLog rec = ex.simulate(extra, o.model_seed + 1 + k, work / (tag + std::to_string(k)));
      diffs[k] = rows_where(experiment_residual(ch, ex.data_channels(rec, grid), ex.model_channels(run, rec, grid)), train);
    });
    fit_replays += kNullRecords;
    for (int c : active) {
      double ms = 0;
      for (const auto& d : diffs) ms += mean_square(d.col(c));
      ratio[c] = std::max(1.0, ms / diffs.size() / (st[c].scale * st[c].scale));
    }
    return ratio;
  };
  // Sum of squares of a stacked residual with each channel's floor scaled by `ratio`.
  auto ss_against = [&](const Eigen::VectorXd& r, const std::vector<double>& ratio) {
    const long rows_t = static_cast<long>(resid0_train.rows());
    double ss = 0;
    long i = 0;
    for (int c : active) {
      ss += r.segment(i, rows_t).squaredNorm() / ratio[c];
      i += rows_t;
    }
    return ss;
  };
  // Every step needs something to explain: the omnibus test on the first residual and then on
  // what the fits so far leave (else picking the best of a scan's probes fits noise, and a
  // pair's remainder at the floor names a third entry). It is judged against the floor of the
  // model fitted so far, as the verdict is: against the nominal floor, what a right payload fit
  // left (0.12 kg, identification hover) stayed significant, and a false hinge friction
  // (p = 2e-9) and canard incidence were named after it. Each step's shares are of the nominal
  // floor's excess left when it is taken: a second effect a hundred times smaller than the
  // first (a gyro bias beside a payload: 0.5 % of the first excess, still 1.26x the floor at
  // p = 4e-10) is named when it explains its own part.
  std::vector<double> ratio_now(C, 1.0);
  std::vector<int> ratio_use;  // the model ratio_now is the floor of
  std::vector<double> ratio_theta;
  auto excess_now = [&] { return r_now.squaredNorm() - floor_ss; };
  auto significant_now = [&] { return f_test_p(ss_against(r_now, ratio_now) / floor_ss, n_eff_stack, n_eff_floor) < alpha; };
  while (excess_now() > 0 && significant_now()) {
    sp.r = r_now;
    sp.reference_excess = excess_now();
    const SelectionStep step = next_entry(sp, chosen, o.selection);
    if (step.entry < 0) break;
    // Rivals: entries the linear step ranks nearly as high (kRivalShare of the best's share).
    // Where sensitivities are alike (a battery's and a winding's resistance both sag the
    // speed), the linear picture cannot tell them apart reliably from far off the truth; a
    // short fit of each can, by what it leaves.
    std::vector<SelectionStep> candidates{step};
    {
      SelectionProblem without = sp;
      for (int n = 0; n < kMaxRivals; ++n) {
        for (const auto& cnd : candidates) without.groups[cnd.entry].clear();
        const SelectionStep rival = next_entry(without, chosen, o.selection);
        if (rival.entry < 0 || rival.explained < kRivalShare * step.explained) break;
        candidates.push_back(rival);
      }
    }
    if (floor_ss_coarse > 0) {
      sp_coarse.r = coarse_rows(r_now);
      sp_coarse.groups = sp.groups;
      sp_coarse.reference_excess = std::max(0.0, sp_coarse.r.squaredNorm() - floor_ss_coarse);
      const SelectionStep coarse_best = next_entry(sp_coarse, chosen, o.selection);
      const bool known = std::any_of(candidates.begin(), candidates.end(), [&](const SelectionStep& c) { return c.entry == coarse_best.entry; });
      if (coarse_best.entry >= 0 && !known) {
        // Its statistics on all channels, as every step's, where it passes there alone.
        SelectionProblem alone = sp;
        for (std::size_t e = 0; e < alone.groups.size(); ++e)
          if (static_cast<int>(e) != coarse_best.entry) alone.groups[e].clear();
        const SelectionStep full = next_entry(alone, chosen, o.selection);
        candidates.push_back(full.entry >= 0 ? full : coarse_best);
      }
    }
    struct Trial {
      SelectionStep step;
      std::vector<int> use;
      Fitted fitted;
      double removed;
    };
    std::optional<Trial> best;
    for (const SelectionStep& cnd : candidates) {
      auto chosen_next = chosen;
      chosen_next.push_back(cnd.entry);
      const Eigen::VectorXd lin = linear_estimate(sp, chosen_next);
      // Each step fits only the new entry, the named ones held where their fits left them: a
      // refusal costs one small fit, not a joint one. The joint fit comes once, at the end.
      std::vector<int> use_next = use, free;
      std::vector<double> theta_next = theta_fit, start;
      for (int k : sp.groups[cnd.entry]) {
        const Component& c = comps[k];
        double s = c.baseline() + lin[k];
        // A scanned entry new to the model: the scan has seen the cost, the secant only guesses
        // it. Where the best scan point explains the residual better than the nominal model, the
        // fit starts at the vertex of the scan's cost there (gap/scan_vertex.h); where the scan
        // has no vertex, a secant more than one scan spacing from its best point is not trusted
        // and the fit starts at that point: a delay's cost is rugged enough (stand: 577 / 3997 /
        // 36 / 2374 x the floor at 0 / 0.5 / 1.0 / 1.5 ms) for a secant to start the fit in
        // another basin.
        const int best_probe = chosen_probe[k];
        if (scanned[k] && best_probe >= 0 && probe_cost[best_probe] < ms0) {
          std::vector<ScanPoint> scan{{c.baseline(), ms0}};
          for (std::size_t i = 0; i < probes.size(); ++i)
            if (probes[i].k == k && run_error[first_probe + i].empty()) scan.push_back({probes[i].value, probe_cost[i]});
          // The flown scan's spacing at its best point (not every pass need have run): the
          // larger distance to its neighbours.
          const double best_value = probes[best_probe].value;
          double below = 0, above = 0;
          for (const ScanPoint& q : scan) {
            const double d = q.value - best_value;
            if (d < 0 && (below == 0 || -d < below)) below = -d;
            if (d > 0 && (above == 0 || d < above)) above = d;
          }
          const double spacing = std::max(below, above);
          if (const auto vertex = scan_vertex(scan)) s = *vertex;
          else if (std::fabs(s - probes[best_probe].value) > spacing) s = probes[best_probe].value;
        }
        free.push_back(static_cast<int>(use_next.size()));
        use_next.push_back(k);
        theta_next.push_back(c.baseline());
        start.push_back(s);
      }
      if (!o.quiet)
        std::fprintf(stderr, "hongsim gap: step %zu tries %s; fitting %zu parameter(s) with the simulator in the loop\n",
                     chosen_next.size(), lib.entries[cnd.entry].name.c_str(), free.size());
      // A step's fit decides naming: a few iterations tell an entry that explains the residual
      // from one that does not (a refused 3-component fit used to cost up to 40 replays); the
      // joint fit below finishes the job.
      start = coarse_start(use_next, theta_next, free, start);
      Fitted trial = fit_some(use_next, theta_next, free, start, std::min(o.max_iterations, kStepIterations), st);
      // The linear step only predicts; the simulator decides. An entry whose bounded, nonlinear
      // fit does not remove min_share of the step's excess is refused and not tried again.
      const double removed = (r_now.squaredNorm() - trial.r.squaredNorm()) / sp.reference_excess;
      if (!o.quiet) {
        std::fprintf(stderr, "hongsim gap: %s's fit removes %.1f %% of the excess (", lib.entries[cnd.entry].name.c_str(), 100 * removed);
        for (std::size_t j = 0; j < free.size(); ++j)
          std::fprintf(stderr, "%s%s %.4g -> %.4g", j ? ", " : "", comps[use_next[free[j]]].label().c_str(),
                       std::clamp(start[j], comps[use_next[free[j]]].lo, comps[use_next[free[j]]].hi), trial.fit.theta[free[j]]);
        std::fprintf(stderr, ")\n");
      }
      {
        nlohmann::json from = nlohmann::json::object(), to = nlohmann::json::object();
        for (std::size_t j = 0; j < free.size(); ++j) {
          const Component& c = comps[use_next[free[j]]];
          from[c.label()] = std::clamp(start[j], c.lo, c.hi);
          to[c.label()] = trial.fit.theta[free[j]];
        }
        step_trials.push_back({{"step", chosen_next.size()}, {"entry", lib.entries[cnd.entry].name}, {"start", from}, {"end", to},
                               {"removed_share_of_excess", removed}, {"iterations", trial.fit.iterations},
                               {"replays", trial.fit.evaluations}, {"stopped", trial.fit.message}});
      }
      if (removed < o.selection.min_share) {
        rejected.push_back(lib.entries[cnd.entry].name);
        sp.groups[cnd.entry].clear();
        continue;
      }
      if (!best || removed > best->removed) best = Trial{cnd, use_next, std::move(trial), removed};
    }
    if (!best) {
      // Three refusals say the linear picture has stopped describing this residual.
      if (static_cast<int>(rejected.size()) >= kMaxRefusals) break;
      continue;
    }
    if (candidates.size() > 1 && !o.quiet)
      std::fprintf(stderr, "hongsim gap: of %zu close candidates, %s's fit removes the most\n", candidates.size(),
                   lib.entries[best->step.entry].name.c_str());
    // The step's statistics are the linear ones of the entry the simulator chose.
    steps_taken.push_back(best->step);
    chosen.push_back(best->step.entry);
    use = best->use;
    fit = best->fitted.fit;
    theta_fit = best->fitted.fit.theta;
    r_now = best->fitted.r;
    fitted_run = std::move(best->fitted.run);
    end_phase("step_fits");
    ratio_now = fitted_floor_ratio(use, theta_fit, fitted_run, "step" + std::to_string(chosen.size()) + "_floor");
    ratio_use = use;
    ratio_theta = theta_fit;
    end_phase("step_floors");
  }
  end_phase("step_fits");
  // The joint fit of everything named, to convergence (one entry whose step fit converged: that
  // fit was the joint one).
  if (chosen.size() > 1 || (!chosen.empty() && !fit.converged)) {
    std::vector<int> all(use.size());
    std::iota(all.begin(), all.end(), 0);
    if (!o.quiet) std::fprintf(stderr, "hongsim gap: fitting the %zu named entr%s to convergence\n", chosen.size(), chosen.size() > 1 ? "ies together" : "y");
    Fitted joint = fit_some(use, theta_fit, all, theta_fit, o.max_iterations, st);
    if (joint.r.squaredNorm() <= r_now.squaredNorm()) {
      fit = joint.fit;
      theta_fit = joint.fit.theta;
      r_now = joint.r;
      fitted_run = std::move(joint.run);
    }
  }
  end_phase("joint_fit");
  sp.groups = all_groups;
  sp.reference_excess = 0;  // the bootstrap's shares: of each question's own excess, as the steps'
  // Confidence: how often the bootstrap keeps each decision of the final model.
  std::vector<Eigen::VectorXd> contribution(lib.entries.size(), Eigen::VectorXd::Zero(r0.size()));
  for (std::size_t j = 0; j < use.size(); ++j)
    contribution[comps[use[j]].entry] += sp.S.col(use[j]) * (theta_fit[j] - comps[use[j]].baseline());
  sp.r = r_now;
  const std::vector<double> confidence = bootstrap_confidence(sp, chosen, contribution, o.selection);
  const double ms1_nominal_floor = r_now.squaredNorm() / floor_ss;
  // What the fit leaves is judged against the fitted model's own floor (fitted_floor_ratio).
  end_phase("bootstrap");
  // (The last step's, where the joint fit did not move the model.)
  const std::vector<double> floor_ratio = use == ratio_use && theta_fit == ratio_theta
                                              ? ratio_now
                                              : fitted_floor_ratio(use, theta_fit, fitted_run, "fitted_floor");
  end_phase("fitted_floor");
  const double ms1 = ss_against(r_now, floor_ratio) / floor_ss;
  const double p_overall1 = f_test_p(ms1, n_eff_stack, n_eff_floor);

  // Verdict.
  const double excess0 = std::max(0.0, ms0 - 1), excess1 = std::max(0.0, ms1 - 1);
  if (use.empty())
    result.verdict = p_overall0 < alpha ? "unexplained" : "none";
  else
    result.verdict = (p_overall1 < alpha && excess1 > o.unexplained_fraction * excess0) ? "unexplained" : "named";

  const std::vector<double> sigma_records = records_sigma(use);

  // The named effects, their overlay (fitted components plus held parameters at the model's values).
  EffectOverlay fitted_overlay;
  nlohmann::json named = nlohmann::json::array();
  if (!use.empty()) {
    fitted_overlay = components_overlay(comps, use, theta_fit);
    for (const auto& s : steps_taken) {
      const LibraryEntry& e = lib.entries[s.entry];
      NamedEffect ne;
      ne.name = e.name;
      ne.confidence = confidence[s.entry];
      nlohmann::json params = nlohmann::json::object(), unc = nlohmann::json::object();
      nlohmann::json unc_cov = nlohmann::json::object(), unc_rec = nlohmann::json::object();
      for (std::size_t j = 0; j < use.size(); ++j) {
        if (comps[use[j]].entry != s.entry) continue;
        ne.keys.push_back(comps[use[j]].label());
        ne.values.push_back(theta_fit[j]);
        // The larger of the two: neither alone is known to be complete.
        const double sigma = std::max(fit.sigma[j], sigma_records[j]);
        ne.sigma.push_back(sigma);
        params[comps[use[j]].label()] = theta_fit[j];
        unc[comps[use[j]].label()] = sigma;
        unc_cov[comps[use[j]].label()] = fit.sigma[j];
        unc_rec[comps[use[j]].label()] = sigma_records[j];
      }
      for (const auto& p : e.parameters)
        if (!p.fit) {
          const auto [effect, key] = split_param_name(p.key);
          fitted_overlay[effect][key] = param_vector(nominal_model.get(), p.key);
        }
      named.push_back({{"name", e.name}, {"parameters", params}, {"uncertainty", unc},
                       {"uncertainty_covariance", unc_cov}, {"uncertainty_floor_records", unc_rec}, {"confidence", ne.confidence},
                       {"partial_f", s.f}, {"p", s.p}, {"delta_bic", s.delta_bic}});
      result.named.push_back(ne);
    }
  }
  const auto overlay_path = o.out_dir / "overlay.yaml";
  {
    std::ostringstream c;
    c << "hongsim gap: verdict '" << result.verdict << "' for " << o.measured.string() << " on "
      << (o.scenario.empty() ? o.stand_protocol : o.scenario).string();
    for (const auto& ne : result.named)
      for (std::size_t j = 0; j < ne.keys.size(); ++j)
        c << "\n" << ne.keys[j] << " = " << ne.values[j] << " +- " << ne.sigma[j] << " (1 sigma), confidence " << ne.confidence;
    if (result.named.empty()) c << "\nno effect named: the overlay is empty";
    write_overlay_file(overlay_path, fitted_overlay, c.str());
  }

  // Ranking: selected entries first in their order, then by what each explains alone.
  std::vector<int> order(lib.entries.size());
  std::iota(order.begin(), order.end(), 0);
  auto rank_of = [&](int e) {
    for (std::size_t i = 0; i < steps_taken.size(); ++i)
      if (steps_taken[i].entry == e) return static_cast<int>(i);
    return 1000;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (rank_of(a) != rank_of(b)) return rank_of(a) < rank_of(b);
    return screening.alone[a] > screening.alone[b];
  });
  nlohmann::json ranking = nlohmann::json::array();
  std::vector<RankedEntry> ranked;
  for (int e : order) {
    ranking.push_back({{"name", lib.entries[e].name}, {"score", screening.alone[e]}, {"confidence", confidence[e]},
                       {"selected", rank_of(e) < 1000}});
    ranked.push_back({lib.entries[e].name, screening.alone[e], confidence[e], rank_of(e) < 1000});
  }
  // Indistinguishable: entries whose sensitivities span nearly the same directions, among those
  // that explain a real share of the residual, and the experiment that would separate them.
  nlohmann::json indistinguishable = nlohmann::json::array();
  nlohmann::json separating = nlohmann::json::array();
  for (std::size_t a = 0; a < lib.entries.size(); ++a)
    for (std::size_t b = a + 1; b < lib.entries.size(); ++b) {
      if (screening.collinearity(a, b) < 0.95) continue;
      if (std::max(screening.alone[a], screening.alone[b]) < 0.1) continue;
      indistinguishable.push_back({lib.entries[a].name, lib.entries[b].name});
      std::string exp;
      for (const auto& x : lib.entries[a].experiments)
        if (std::find(lib.entries[b].experiments.begin(), lib.entries[b].experiments.end(), x) == lib.entries[b].experiments.end()) exp = x;
      for (const auto& x : lib.entries[b].experiments)
        if (exp.empty() && std::find(lib.entries[a].experiments.begin(), lib.entries[a].experiments.end(), x) == lib.entries[a].experiments.end()) exp = x;
      separating.push_back({{"entries", {lib.entries[a].name, lib.entries[b].name}}, {"collinearity", screening.collinearity(a, b)},
                            {"experiment", exp.empty() ? nlohmann::json() : nlohmann::json(exp)},
                            {"why", lib.entries[a].separates + " / " + lib.entries[b].separates}});
    }

  // 5. Shrink, on data the fit never saw: the held-out record, or the measured one's last part.
  std::vector<double> test_grid;
  const io::FlightLog& test_measured = have_holdout ? holdout : measured;
  if (have_holdout) {
    test_grid = ex.grid(holdout, o.grid_rate_hz);
  } else {
    for (std::size_t r = 0; r < grid.size(); ++r)
      if (test[r]) test_grid.push_back(grid[r]);
  }
  // The held-out flight is the same experiment, so the model's runs serve it as they are.
  const Eigen::MatrixXd y_test_meas = ex.data_channels(test_measured, test_grid);
  const Eigen::MatrixXd y_test_before = ex.model_channels(nominal_run, test_measured, test_grid);
  const Eigen::MatrixXd y_test_after = ex.model_channels(fitted_run, test_measured, test_grid);
  const Eigen::MatrixXd before = experiment_residual(ch, y_test_meas, y_test_before);
  const Eigen::MatrixXd after = experiment_residual(ch, y_test_meas, y_test_after);
  const Gap gap_before = gap_of(before, st, ch), gap_after = gap_of(after, st, ch);
  result.shrink = gap_before.excess > 0 ? 1 - gap_after.excess / gap_before.excess : 0.0;
  end_phase("ranking_and_holdout");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json j;
  j["verdict"] = result.verdict;
  j["named_effects"] = named;
  j["ranking"] = ranking;
  j["indistinguishable"] = indistinguishable;
  j["separating_experiments"] = separating;
  j["gap_before"] = gap_before.ms;
  j["gap_after"] = gap_after.ms;
  j["gap_before_rms"] = gap_before.rms;
  j["gap_after_rms"] = gap_after.rms;
  j["gap_excess_before"] = gap_before.excess;
  j["gap_excess_after"] = gap_after.excess;
  j["shrink"] = result.shrink;
  j["overlay"] = overlay_path.string();
  j["holdout"] = have_holdout ? o.holdout.string() : "last " + std::to_string(o.holdout_fraction) + " of the measured log";
  j["experiment"] = ex.kind();
  j["metrics"] = {{"measured", ex.metrics(test_measured)}, {"before", ex.metrics(nominal_run.log)},
                  {"after", ex.metrics(fitted_run.log)}};
  for (std::size_t i = 0; i < active.size(); ++i)  // the floor the fit's remainder is judged against
    channels_json[i]["floor_rms_after_fit"] = st[active[i]].scale * std::sqrt(floor_ratio[active[i]]);
  j["channels"] = channels_json;
  j["localisation"] = localisation;
  j["statistics"] = {{"alpha", alpha}, {"rows", n_rows}, {"effective_samples", n_eff_stack},
                     {"effective_channels", m_eff}, {"channels", active.size()}, {"ms_over_floor_before", ms0}, {"p_before", p_overall0},
                     {"ms_over_floor_after_fit", ms1}, {"ms_over_nominal_floor_after_fit", ms1_nominal_floor},
                     {"p_after_fit", p_overall1},
                     {"remaining_share_of_excess", excess0 > 0 ? excess1 / excess0 : 0.0},
                     {"selection", "forward stepwise, partial F and BIC in effective samples; moving-block bootstrap"},
                     {"bootstrap", o.selection.bootstrap}, {"block_s", kBlock_s}};
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : steps_taken)
    steps.push_back({{"entry", lib.entries[s.entry].name}, {"f", s.f}, {"p", s.p}, {"delta_bic", s.delta_bic}, {"explained_share_of_excess", s.explained}});
  j["selection_steps"] = steps;
  if (!use.empty())
    j["fit"] = {{"cost_start", fit.cost_start}, {"cost_final", fit.cost_final}, {"iterations", fit.iterations},
                {"replays", fit_replays}, {"converged", fit.converged}, {"message", fit.message}};
  j["failed_replays"] = failed_runs;
  j["scans"] = scans;
  j["scan_end_change"] = scan_end_change;  // per scanned entry, in effective samples' noise
  j["rejected_by_fit"] = rejected;
  j["step_trials"] = step_trials;
  j["not_applicable"] = not_applicable;  // entries whose parameters this experiment's model lacks
  j["inputs"] = {{"measured", o.measured.string()}, {"scenario", o.scenario.string()},
                 {"stand_protocol", o.stand_protocol.string()}, {"compare", ex.kind() == "flight" ? o.compare : "stand replay"},
                 {"model_overlays", nlohmann::json::array()}, {"library", lib.file.string()}, {"model_seed", o.model_seed},
                 {"model_noise", o.model_noise}, {"grid_rate_hz", o.grid_rate_hz}, {"threads", o.threads}};
  for (const auto& f : o.model_overlays) j["inputs"]["model_overlays"].push_back(f.string());
  j["wall_s"] = result.wall_s;
  j["wall_s_phases"] = phases;
  j["replays"] = n_runs + fit_replays;
  result.json = j;
  io::write_json(o.out_dir / "gap.json", j);

  // Report and plots.
  ReportInputs ri;
  ri.out_dir = o.out_dir;
  ri.json = j;
  ri.ranked = ranked;
  ri.channel_info = ch;
  ri.localised = localised;
  ri.test_grid = test_grid;
  ri.measured = y_test_meas;
  ri.before = y_test_before;
  ri.after = y_test_after;
  for (int c : significant) ri.channels.push_back(c);
  if (ri.channels.empty())
    for (int c : active) ri.channels.push_back(c);
  ri.plots = o.plots;
  write_gap_report(ri);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  return result;
}

}  // namespace hongsim::gap
