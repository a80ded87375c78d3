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
  // Optional, per component: a 1-sigma the caller knows the estimate has at least (gap: the
  // spread of its noise-floor records' estimates, which the covariance does not see). The
  // stopping rule (step_within_uncertainty) uses the larger of it and the fit's own.
  std::vector<double> sigma_floor;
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

// The 1-sigma uncertainty per component that a fit ending at Jacobian J and cost 0.5 |r|^2
// states (FitResult::sigma).
std::vector<double> fit_sigma(const Eigen::MatrixXd& J, double cost, const FitProblem& problem);

// The fit stops where the data cannot tell its next point from this one. A closed loop's cost
// is rough at small scales; Ceres's relative tolerance (1e-4) let a payload fit crawl 0.12350 ->
// 0.12353 -> 0.12356 -> 0.12359 kg, a replay round per step, against a 1-sigma of 0.0059 kg (the
// floor records' spread; the covariance alone said 0.00026): 28 rounds, a fifth of a whole gap
// run, after the answer was in.
//
// It stops once an iteration moves every component by less than kStepInSigmas of its 1-sigma
// uncertainty (an accepted step that short, or a refused trial, which moves nothing) and the
// Gauss-Newton step from there (the local linear model's own answer, within the bounds) is
// below kRemainingInSigmas. The second condition keeps a tiny step that a collapsed trust
// region forced, far from the minimum, from ending the fit.
constexpr double kStepInSigmas = 0.1;
constexpr double kRemainingInSigmas = 0.5;
bool step_within_uncertainty(const std::vector<double>& step, const std::vector<double>& gauss_newton_step,
                             const std::vector<double>& sigma);

// It also stops once a trial step shorter than 2 kRemainingInSigmas of every component's sigma
// is refused: a cost that rises from the current point to the trial, in a descent direction,
// has its minimum along that line within half the trial (a parabola's), so within
// kRemainingInSigmas. The linear model is no help there: from a forward difference on the rough
// cost, the 20 s budget case's payload fit, at its minimum after one step, kept a Gauss-Newton
// step of 0.61 sigma and refused it 3 times (each a replay round) to its iteration limit.
bool refused_trial_within_uncertainty(const std::vector<double>& trial_step, const std::vector<double>& sigma);

}  // namespace hongsim::gap
