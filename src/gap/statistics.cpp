#include "gap/statistics.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace hongsim::gap {
namespace {

// Continued fraction of the regularised incomplete beta function (modified Lentz).
double beta_cf(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-14;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::fabs(d) < kTiny ? kTiny : d);
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + aa * d; d = 1 / (std::fabs(d) < kTiny ? kTiny : d);
    c = 1 + aa / c; if (std::fabs(c) < kTiny) c = kTiny;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + aa * d; d = 1 / (std::fabs(d) < kTiny ? kTiny : d);
    c = 1 + aa / c; if (std::fabs(c) < kTiny) c = kTiny;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < kEps) break;
  }
  return h;
}

// I_x(a, b).
double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1) / (a + b + 2)) return std::exp(ln_front) * beta_cf(a, b, x) / a;
  return 1 - std::exp(ln_front) * beta_cf(b, a, 1 - x) / b;
}

// Regularised upper incomplete gamma Q(a, x).
double upper_gamma(double a, double x) {
  if (x <= 0) return 1;
  if (x < a + 1) {  // series for P
    double sum = 1 / a, term = sum;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * 1e-15) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
  }
  constexpr double kTiny = 1e-300;  // continued fraction for Q
  double b = x + 1 - a, c = 1 / kTiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b; if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c; if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

Eigen::VectorXd autocorrelation(const Eigen::Ref<const Eigen::VectorXd>& x, int max_lag) {
  const Eigen::VectorXd y = x.array() - x.mean();
  const double c0 = y.squaredNorm();
  Eigen::VectorXd rho = Eigen::VectorXd::Zero(max_lag + 1);
  if (c0 <= 0) return rho;
  const Eigen::Index n = y.size();
  for (int k = 0; k <= max_lag && k < n; ++k) rho[k] = y.head(n - k).dot(y.tail(n - k)) / c0;
  return rho;
}

}  // namespace

double effective_samples(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Index n = x.size();
  if (n < 4) return static_cast<double>(std::max<Eigen::Index>(n, 1));
  const Eigen::VectorXd rho = autocorrelation(x, static_cast<int>(n / 4));
  double sum = 0;
  for (Eigen::Index k = 1; k < rho.size(); ++k) {
    if (rho[k] <= 0) break;
    sum += rho[k];
  }
  return std::clamp(n / (1 + 2 * sum), 1.0, static_cast<double>(n));
}

WhitenessTest ljung_box(const Eigen::Ref<const Eigen::VectorXd>& x, int lags) {
  const double n = static_cast<double>(x.size());
  lags = std::max(1, std::min<int>(lags, static_cast<int>(x.size()) - 2));
  const Eigen::VectorXd rho = autocorrelation(x, lags);
  double q = 0;
  for (int k = 1; k <= lags; ++k) q += rho[k] * rho[k] / (n - k);
  q *= n * (n + 2);
  return {q, chi2_p(q, lags), lags};
}

double f_test_p(double f, double d1, double d2) {
  if (!(f > 0)) return 1.0;
  return incomplete_beta(d2 / 2, d1 / 2, d2 / (d2 + d1 * f));
}

double chi2_p(double x, double k) { return upper_gamma(k / 2, x / 2); }

double effective_channels(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows(), m = x.cols();
  if (n < 2 || m == 0) return 1.0;
  Eigen::MatrixXd z = x.rowwise() - x.colwise().mean();
  for (Eigen::Index c = 0; c < m; ++c) {
    const double s = z.col(c).norm();
    z.col(c) = s > 0 ? Eigen::VectorXd(z.col(c) / s) : Eigen::VectorXd::Zero(n);
  }
  const Eigen::MatrixXd corr = z.transpose() * z;
  const Eigen::VectorXd l = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(corr).eigenvalues().cwiseMax(0.0);
  const double s2 = l.squaredNorm();
  return s2 > 0 ? std::max(1.0, l.sum() * l.sum() / s2) : 1.0;
}

}  // namespace hongsim::gap
