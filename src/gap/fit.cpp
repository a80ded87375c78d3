#include "gap/fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <stdexcept>

#include "stand/parallel_jobs.h"

namespace hongsim::gap {
namespace {

// One evaluated point of the fit: its residual and, once run, its forward-difference Jacobian.
struct Point {
  std::vector<double> theta;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
};

// Replays are the cost, so each Evaluate runs its points in parallel and remembers them. A
// residual-only evaluation (Ceres's trial step) also runs the k perturbed points when that is
// free in wall time: if Ceres accepts the step it asks for the Jacobian at the same point next,
// and the answer is already there. Evaluations depend only on theta, so the cache never changes
// the solver's path.
class ReplayCost final : public ceres::CostFunction {
 public:
  ReplayCost(const FitProblem& p, std::atomic<int>& evaluations) : p_(p), evaluations_(evaluations) {
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.start.size()));
    const int k = static_cast<int>(p.start.size()), t = std::max(1, p.threads);
    auto rounds = [t](int points) { return (points + t - 1) / t; };
    speculate_ = rounds(k + 1) < 1 + rounds(k);
  }

  // Runs (or recalls) theta's residual and, if asked or free, its forward-difference Jacobian.
  // Returns nullptr if a replay failed.
  const Point* point(const std::vector<double>& theta, bool want_jacobian) const {
    const int k = static_cast<int>(theta.size());
    std::lock_guard<std::mutex> lock(mutex_);
    if (!want_jacobian) last_trial_ = theta;  // Ceres asks for a residual alone at a trial point only
    Point* cached = nullptr;
    for (auto& c : cache_)
      if (c.theta == theta) cached = &c;
    if (cached && (cached->J.cols() == k || !want_jacobian)) return cached;
    const bool with_jacobian = want_jacobian || speculate_;
    // Point 0 is theta itself (unless known); points 1..k perturb one component each (inwards
    // at a bound).
    std::vector<int> todo;
    if (!cached) todo.push_back(0);
    if (with_jacobian)
      for (int c = 1; c <= k; ++c) todo.push_back(c);
    std::vector<Eigen::VectorXd> r(k + 1);
    std::vector<double> h(k, 0.0);
    try {
      run_parallel(static_cast<int>(todo.size()), p_.threads, [&](int j) {
        const int i = todo[j];
        std::vector<double> t = theta;
        if (i > 0) {
          const int c = i - 1;
          h[c] = t[c] + p_.step[c] <= p_.hi[c] ? p_.step[c] : -p_.step[c];
          t[c] += h[c];
        }
        r[i] = p_.residual(t);
        ++evaluations_;
      });
    } catch (const std::exception& e) {
      error_ = e.what();
      return nullptr;
    }
    if (!cached) {
      if (cache_.size() >= 8) cache_.erase(cache_.begin());
      cache_.push_back({theta, r[0], Eigen::MatrixXd()});
      cached = &cache_.back();
    }
    if (with_jacobian) {
      cached->J.resize(cached->r.size(), k);
      for (int c = 0; c < k; ++c) cached->J.col(c) = (r[c + 1] - cached->r) / h[c];
      last_jacobian_ = cached->J;
    }
    return cached;
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int k = static_cast<int>(p_.start.size());
    const bool want_jacobian = jacobians && jacobians[0];
    const Point* pt = point(std::vector<double>(parameters[0], parameters[0] + k), want_jacobian);
    if (!pt) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, num_residuals()) = pt->r;
    if (want_jacobian)
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], num_residuals(), k) = pt->J;
    return true;
  }

  // theta's point if its Jacobian has been run (nullopt otherwise); never runs a replay.
  std::optional<Point> known_point(const std::vector<double>& theta) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& c : cache_)
      if (c.theta == theta && c.J.cols() == static_cast<Eigen::Index>(theta.size())) return c;
    return std::nullopt;
  }

  // The point of the last trial step (empty before the first).
  std::vector<double> last_trial() const { std::lock_guard<std::mutex> lock(mutex_); return last_trial_; }
  void set_residual_size(int n) { set_num_residuals(n); }
  const std::string& error() const { return error_; }
  Eigen::MatrixXd last_jacobian() const { std::lock_guard<std::mutex> lock(mutex_); return last_jacobian_; }

 private:
  const FitProblem& p_;
  std::atomic<int>& evaluations_;
  bool speculate_ = false;
  mutable std::mutex mutex_;
  mutable std::deque<Point> cache_;  // the last few points (a deque: references stay valid); J empty where not run
  mutable std::string error_;
  mutable Eigen::MatrixXd last_jacobian_;
  mutable std::vector<double> last_trial_;
};

// The residual's variance per unit of its floor at cost 0.5 |r|^2, with k parameters fitted
// from `rows` residuals, times the autocorrelation inflation: what scales (J'J)^-1.
double covariance_scale(double cost, int k, double rows, const FitProblem& p) {
  const double floor_ss = p.floor_ss > 0 ? p.floor_ss : rows;
  return (p.known_scale ? 1.0 : 2 * cost / std::max(1.0, floor_ss - k)) * p.kappa;
}

// Stops the solver once the data cannot tell its next point from this one (gap/fit.h:
// step_within_uncertainty, refused_trial_within_uncertainty), with sigma and the Gauss-Newton
// step from the Jacobian at the current point (run before callbacks, so in the cache).
class StopWithinUncertainty final : public ceres::IterationCallback {
 public:
  StopWithinUncertainty(const ReplayCost& cost, const FitProblem& p, const std::vector<double>& theta)
      : cost_(cost), p_(p), theta_(theta), previous_(theta) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (s.iteration == 0 || !s.step_is_valid) return ceres::SOLVER_CONTINUE;
    const std::optional<Point> here = cost_.known_point(theta_);
    const std::vector<double> step_from = previous_;
    previous_ = theta_;
    if (!here) return ceres::SOLVER_CONTINUE;
    const std::size_t k = theta_.size();
    std::vector<double> sigma = fit_sigma(here->J, 0.5 * here->r.squaredNorm(), p_);
    for (std::size_t c = 0; c < p_.sigma_floor.size() && c < k; ++c) sigma[c] = std::max(sigma[c], p_.sigma_floor[c]);
    // r(theta + d) ~ r + J d: the Gauss-Newton step -pinv(J) r, clipped to the bounds.
    const Eigen::VectorXd gn = -here->J.completeOrthogonalDecomposition().solve(here->r);
    std::vector<double> step(k, 0.0), gauss_newton(k), trial(k, 0.0);
    const std::vector<double> trial_point = cost_.last_trial();
    for (std::size_t c = 0; c < k; ++c) {
      if (s.step_is_successful) step[c] = theta_[c] - step_from[c];  // a refused trial moves nothing
      gauss_newton[c] = std::clamp(theta_[c] + gn[static_cast<Eigen::Index>(c)], p_.lo[c], p_.hi[c]) - theta_[c];
      if (trial_point.size() == k) trial[c] = trial_point[c] - theta_[c];
    }
    auto sigmas = [](double x) { return std::to_string(x).substr(0, 4) + " of every parameter's 1-sigma uncertainty"; };
    if (step_within_uncertainty(step, gauss_newton, sigma)) {
      reason_ = s.step_is_successful ? "the last step moved every parameter by less than " + sigmas(kStepInSigmas) +
                                           ", and the linear model puts the minimum within " + sigmas(kRemainingInSigmas)
                                     : "a trial step was refused where the linear model puts the minimum within " + sigmas(kRemainingInSigmas);
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (!s.step_is_successful && refused_trial_within_uncertainty(trial, sigma)) {
      reason_ = "a trial step within " + sigmas(2 * kRemainingInSigmas) + " was refused: along it the minimum lies within " +
                sigmas(kRemainingInSigmas);
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  const std::string& reason() const { return reason_; }

 private:
  const ReplayCost& cost_;
  const FitProblem& p_;
  const std::vector<double>& theta_;  // the solver's parameter block, updated every iteration
  std::vector<double> previous_;
  std::string reason_;
};

}  // namespace

std::vector<double> fit_sigma(const Eigen::MatrixXd& J, double cost, const FitProblem& p) {
  const Eigen::MatrixXd cov = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse() *
                              covariance_scale(cost, static_cast<int>(J.cols()), static_cast<double>(J.rows()), p);
  std::vector<double> sigma(static_cast<std::size_t>(J.cols()));
  for (Eigen::Index c = 0; c < J.cols(); ++c) sigma[static_cast<std::size_t>(c)] = std::sqrt(std::max(0.0, cov(c, c)));
  return sigma;
}

bool step_within_uncertainty(const std::vector<double>& step, const std::vector<double>& gauss_newton_step,
                             const std::vector<double>& sigma) {
  for (std::size_t c = 0; c < step.size(); ++c)
    if (!(std::fabs(step[c]) < kStepInSigmas * sigma.at(c)) || !(std::fabs(gauss_newton_step.at(c)) < kRemainingInSigmas * sigma.at(c)))
      return false;
  return !step.empty();
}

bool refused_trial_within_uncertainty(const std::vector<double>& trial_step, const std::vector<double>& sigma) {
  for (std::size_t c = 0; c < trial_step.size(); ++c)
    if (!(std::fabs(trial_step[c]) < 2 * kRemainingInSigmas * sigma.at(c))) return false;
  return !trial_step.empty();
}

FitResult fit_parameters(const FitProblem& p) {
  const int k = static_cast<int>(p.start.size());
  FitResult out;
  std::atomic<int> evaluations{0};
  auto owned_cost = std::make_unique<ReplayCost>(p, evaluations);
  // The start with its Jacobian, Ceres's first request, run before the problem exists: its size
  // is the residual's.
  const Point* start = owned_cost->point(p.start, true);
  if (!start) throw std::runtime_error(owned_cost->error());
  const Eigen::VectorXd r0 = start->r;
  owned_cost->set_residual_size(static_cast<int>(r0.size()));
  out.cost_start = 0.5 * r0.squaredNorm();
  std::vector<double> theta = p.start;
  ceres::Problem problem;
  ReplayCost* cost = owned_cost.release();  // owned by the problem
  problem.AddResidualBlock(cost, nullptr, theta.data());
  for (int c = 0; c < k; ++c) {
    problem.SetParameterLowerBound(theta.data(), c, p.lo[c]);
    problem.SetParameterUpperBound(theta.data(), c, p.hi[c]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = p.max_iterations;
  options.function_tolerance = 1e-4;
  options.parameter_tolerance = 1e-4;
  options.num_threads = 1;  // the replays inside an evaluation are what runs in parallel
  // No projected line search on the bounded problem: it asks for the gradient (k + 1 replays) at
  // every trial length and, on a cost as rugged as a replay's, backtracks a refused step down to
  // nothing (a 1-parameter fit: 22 replays for 2 steps). The trust region already refuses and
  // shrinks; Plus() keeps the step inside the bounds.
  options.max_num_line_search_step_size_iterations = 0;
  options.logging_type = ceres::SILENT;
  StopWithinUncertainty stop(*cost, p, theta);
  options.callbacks.push_back(&stop);
  options.update_state_every_iteration = true;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.theta = theta;
  out.cost_final = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE || summary.termination_type == ceres::USER_SUCCESS;
  out.message = summary.termination_type == ceres::USER_SUCCESS ? stop.reason() : summary.message;

  // Covariance at the estimate: Ceres's (J'J)^-1 (one more Jacobian evaluation), else the
  // pseudo-inverse from the last Jacobian the solver saw.
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(k, k);
  ceres::Covariance::Options copt;
  copt.algorithm_type = ceres::DENSE_SVD;
  copt.null_space_rank = -1;
  ceres::Covariance covariance(copt);
  std::vector<std::pair<const double*, const double*>> blocks{{theta.data(), theta.data()}};
  if (covariance.Compute(blocks, &problem)) {
    covariance.GetCovarianceBlock(theta.data(), theta.data(), cov.data());
  } else {
    const Eigen::MatrixXd J = cost->last_jacobian();
    if (J.rows() > 0) cov = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
  }
  out.covariance = cov * covariance_scale(out.cost_final, k, static_cast<double>(r0.size()), p);
  out.sigma.resize(k);
  for (int c = 0; c < k; ++c) out.sigma[c] = std::sqrt(std::max(0.0, out.covariance(c, c)));
  out.evaluations = evaluations;
  return out;
}

}  // namespace hongsim::gap
