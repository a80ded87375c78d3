// The statistics the gap workflow decides with (src/gap/statistics.h), against textbook values:
// F and chi-square upper tails at tabulated 5 % points (and closed forms where they exist,
// fractional degrees of freedom included), the effective sample size of white noise and of an
// AR(1), Ljung-Box on white and coloured series (including its false-alarm rate), and the
// effective number of channels of independent and of copied columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <random>

#include "gap/statistics.h"

namespace hongsim::gap {
namespace {

Eigen::VectorXd white(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = normal(rng);
  return x;
}

Eigen::VectorXd ar1(int n, double rho, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd x(n);
  double v = normal(rng) / std::sqrt(1 - rho * rho);  // start in the stationary distribution
  for (int i = 0; i < n; ++i) {
    v = rho * v + normal(rng);
    x[i] = v;
  }
  return x;
}

TEST(GapStatistics, FTestAtTabulatedFivePercentPoints) {
  // F_{0.95}(1, 10) = 4.9646, F_{0.95}(5, 20) = 2.7109, F_{0.95}(3, 30) = 2.9223 (tables).
  EXPECT_NEAR(f_test_p(4.9646, 1, 10), 0.05, 5e-4);
  EXPECT_NEAR(f_test_p(4.96, 1, 10), 0.05, 2e-3);
  EXPECT_NEAR(f_test_p(2.7109, 5, 20), 0.05, 5e-4);
  EXPECT_NEAR(f_test_p(2.71, 5, 20), 0.05, 2e-3);
  EXPECT_NEAR(f_test_p(2.9223, 3, 30), 0.05, 5e-4);
  // 1 % point: F_{0.99}(1, 10) = 10.044.
  EXPECT_NEAR(f_test_p(10.044, 1, 10), 0.01, 2e-4);
}

TEST(GapStatistics, FTestClosedFormWithFractionalDenominatorDof) {
  // d1 = 2: P(F > f) = (1 + 2 f / d2)^(-d2 / 2) for any real d2 > 0.
  for (double d2 : {1.0, 3.7, 10.25, 57.5, 1234.5})
    for (double f : {0.1, 0.9, 2.0, 5.0, 30.0})
      EXPECT_NEAR(f_test_p(f, 2, d2), std::pow(1 + 2 * f / d2, -d2 / 2), 1e-10) << "d2 = " << d2 << ", f = " << f;
}

TEST(GapStatistics, FTestWithFractionalDofIsAMonotoneTail) {
  for (double d1 : {1.5, 2.5, 3.3})
    for (double d2 : {4.5, 17.25, 300.7}) {
      double prev = f_test_p(0.0, d1, d2);
      EXPECT_EQ(prev, 1.0);
      for (double f = 0.05; f < 40; f *= 1.3) {
        const double p = f_test_p(f, d1, d2);
        EXPECT_GE(p, 0.0);
        EXPECT_LE(p, 1.0);
        EXPECT_LT(p, prev) << "d1 = " << d1 << ", d2 = " << d2 << ", f = " << f;
        prev = p;
      }
      if (d2 > 100) {
        EXPECT_LT(prev, 1e-3);  // the tail is heavy for small d2
      }
    }
  // Between its integer neighbours in d2 (the tail at fixed f > 1 shrinks as d2 grows).
  EXPECT_LT(f_test_p(3.0, 2, 10.5), f_test_p(3.0, 2, 10));
  EXPECT_GT(f_test_p(3.0, 2, 10.5), f_test_p(3.0, 2, 11));
}

TEST(GapStatistics, FTestTendsToChiSquareOverD1ForLargeD2) {
  for (double d1 : {1.0, 2.5, 6.0})
    for (double x : {1.0, 4.0, 9.0}) EXPECT_NEAR(f_test_p(x / d1, d1, 1e7), chi2_p(x, d1), 1e-5);
}

TEST(GapStatistics, ChiSquareAtTabulatedFivePercentPoints) {
  EXPECT_NEAR(chi2_p(3.841, 1), 0.05, 2e-4);
  EXPECT_NEAR(chi2_p(18.307, 10), 0.05, 2e-4);
  EXPECT_NEAR(chi2_p(6.635, 1), 0.01, 1e-4);
  EXPECT_NEAR(chi2_p(124.342, 100), 0.05, 5e-4);
  // k = 2: exp(-x / 2), on both sides of the series / continued-fraction switch (x = a + 1).
  for (double x : {0.01, 0.5, 1.9, 2.1, 7.0, 40.0}) EXPECT_NEAR(chi2_p(x, 2), std::exp(-x / 2), 1e-12) << x;
  EXPECT_EQ(chi2_p(0.0, 3), 1.0);
}

// The initial-positive-sequence cut sums single-lag estimates until the first negative one;
// on white noise each lag's estimate is +-1/sqrt(n), so a run of positive ones now and then
// cuts n_eff well below n (n = 1000: 10 % of series below 0.85 n, the worst of 200 at 0.54 n;
// n = 4000: 0.5 % below 0.85 n). Judged over many series, not on one.
TEST(GapStatistics, EffectiveSamplesOfWhiteNoiseIsAboutN) {
  const int n = 4000, trials = 40;
  std::vector<double> ratio;
  for (int seed = 0; seed < trials; ++seed) {
    const double ne = effective_samples(white(n, 500 + seed));
    EXPECT_LE(ne, 1.0 * n);
    ratio.push_back(ne / n);
  }
  std::sort(ratio.begin(), ratio.end());
  EXPECT_GT(ratio[trials / 2], 0.95);  // median
  EXPECT_GE(std::count_if(ratio.begin(), ratio.end(), [](double r) { return r > 0.85; }), trials - 2)
      << "worst " << ratio[0];
}

TEST(GapStatistics, EffectiveSamplesOfAr1) {
  const double rho = 0.9;
  const int n = 20000, trials = 10;
  const double expected = n * (1 - rho) / (1 + rho);  // 1053
  std::vector<double> ratio;
  for (int seed = 0; seed < trials; ++seed) {
    const double ne = effective_samples(ar1(n, rho, 11 + seed));
    EXPECT_NEAR(ne, expected, 0.3 * expected) << "seed " << 11 + seed;
    ratio.push_back(ne / expected);
  }
  std::sort(ratio.begin(), ratio.end());
  EXPECT_NEAR(ratio[trials / 2], 1.0, 0.1);  // median
  // A milder correlation, rho = 0.5: n / 3.
  const double ne = effective_samples(ar1(n, 0.5, 99));
  EXPECT_NEAR(ne, n / 3.0, 0.15 * n / 3.0);
}

TEST(GapStatistics, EffectiveSamplesIsBetweenOneAndN) {
  Eigen::VectorXd c = Eigen::VectorXd::Constant(100, 3.0);
  EXPECT_GE(effective_samples(c), 1.0);
  EXPECT_LE(effective_samples(c), 100.0);
  Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(500, 0, 1);
  EXPECT_GE(effective_samples(ramp), 1.0);
  EXPECT_LT(effective_samples(ramp), 10.0);  // a trend is one sample, not 500
}

TEST(GapStatistics, LjungBoxRejectsAr1AndAcceptsWhiteNoise) {
  const WhitenessTest coloured = ljung_box(ar1(1000, 0.9, 5), 20);
  EXPECT_EQ(coloured.lags, 20);
  EXPECT_LT(coloured.p, 1e-10);
  const WhitenessTest mild = ljung_box(ar1(1000, 0.3, 6), 20);
  EXPECT_LT(mild.p, 1e-6);
  const WhitenessTest w = ljung_box(white(1000, 7), 20);
  EXPECT_GT(w.p, 0.01);
  EXPECT_NEAR(w.p, chi2_p(w.q, 20), 1e-15);
}

TEST(GapStatistics, LjungBoxFalseAlarmRateOnWhiteNoiseIsItsLevel) {
  int rejected = 0;
  const int trials = 400;
  for (int s = 0; s < trials; ++s)
    if (ljung_box(white(500, 1000 + s), 10).p < 0.05) ++rejected;
  // 5 % of 400 = 20, binomial sd 4.4.
  EXPECT_GE(rejected, 7);
  EXPECT_LE(rejected, 35);
}

TEST(GapStatistics, EffectiveChannels) {
  const int n = 5000;
  Eigen::MatrixXd indep(n, 3);
  indep.col(0) = white(n, 21);
  indep.col(1) = white(n, 22);
  indep.col(2) = white(n, 23);
  EXPECT_NEAR(effective_channels(indep), 3.0, 0.05);

  Eigen::MatrixXd copies(n, 3);
  copies.col(0) = white(n, 24);
  copies.col(1) = copies.col(0);
  copies.col(2) = 5.0 * copies.col(0).array() + 2.0;  // scale and offset do not make it new
  EXPECT_NEAR(effective_channels(copies), 1.0, 1e-6);

  Eigen::MatrixXd two(n, 3);
  two.col(0) = white(n, 25);
  two.col(1) = white(n, 26);
  two.col(2) = -two.col(1);
  const double e2 = effective_channels(two);
  EXPECT_GT(e2, 1.5);
  EXPECT_LT(e2, 2.0);  // eigenvalues {1, 2, 0}: 9 / 5 = 1.8
  EXPECT_NEAR(e2, 1.8, 0.05);
}

}  // namespace
}  // namespace hongsim::gap
