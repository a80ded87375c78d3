#pragma once
// The statistics the gap workflow decides with. Residuals of a closed-loop flight are strongly
// autocorrelated (a trim error lasts seconds), so every test counts effective samples, not rows.
#include <Eigen/Core>

#include <vector>

namespace hongsim::gap {

// Bartlett's effective sample size of a series: n / (1 + 2 sum_k rho_k), the sum over lags
// until the autocorrelation first drops below zero (Priestley 1981 §5.3.2; the "initial
// positive sequence" cut). Between 1 and n.
double effective_samples(const Eigen::Ref<const Eigen::VectorXd>& x);

// Ljung-Box Q over `lags` lags and its p-value (chi-square with `lags` degrees of freedom):
// a small p says the series is not white.
struct WhitenessTest { double q, p; int lags; };
WhitenessTest ljung_box(const Eigen::Ref<const Eigen::VectorXd>& x, int lags);

// Upper tail P(F > f) of Fisher's F with (d1, d2) degrees of freedom (d1, d2 may be fractional).
double f_test_p(double f, double d1, double d2);
// Upper tail of chi-square with k degrees of freedom.
double chi2_p(double x, double k);

// Effective number of independent channels: the participation ratio (sum l)^2 / sum l^2 of the
// eigenvalues of the channels' correlation matrix (columns of `x`).
double effective_channels(const Eigen::MatrixXd& x);

}  // namespace hongsim::gap
