// The simulator-in-the-loop fit (src/gap/fit.h) on residual functions whose answer is known:
// a linear model with white noise gives the least-squares estimate (to 1 % of its sigma) and its textbook covariance
// sigma^2 (A'A)^-1; a bound holds; the speculative Jacobian (run beside a trial step when the
// threads are idle) changes the replays run, never the solver's path; a failing replay at the
// start is an error with the replay's message; the stopping rule uses the reported sigma; a fit
// on a rough cost runs one replay round per iteration.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>

#include "gap/fit.h"

namespace hongsim::gap {
namespace {

struct LinearCase {
  Eigen::MatrixXd A;
  Eigen::VectorXd y;
};

LinearCase linear_case(int rows, const Eigen::VectorXd& truth, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  LinearCase c{Eigen::MatrixXd(rows, truth.size()), Eigen::VectorXd(rows)};
  for (int i = 0; i < rows; ++i) {
    const double t = i / 100.0;
    for (int j = 0; j < truth.size(); ++j) c.A(i, j) = std::sin((j + 1) * 0.7 * t + j);
  }
  for (int i = 0; i < rows; ++i) c.y[i] = noise * n(rng);
  c.y += c.A * truth;
  return c;
}

FitProblem problem_for(const LinearCase& c, std::atomic<int>* calls, int threads) {
  FitProblem p;
  const int k = static_cast<int>(c.A.cols());
  p.start.assign(k, 0.0);
  p.lo.assign(k, -10.0);
  p.hi.assign(k, 10.0);
  p.step.assign(k, 0.01);
  p.threads = threads;
  p.max_iterations = 20;
  p.floor_ss = static_cast<double>(c.A.rows());  // unit noise: the floor is one per row
  p.residual = [&c, calls](const std::vector<double>& theta) {
    ++*calls;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
    return Eigen::VectorXd(c.y - c.A * x);
  };
  return p;
}

TEST(GapFit, LinearModelGivesLeastSquaresAndItsCovariance) {
  const Eigen::Vector3d truth(0.8, -1.5, 2.0);
  const LinearCase c = linear_case(2000, truth, 1.0, 5);
  std::atomic<int> calls{0};
  const FitResult f = fit_parameters(problem_for(c, &calls, 2));
  const Eigen::VectorXd ls = c.A.colPivHouseholderQr().solve(c.y);
  const Eigen::VectorXd resid = c.y - c.A * ls;
  const Eigen::MatrixXd cov = (c.A.transpose() * c.A).inverse() * resid.squaredNorm() / (2000 - 3);
  for (int j = 0; j < 3; ++j) {
    // The solver stops on its tolerances (1e-4 relative), far inside the estimate's own spread.
    EXPECT_NEAR(f.theta[j], ls[j], 0.01 * std::sqrt(cov(j, j))) << j;
    EXPECT_NEAR(f.sigma[j], std::sqrt(cov(j, j)), 0.01 * std::sqrt(cov(j, j))) << j;
  }
  EXPECT_EQ(f.evaluations, calls.load());
  EXPECT_LT(f.cost_final, f.cost_start);
}

TEST(GapFit, BoundHoldsWhereTheOptimumLiesOutside) {
  const LinearCase c = linear_case(500, Eigen::VectorXd::Constant(1, 3.0), 0.1, 6);
  std::atomic<int> calls{0};
  FitProblem p = problem_for(c, &calls, 2);
  p.hi = {2.0};
  const FitResult f = fit_parameters(p);
  EXPECT_LE(f.theta[0], 2.0);
  EXPECT_NEAR(f.theta[0], 2.0, 1e-6);
}

// A nonlinear residual (a saturation, as an elevon running out of authority) so the solver takes
// several steps, some of them refused: one thread (no speculation) and two (speculative
// Jacobians) must follow the same path bit for bit.
TEST(GapFit, SpeculativeJacobianNeverChangesThePath) {
  const int rows = 400;
  Eigen::VectorXd t(rows), y(rows);
  for (int i = 0; i < rows; ++i) {
    t[i] = i / 100.0;
    y[i] = std::tanh(1.7 * std::sin(t[i])) + 0.3 * std::cos(0.4 * t[i]);
  }
  auto make = [&](int threads, std::atomic<int>* calls) {
    FitProblem p;
    p.start = {0.2, 1.0};
    p.lo = {0.0, -2.0};
    p.hi = {5.0, 2.0};
    p.step = {0.01, 0.01};
    p.threads = threads;
    p.max_iterations = 30;
    p.residual = [&, calls](const std::vector<double>& th) {
      ++*calls;
      Eigen::VectorXd r(rows);
      for (int i = 0; i < rows; ++i) r[i] = y[i] - std::tanh(th[0] * std::sin(t[i])) - th[1] * std::cos(0.4 * t[i]);
      return r;
    };
    return p;
  };
  std::atomic<int> calls1{0}, calls2{0};
  const FitResult one = fit_parameters(make(1, &calls1));
  const FitResult two = fit_parameters(make(2, &calls2));
  ASSERT_EQ(one.theta.size(), 2u);
  EXPECT_EQ(one.theta, two.theta);
  EXPECT_EQ(one.iterations, two.iterations);
  EXPECT_NEAR(one.theta[0], 1.7, 1e-4);
  EXPECT_NEAR(one.theta[1], 0.3, 1e-4);
  EXPECT_EQ(one.evaluations, calls1.load());
  EXPECT_EQ(two.evaluations, calls2.load());
}

// The uncertainty the stopping rule compares a step with is the one the fit reports: on the
// linear case, fit_sigma of the Jacobian A and the final cost equals FitResult::sigma. A step
// stops the fit only if every component is below kStepInSigmas of its sigma and the linear
// model's remaining step below kRemainingInSigmas, and never where the residual is explained
// exactly (sigma 0); a refused trial only if shorter than 2 kRemainingInSigmas of every sigma.
TEST(GapFit, TheStoppingRuleUsesTheReportedUncertainty) {
  const Eigen::Vector3d truth(0.8, -1.5, 2.0);
  const LinearCase c = linear_case(2000, truth, 1.0, 5);
  std::atomic<int> calls{0};
  const FitProblem p = problem_for(c, &calls, 2);
  const FitResult f = fit_parameters(p);
  const std::vector<double> sigma = fit_sigma(-c.A, f.cost_final, p);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(sigma[j], f.sigma[j], 1e-9 * f.sigma[j]) << j;
  const double s = kStepInSigmas, g = kRemainingInSigmas;
  const std::vector<double> near{0.9 * g * sigma[0], 0.0, -0.9 * g * sigma[2]};
  EXPECT_TRUE(step_within_uncertainty({0.9 * s * sigma[0], -0.9 * s * sigma[1], 0.0}, near, sigma));
  EXPECT_FALSE(step_within_uncertainty({0.9 * s * sigma[0], -1.1 * s * sigma[1], 0.0}, near, sigma));
  // A tiny step with the minimum still far (a collapsed trust region) does not stop the fit.
  EXPECT_FALSE(step_within_uncertainty({0.0, 0.0, 0.0}, {0.0, 1.1 * g * sigma[1], 0.0}, sigma));
  EXPECT_FALSE(step_within_uncertainty({1e-12}, {0.0}, {0.0}));
  EXPECT_FALSE(step_within_uncertainty({}, {}, {}));
  // A refused trial ends the fit only if it was within 2 kRemainingInSigmas of every sigma.
  EXPECT_TRUE(refused_trial_within_uncertainty({1.9 * g * sigma[0], 0.0, -1.9 * g * sigma[2]}, sigma));
  EXPECT_FALSE(refused_trial_within_uncertainty({1.9 * g * sigma[0], 2.1 * g * sigma[1], 0.0}, sigma));
  EXPECT_FALSE(refused_trial_within_uncertainty({}, {}));
}

// A replay's cost is rough at small scales (a closed loop: every change moves the whole
// trajectory). On such a cost a bounded fit costs one replay round per iteration: the trust
// region refuses a bad trial and shrinks; no line search asks for gradients along it (Ceres's
// projected line search cost a 1-parameter gap fit 22 replays for 2 steps).
TEST(GapFit, ABoundedFitOnARoughCostRunsOneReplayRoundPerIteration) {
  const int rows = 300;
  std::atomic<int> calls{0};
  FitProblem p;
  p.start = {0.2};
  p.lo = {0.0};
  p.hi = {1.0};
  p.step = {0.02};
  p.threads = 2;  // a trial point and its perturbed point run side by side: 2 replays a round
  p.max_iterations = 12;
  p.floor_ss = rows;
  p.residual = [&calls, rows](const std::vector<double>& th) {
    ++calls;
    Eigen::VectorXd r(rows);
    for (int i = 0; i < rows; ++i)
      r[i] = 3.0 * (th[0] - 0.62) * std::sin(0.05 * i) + 0.01 * std::sin(400.0 * th[0] + i);
    return r;
  };
  const FitResult f = fit_parameters(p);
  EXPECT_LT(f.cost_final, f.cost_start);
  EXPECT_NEAR(f.theta[0], 0.62, 0.05);
  EXPECT_EQ(f.evaluations, calls.load());
  // Ceres counts the iterations it reports; the last trial, the one that meets a tolerance, is
  // not among them: a round more.
  EXPECT_LE(f.evaluations, 2 * (f.iterations + 1)) << f.message;
  EXPECT_TRUE(f.converged) << f.message;  // a refused trial within the noise ends it (step_within_uncertainty)
}

TEST(GapFit, FailingReplayAtTheStartIsAnErrorWithItsMessage) {
  FitProblem p;
  p.start = {0.5};
  p.lo = {0};
  p.hi = {1};
  p.step = {0.01};
  p.residual = [](const std::vector<double>&) -> Eigen::VectorXd { throw std::runtime_error("replay diverged at t = 1.2 s"); };
  try {
    fit_parameters(p);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("replay diverged at t = 1.2 s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hongsim::gap
