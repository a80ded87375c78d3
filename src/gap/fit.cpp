#include "gap/fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <atomic>
#include <mutex>

#include "stand/parallel_jobs.h"

namespace hongsim::gap {
namespace {

class ReplayCost final : public ceres::CostFunction {
 public:
  ReplayCost(const FitProblem& p, int n_residuals, std::atomic<int>& evaluations)
      : p_(p), evaluations_(evaluations) {
    set_num_residuals(n_residuals);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.start.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int k = static_cast<int>(p_.start.size());
    const std::vector<double> theta(parameters[0], parameters[0] + k);
    const bool want_jacobian = jacobians && jacobians[0];
    // The solver's last Jacobian is usually at its final point, where the covariance asks again.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (theta == last_theta_ && last_jacobian_.rows() == num_residuals()) {
        Eigen::Map<Eigen::VectorXd>(residuals, num_residuals()) = last_r_;
        if (want_jacobian)
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], num_residuals(), k) =
              last_jacobian_;
        return true;
      }
    }
    // Point 0 is theta itself; points 1..k perturb one component each (inwards at a bound).
    const int n_points = want_jacobian ? k + 1 : 1;
    std::vector<Eigen::VectorXd> r(n_points);
    std::vector<double> h(k, 0.0);
    std::atomic<bool> failed{false};
    try {
      run_parallel(n_points, p_.threads, [&](int i) {
        std::vector<double> t = theta;
        if (i > 0) {
          const int c = i - 1;
          h[c] = t[c] + p_.step[c] <= p_.hi[c] ? p_.step[c] : -p_.step[c];
          t[c] += h[c];
        }
        r[i] = p_.residual(t);
        ++evaluations_;
      });
    } catch (const std::exception&) {
      failed = true;
    }
    if (failed) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, num_residuals()) = r[0];
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobians[0], num_residuals(), k);
      for (int c = 0; c < k; ++c) J.col(c) = (r[c + 1] - r[0]) / h[c];
      std::lock_guard<std::mutex> lock(mutex_);
      last_jacobian_ = J;
      last_theta_ = theta;
      last_r_ = r[0];
    }
    return true;
  }

  Eigen::MatrixXd last_jacobian() const { std::lock_guard<std::mutex> lock(mutex_); return last_jacobian_; }

 private:
  const FitProblem& p_;
  std::atomic<int>& evaluations_;
  mutable std::mutex mutex_;
  mutable Eigen::MatrixXd last_jacobian_;
  mutable std::vector<double> last_theta_;
  mutable Eigen::VectorXd last_r_;
};

}  // namespace

FitResult fit_parameters(const FitProblem& p) {
  const int k = static_cast<int>(p.start.size());
  FitResult out;
  std::atomic<int> evaluations{0};
  const Eigen::VectorXd r0 = p.residual(p.start);
  ++evaluations;
  out.cost_start = 0.5 * r0.squaredNorm();
  std::vector<double> theta = p.start;
  ceres::Problem problem;
  auto* cost = new ReplayCost(p, static_cast<int>(r0.size()), evaluations);  // owned by the problem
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
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.theta = theta;
  out.cost_final = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.message = summary.message;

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
  const double n = static_cast<double>(r0.size());
  const double floor_ss = p.floor_ss > 0 ? p.floor_ss : n;
  const double variance = 2 * out.cost_final / std::max(1.0, floor_ss - k);  // per unit floor
  out.covariance = cov * variance * p.kappa;
  out.sigma.resize(k);
  for (int c = 0; c < k; ++c) out.sigma[c] = std::sqrt(std::max(0.0, out.covariance(c, c)));
  out.evaluations = evaluations;
  return out;
}

}  // namespace hongsim::gap
