// `hongsim gap --metrics` (issue 14 §1, src/gap/metrics_gap.h): measured numbers instead of
// logs. The reader refuses bad files with one line naming the file, the line and the key; the
// simulator's side computes a stand metric exactly as the stand measures it and a run metric
// exactly as `run` reports it; and the workflow names and recovers an effect hidden in
// synthetic metrics, and stays quiet on metrics the nominal model made itself.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gap/measured_metrics.h"
#include "gap/metric_model.h"
#include "gap/metrics_gap.h"
#include "sim/model.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "stand/quasi_steady_calibration.h"
#include "stand/stand_sweep.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;
using testing_support::slurp;

std::filesystem::path write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

const char* kMetric = "  - {id: a, value: 50, sigma: 2, source: test, stand: gamma0_deg, at: {thrust_n: 11}}\n";

TEST(MeasuredMetrics, ReadsTheBundledFilesAndTheirSources) {
  for (const char* f : {"pulsar_lag_angle.yaml"}) {
    const MeasuredMetrics m = load_measured_metrics(std::filesystem::path(HONGSIM_SOURCE_DIR) / "measured" / f);
    EXPECT_FALSE(m.metrics.empty()) << f;
    for (const auto& x : m.metrics) {
      EXPECT_FALSE(x.source.empty()) << x.id;
      EXPECT_GT(x.sigma, 0) << x.id;
    }
  }
}

TEST(MeasuredMetrics, RefusesBadFilesWithOneLineNamingTheKey) {
  ScratchDir dir("measured_metrics_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 11}, colour: red}\n", "colour"},
      {"metrics:\n  - {id: a, value: 1, source: s, stand: gamma0_deg, at: {thrust_n: 11}}\n", "sigma"},
      {"metrics:\n  - {id: a, value: 1, sigma: 0, source: s, stand: gamma0_deg, at: {thrust_n: 11}}\n", "sigma"},
      {"metrics:\n  - {id: a, value: .nan, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 11}}\n", "value"},
      {std::string("metrics:\n") + kMetric + kMetric, "appears twice"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s}\n", "stand: QUANTITY or run: SCENARIO"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: lift, at: {thrust_n: 11}}\n", "expected one of"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 11}, per: speed_rpm}\n", "relative_to"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 11, throttle: 0.5}}\n", "thrust_n or throttle"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 900}}\n", "thrust_n"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 9}, relative_to: {thrust_n: 9}}\n",
       "same operating point"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, holdout: true, stand: gamma0_deg, at: {thrust_n: 9}}\n", "held out"},
      {"metrics:\n  - {id: a, value: 1, sigma: 1, source: s, run: nowhere.yaml, metric: x}\n", "nowhere.yaml"},
      {"metrics:\n  - {id: A-1, value: 1, sigma: 1, source: s, stand: gamma0_deg, at: {thrust_n: 9}}\n", "lower-case"},
      {"metrics: []\n", "non-empty"},
      {"name: x\n", "metrics"},
      {"metrics: [\n", "YAML error"},
  };
  for (const auto& [text, expected] : cases) {
    const auto f = write(dir.path / "m.yaml", text);
    const std::string e = error_of([&] { load_measured_metrics(f); });
    EXPECT_CONTAINS(e, expected) << text;
    EXPECT_CONTAINS(e, "m.yaml") << text;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(MetricModel, StandMetricsAreWhatTheStandMeasures) {
  ScratchDir dir("metric_model_stand");
  const auto f = write(dir.path / "m.yaml",
                       "stand: {revolutions: 10}\n"
                       "metrics:\n"
                       "  - {id: g, value: 0, sigma: 1, source: s, stand: gamma0_deg, at: {throttle: 0.55}}\n"
                       "  - {id: k, value: 0, sigma: 1, source: s, stand: k_a_n_m, at: {throttle: 0.55}}\n"
                       "  - {id: dg, value: 0, sigma: 1, source: s, stand: gamma0_deg, at: {throttle: 0.55}, relative_to: {throttle: 0.45}}\n"
                       "  - {id: slope, value: 0, sigma: 1, source: s, stand: gamma0_deg, at: {throttle: 0.55}, relative_to: {throttle: 0.45}, per: speed_rpm}\n"
                       "  - {id: thrust, value: 0, sigma: 1, source: s, stand: thrust_n, at: {thrust_n: 9}}\n");
  const MetricModel mm(load_measured_metrics(f), {});
  const std::vector<double> v = mm.evaluate({}, dir.path / "work");
  StandOptions so;
  so.revolutions = 10;
  StandRig rig(load_model(bundled_model("test_stand.xml")), so);
  const StandCyclic hi = measure_stand_cyclic(rig, 0.55, 0, rig.spin_sign());
  const StandCyclic lo = measure_stand_cyclic(rig, 0.45, 0, rig.spin_sign());
  EXPECT_EQ(v[0], hi.gamma0_deg);
  EXPECT_EQ(v[1], hi.k_a);
  EXPECT_NEAR(v[2], hi.gamma0_deg - lo.gamma0_deg, 1e-12);
  EXPECT_NEAR(v[3], (hi.gamma0_deg - lo.gamma0_deg) / ((std::fabs(hi.still.speed_rad_s) - std::fabs(lo.still.speed_rad_s)) * 60 / (2 * M_PI)),
              1e-12);
  EXPECT_NEAR(v[4], 9.0, 9e-3);  // the operating point found by thrust
  // An absolute angle's residual (measured 0) wraps; a difference is taken as it is.
  EXPECT_NEAR(mm.residual(0, 350), 10, 1e-9);
  EXPECT_NEAR(mm.residual(2, 350), -350, 1e-9);
}

TEST(MetricModel, RunMetricsAreWhatRunReports) {
  ScratchDir dir("metric_model_run");
  const std::string scenario = (std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml").string();
  const auto f = write(dir.path / "m.yaml", "metrics:\n  - {id: e, value: 0, sigma: 1, source: s, run: " + scenario +
                                                ", set: [duration=3], metric: pos_err_max_m}\n");
  const MetricModel mm(load_measured_metrics(f), {});
  const std::vector<double> v = mm.evaluate({}, dir.path / "work");
  RunOptions ro;
  ro.out_dir = dir.path / "run";
  ro.quiet = true;
  ro.plots = false;
  const RunResult r = run_scenario(load_scenario(scenario, {"duration=3"}), ro);
  ASSERT_EQ(r.metrics.front().id, "pos_err_max_m");
  EXPECT_EQ(v[0], r.metrics.front().value);
  // A metric the scenario does not define is named with the ones it does.
  const auto g = write(dir.path / "g.yaml", "metrics:\n  - {id: e, value: 0, sigma: 1, source: s, run: " + scenario + ", metric: lift}\n");
  const std::string e = error_of([&] { MetricModel(load_measured_metrics(g), {}); });
  EXPECT_CONTAINS(e, "no metric 'lift'");
  EXPECT_CONTAINS(e, "pos_err_max_m");
}

// Synthetic measured metrics: the stand's K_a and gamma0 at three thrusts, made by the model
// with `hidden` over the nominal one, plus Gaussian noise of the stated sigmas (seeded). The
// 9 N pair is held out.
std::filesystem::path synthetic_metrics(const std::filesystem::path& dir, const EffectOverlay& hidden, std::uint64_t seed) {
  const std::string head = "stand: {revolutions: 10}\nmetrics:\n";
  std::ostringstream spec;
  const double thrusts[] = {6, 12, 9};
  for (double t : thrusts) {
    const bool held = t == 9;
    spec << "  - {id: gamma0_" << t << ", value: 0, sigma: 2, unit: deg, source: synthetic, holdout: " << (held ? "true" : "false")
         << ", stand: gamma0_deg, at: {thrust_n: " << t << "}}\n";
    spec << "  - {id: k_a_" << t << ", value: 0, sigma: 0.1, unit: N m, source: synthetic, holdout: " << (held ? "true" : "false")
         << ", stand: k_a_n_m, at: {thrust_n: " << t << "}}\n";
  }
  const auto shape = write(dir / "shape.yaml", head + spec.str());
  const MeasuredMetrics mm = load_measured_metrics(shape);
  const std::vector<double> truth = MetricModel(mm, {}).evaluate(hidden, dir / "truth");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  std::ostringstream out;
  out << head;
  for (std::size_t i = 0; i < mm.metrics.size(); ++i) {
    const MeasuredMetric& m = mm.metrics[i];
    out << "  - {id: " << m.id << ", value: " << std::setprecision(12) << truth[i] + m.sigma * noise(rng) << ", sigma: " << m.sigma
        << ", source: synthetic, holdout: " << (m.holdout ? "true" : "false") << ", stand: " << m.query.quantity
        << ", at: {thrust_n: " << m.query.at.value << "}}\n";
  }
  return write(dir / "measured.yaml", out.str());
}

GapOptions synthetic_options(const std::filesystem::path& metrics, const std::filesystem::path& out) {
  GapOptions o;
  o.metrics = metrics;
  o.out_dir = out;
  o.entries = {"hinge_friction", "encoder_offset", "motor_winding_resistance"};
  o.max_iterations = 4;
  o.quiet = true;
  o.plots = false;
  return o;
}

TEST(MetricsGap, NamesAndRecoversAHiddenHingeFriction) {
  ScratchDir dir("metrics_gap_hidden");
  const double truth = 0.008;  // N m; the bundled bearings carry 0.0015
  const auto f = synthetic_metrics(dir.path, {{"blade_hinge", {{"frictionloss_nm", {truth}}}}}, 11);
  const GapResult r = run_metrics_gap(synthetic_options(f, dir.path / "gap"));
  std::printf("[metrics gap] verdict %s, %s = %.5g +- %.2g, held-out shrink %.3f\n", r.verdict.c_str(),
              r.named.empty() ? "-" : r.named[0].keys[0].c_str(), r.named.empty() ? NAN : r.named[0].values[0],
              r.named.empty() ? NAN : r.named[0].sigma[0], r.shrink);
  EXPECT_EQ(r.verdict, "named");
  EXPECT_LT(r.json["evaluations"].get<int>(), 60);  // keeps the test's run time in bounds
  ASSERT_EQ(r.named.size(), 1u);
  EXPECT_EQ(r.named[0].name, "hinge_friction");
  EXPECT_LT(std::fabs(r.named[0].values[0] - truth), std::max(3 * r.named[0].sigma[0], 0.2 * truth));
  EXPECT_GT(r.shrink, 0.8);
  EXPECT_TRUE(r.json["holdout"]["agrees_after"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(dir.path / "gap" / "overlay.yaml"));
  EXPECT_CONTAINS(slurp(dir.path / "gap" / "report.md"), "Verdict: named");
  const std::string csv = slurp(dir.path / "gap" / "metrics.csv");
  EXPECT_EQ(csv.rfind("id,holdout,unit,measured,sigma,simulated_before,z_before,simulated_after,z_after", 0), 0u);
}

TEST(MetricsGap, StaysQuietOnMetricsTheNominalModelMade) {
  ScratchDir dir("metrics_gap_null");
  const auto f = synthetic_metrics(dir.path, {}, 12);
  const GapResult r = run_metrics_gap(synthetic_options(f, dir.path / "gap"));
  EXPECT_EQ(r.verdict, "none");
  EXPECT_TRUE(r.named.empty());
  EXPECT_FALSE(std::filesystem::exists(dir.path / "gap" / "overlay.yaml"));
  EXPECT_GT(r.json["compare"]["p"].get<double>(), 1e-3);
}

}  // namespace
}  // namespace hongsim::gap
