#pragma once
// Naming the missing effect (issue 12 §3.3): forward stepwise regression of the normalised
// residual on the library entries' sensitivities, with a partial F test and the Bayesian
// information criterion both counted in effective samples (Morelli & Klein, Aircraft System
// Identification, §5.4; autocorrelation as in gap/statistics.h). An entry with several
// components (a 3-vector offset) enters as one group. Confidence per entry: its inclusion
// probability over a moving-block bootstrap of the time axis (blocks longer than the residual's
// correlation time), re-running the whole selection on each resample.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace hongsim::gap {

// Rows are weighted so that each channel counts its effective samples, not its rows: channel c's
// residual divided by its noise floor and multiplied by sqrt(n_eff_c / n_c). Under the null the
// weighted sum of squares is then floor_ss = sum_c n_eff_c, a least-squares reduction along a
// smooth direction is ~ kappa chi^2 (kappa: the channels' mutual correlation, m / m_eff), and
// the F tests have n_eff = floor_ss / kappa denominator degrees of freedom.
struct SelectionProblem {
  Eigen::VectorXd r;                     // N: stacked weighted residual
  Eigen::MatrixXd S;                     // N x P: d y_model / d theta, weighted like r (r ~ S dtheta)
  std::vector<std::vector<int>> groups;  // per entry: its columns of S
  std::vector<int> block;                // per row: bootstrap block (time block) id
  double floor_ss = 1;                   // expected sum of squares of r under the null
  double kappa = 1;                      // variance inflation of a reduction
  double reference_excess = 0;           // > 0: shares are of this excess (the first residual's)
  double n_eff() const { return floor_ss / kappa; }
};

struct SelectionStep {
  int entry;
  double f, p;          // partial F (autocorrelation-corrected) and its p-value
  double delta_bic;     // change of BIC on adding the entry (< 0 is better)
  double explained;     // share of the residual's excess over the floor this entry removes
};

struct SelectionOptions {
  double alpha = 1e-3;       // partial-F significance to enter
  // Practical significance: an entry must remove at least this share of the residual's excess
  // over the noise floor (problem.reference_excess, else the current one). With thousands of
  // effective samples a statistically significant entry can still be one that only soaks up a
  // neighbour's nonlinear misfit.
  double min_share = 0.05;
  int bootstrap = 200;       // resamples for the confidences
  int max_entries = 4;
  std::uint64_t seed = 1;
};

// The best entry to add to `chosen` on the residual problem.r (the other chosen entries'
// columns are refitted with it, linearly), or entry -1 if none passes the partial F test at
// alpha, lowers the BIC and removes min_share of the excess.
SelectionStep next_entry(const SelectionProblem& problem, const std::vector<int>& chosen, const SelectionOptions& options);

// Least-squares estimate of `entries`' columns on problem.r (P values, 0 on other columns).
Eigen::VectorXd linear_estimate(const SelectionProblem& problem, const std::vector<int>& entries);

// Linear screening of every entry on problem.r: the share of the residual's excess each explains
// alone, and the largest canonical correlation between two entries' sensitivity subspaces
// (1: indistinguishable on this data).
struct Screening {
  std::vector<double> alone;
  Eigen::MatrixXd collinearity;
};
Screening screen_entries(const SelectionProblem& problem);

// Confidence of a final model `chosen`, fitted with residual problem.r: per entry, the share of
// moving-block bootstrap resamples in which the step test keeps it - a chosen entry tested as
// the last one added (its own contribution `contribution[e]` = S_e dtheta_e put back into the
// residual), any other entry tested as a further addition.
std::vector<double> bootstrap_confidence(const SelectionProblem& problem, const std::vector<int>& chosen,
                                         const std::vector<Eigen::VectorXd>& contribution, const SelectionOptions& options);

}  // namespace hongsim::gap
