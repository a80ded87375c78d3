#pragma once
// Adding the named effects (issue 12 §3.4): their parameters fitted by bounded nonlinear least
// squares with the simulator in the loop (Ceres, Levenberg-Marquardt). Each residual
// evaluation is a replay of the measured experiment; the Jacobian is forward differences of
// replays, run in parallel. Uncertainty: Ceres's covariance of the estimate, scaled by the
// residual variance and by the autocorrelation inflation N / N_eff (a Jacobian-based
// covariance assumes white residuals).
#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace hongsim::gap {

// theta -> normalised residual (length fixed); throws std::runtime_error if the replay fails.
using ResidualFunction = std::function<Eigen::VectorXd(const std::vector<double>& theta)>;

struct FitProblem {
  std::vector<double> start, lo, hi;  // per component
  std::vector<double> step;           // forward-difference step per component (> 0)
  ResidualFunction residual;
  double kappa = 1;                   // variance inflation of the residual (gap/selection.h)
  double floor_ss = 0;                // its expected sum of squares when the model is right
  // The residual is in units of its own known standard deviation (measured metrics): the
  // covariance is (J'J)^-1 as it stands, not rescaled by the fit's residual variance.
  bool known_scale = false;
  int threads = 2;
  int max_iterations = 8;
};

struct FitResult {
  std::vector<double> theta, sigma;   // estimate and its 1-sigma uncertainty per component
  Eigen::MatrixXd covariance;
  double cost_start = 0, cost_final = 0;  // 0.5 |r|^2
  int iterations = 0, evaluations = 0;    // replays run
  bool converged = false;
  std::string message;                // Ceres's termination report
};

FitResult fit_parameters(const FitProblem& problem);

}  // namespace hongsim::gap
