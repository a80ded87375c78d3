// Stepwise selection (src/gap/selection.h) on synthetic linear problems whose answer is known:
// a few "entries" with random smooth sensitivity columns, unit white noise (floor_ss = rows,
// kappa 1), time blocks of 1 s. The residual names the entry it was built from, with its
// coefficient; pure noise names nothing; two entries are named in two steps (the first one's
// fitted contribution removed in between, as the workflow does after its Ceres fit); the
// bootstrap is confident in the true entry and not in a wrong one; screening sees identical
// and orthogonal sensitivities; and a significant but practically negligible entry is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gap/selection.h"

namespace hongsim::gap {
namespace {

constexpr int kRows = 2000;       // 20 s at 100 Hz
constexpr double kRate = 100;

// A smooth column: three sinusoids of random frequency (0.1-1 Hz), amplitude and phase,
// scaled to unit RMS.
Eigen::VectorXd smooth_column(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> freq(0.1, 1.0), phase(0, 2 * M_PI), amp(0.5, 1.5);
  double f[3], p[3], a[3];
  for (int j = 0; j < 3; ++j) { f[j] = freq(rng); p[j] = phase(rng); a[j] = amp(rng); }
  Eigen::VectorXd c(kRows);
  for (int i = 0; i < kRows; ++i) {
    const double t = i / kRate;
    c[i] = 0;
    for (int j = 0; j < 3; ++j) c[i] += a[j] * std::sin(2 * M_PI * f[j] * t + p[j]);
  }
  return c / std::sqrt(c.squaredNorm() / kRows);
}

Eigen::VectorXd noise(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd n(kRows);
  for (int i = 0; i < kRows; ++i) n[i] = normal(rng);
  return n;
}

// `entries` single-column entries, plus (if `with_vector`) one more entry of two columns.
SelectionProblem make_problem(int entries, std::uint64_t seed, bool with_vector = false) {
  std::mt19937_64 rng(seed);
  const int cols = entries + (with_vector ? 2 : 0);
  SelectionProblem pr;
  pr.S.resize(kRows, cols);
  for (int c = 0; c < cols; ++c) pr.S.col(c) = smooth_column(rng);
  for (int e = 0; e < entries; ++e) pr.groups.push_back({e});
  if (with_vector) pr.groups.push_back({entries, entries + 1});
  pr.block.resize(kRows);
  for (int i = 0; i < kRows; ++i) pr.block[i] = static_cast<int>(i / kRate);  // 1 s blocks
  pr.floor_ss = kRows;
  pr.kappa = 1;
  pr.r = Eigen::VectorXd::Zero(kRows);
  return pr;
}

SelectionOptions options() {
  SelectionOptions o;
  o.bootstrap = 200;
  o.seed = 3;
  return o;
}

TEST(GapSelection, NamesTheEntryTheResidualWasBuiltFrom) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    SelectionProblem pr = make_problem(5, seed);
    pr.r = 2.0 * pr.S.col(2) + noise(100 + seed);
    pr.reference_excess = pr.r.squaredNorm() - pr.floor_ss;
    const SelectionStep s = next_entry(pr, {}, options());
    ASSERT_EQ(s.entry, 2) << "seed " << seed;
    EXPECT_LT(s.p, 1e-10);
    EXPECT_LT(s.delta_bic, 0);
    EXPECT_GT(s.explained, 0.95);
    const Eigen::VectorXd theta = linear_estimate(pr, {2});
    ASSERT_EQ(theta.size(), 5);
    EXPECT_NEAR(theta[2], 2.0, 0.1) << "seed " << seed;
    for (int c : {0, 1, 3, 4}) EXPECT_EQ(theta[c], 0.0);
  }
}

TEST(GapSelection, NamesAVectorEntryAsOneGroup) {
  SelectionProblem pr = make_problem(3, 9, /*with_vector=*/true);
  pr.r = 1.0 * pr.S.col(3) - 1.5 * pr.S.col(4) + noise(19);
  const SelectionStep s = next_entry(pr, {}, options());
  ASSERT_EQ(s.entry, 3);
  const Eigen::VectorXd theta = linear_estimate(pr, {3});
  EXPECT_NEAR(theta[3], 1.0, 0.05);
  EXPECT_NEAR(theta[4], -1.5, 0.075);
}

TEST(GapSelection, PureNoiseNamesNothing) {
  int false_alarms = 0;
  const int trials = 50;
  for (int seed = 0; seed < trials; ++seed) {
    SelectionProblem pr = make_problem(5, 200 + seed);
    pr.r = noise(300 + seed);
    const SelectionStep s = next_entry(pr, {}, options());
    if (s.entry >= 0) ++false_alarms;
  }
  // alpha = 1e-3 over 5 entries: ~0.25 expected in 50 trials.
  EXPECT_LE(false_alarms, 2);
}

TEST(GapSelection, TwoEntriesAreNamedInTwoSteps) {
  for (std::uint64_t seed : {5u, 6u, 7u}) {
    SelectionProblem pr = make_problem(5, seed);
    const Eigen::VectorXd n = noise(400 + seed);
    pr.r = 2.0 * pr.S.col(1) + 1.0 * pr.S.col(3) + n;
    pr.reference_excess = pr.r.squaredNorm() - pr.floor_ss;
    const SelectionOptions o = options();

    const SelectionStep first = next_entry(pr, {}, o);
    ASSERT_EQ(first.entry, 1) << "seed " << seed;  // the larger one first
    std::vector<int> chosen{first.entry};
    // The workflow fits the named entry and takes the next step on what the fit leaves.
    const Eigen::VectorXd r0 = pr.r;
    pr.r = r0 - pr.S * linear_estimate(pr, chosen);
    const SelectionStep second = next_entry(pr, chosen, o);
    ASSERT_EQ(second.entry, 3) << "seed " << seed;
    chosen.push_back(second.entry);

    pr.r = r0;
    const Eigen::VectorXd theta = linear_estimate(pr, chosen);
    EXPECT_NEAR(theta[1], 2.0, 0.1);
    EXPECT_NEAR(theta[3], 1.0, 0.05);
    pr.r = r0 - pr.S * theta;
    EXPECT_EQ(next_entry(pr, chosen, o).entry, -1) << "seed " << seed << ": only noise is left";
  }
}

TEST(GapSelection, MaxEntriesStopsTheSelection) {
  SelectionProblem pr = make_problem(4, 8);
  pr.r = 2.0 * pr.S.col(0) + noise(18);
  SelectionOptions o = options();
  o.max_entries = 1;
  EXPECT_EQ(next_entry(pr, {3}, o).entry, -1);
}

TEST(GapSelection, BootstrapIsConfidentInTheTrueEntryOnly) {
  SelectionProblem pr = make_problem(5, 31);
  const Eigen::VectorXd r0 = 1.0 * pr.S.col(2) + noise(131);
  pr.r = r0;
  pr.reference_excess = r0.squaredNorm() - pr.floor_ss;
  const SelectionOptions o = options();
  ASSERT_EQ(next_entry(pr, {}, o).entry, 2);
  const std::vector<int> chosen{2};
  const Eigen::VectorXd theta = linear_estimate(pr, chosen);
  std::vector<Eigen::VectorXd> contribution(pr.groups.size(), Eigen::VectorXd::Zero(kRows));
  contribution[2] = pr.S.col(2) * theta[2];
  pr.r = r0 - contribution[2];
  const std::vector<double> conf = bootstrap_confidence(pr, chosen, contribution, o);
  ASSERT_EQ(conf.size(), pr.groups.size());
  EXPECT_GT(conf[2], 0.9);
  for (int e : {0, 1, 3, 4}) EXPECT_LT(conf[e], 0.2) << "entry " << e;

  // Named wrongly: entry 0 chosen in place of 2 (its fitted share removed), the bootstrap
  // should not keep it and should want entry 2 as an addition.
  SelectionProblem wrong = pr;
  const std::vector<int> chosen_wrong{0};
  wrong.r = r0;
  const Eigen::VectorXd theta_w = linear_estimate(wrong, chosen_wrong);
  std::vector<Eigen::VectorXd> contribution_w(pr.groups.size(), Eigen::VectorXd::Zero(kRows));
  contribution_w[0] = wrong.S.col(0) * theta_w[0];
  wrong.r = r0 - contribution_w[0];
  const std::vector<double> conf_w = bootstrap_confidence(wrong, chosen_wrong, contribution_w, o);
  EXPECT_GT(conf_w[2], 0.9);
}

TEST(GapSelection, BootstrapIsDeterministicForASeed) {
  SelectionProblem pr = make_problem(4, 41);
  pr.r = 0.3 * pr.S.col(1) + noise(141);
  std::vector<Eigen::VectorXd> contribution(pr.groups.size(), Eigen::VectorXd::Zero(kRows));
  const auto a = bootstrap_confidence(pr, {}, contribution, options());
  const auto b = bootstrap_confidence(pr, {}, contribution, options());
  EXPECT_EQ(a, b);
}

TEST(GapSelection, ScreeningSeesIdenticalAndOrthogonalSensitivities) {
  SelectionProblem pr = make_problem(4, 51);
  pr.S.col(1) = pr.S.col(0);  // entries 0 and 1 indistinguishable
  // entry 3 orthogonal to entry 2 (Gram-Schmidt)
  const Eigen::VectorXd a = pr.S.col(2);
  Eigen::VectorXd b = pr.S.col(3);
  b -= a * (a.dot(b) / a.squaredNorm());
  pr.S.col(3) = b;
  pr.r = 1.0 * pr.S.col(2) + noise(151);
  const Screening s = screen_entries(pr);
  ASSERT_EQ(s.collinearity.rows(), 4);
  ASSERT_EQ(s.alone.size(), 4u);
  EXPECT_NEAR(s.collinearity(0, 1), 1.0, 1e-6);
  EXPECT_NEAR(s.collinearity(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(s.collinearity(2, 3), 0.0, 1e-9);
  EXPECT_GT(s.alone[2], 0.9);
  EXPECT_LE(s.alone[2], 1.0);
  EXPECT_NEAR(s.alone[3], 0.0, 0.01);
  for (int e = 0; e < 4; ++e) EXPECT_GE(s.alone[e], 0.0);
  // Indistinguishable entries both explain the same share.
  EXPECT_NEAR(s.alone[0], s.alone[1], 1e-9);
}

TEST(GapSelection, MinShareRefusesASignificantButNegligibleEntry) {
  SelectionProblem pr = make_problem(4, 61);
  pr.r = 0.3 * pr.S.col(1) + noise(161);  // a reduction of ~0.09 * 2000 = 180 chi^2 units
  pr.reference_excess = 20.0 * kRows;     // the first residual was far larger
  SelectionOptions o = options();
  const SelectionStep refused = next_entry(pr, {}, o);
  EXPECT_EQ(refused.entry, -1);
  EXPECT_LT(refused.p, 1e-10);       // statistically it is there
  EXPECT_LT(refused.delta_bic, 0);
  EXPECT_GT(refused.explained, 0.0);
  EXPECT_LT(refused.explained, 0.05);  // but explains < 5 % of the excess
  o.min_share = 0;
  EXPECT_EQ(next_entry(pr, {}, o).entry, 1);
  // Without a reference, the share is of the current excess, and it passes.
  pr.reference_excess = 0;
  o.min_share = 0.05;
  EXPECT_EQ(next_entry(pr, {}, o).entry, 1);
}

}  // namespace
}  // namespace hongsim::gap
