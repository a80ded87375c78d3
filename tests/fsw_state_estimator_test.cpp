// The estimator stand-in (fsw/state_estimator.h): its velocity error is the coloured noise of
// EKF2's output predictor, not white.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsw/state_estimator.h"

namespace hongsim {
namespace {

// Velocity errors of a vehicle at rest, one per mocap tick, axis x.
std::vector<double> velocity_errors(const EstimatorParams& p, int n, std::uint64_t seed) {
  StateEstimator est(p, seed);
  est.reset(seed);
  std::vector<double> e;
  const Eigen::Vector3d zero(0, 0, 0);
  const Eigen::Quaterniond level(1, 0, 0, 0);
  for (int k = 0; k <= n; ++k) {
    const double t = k / p.mocap_rate_hz;
    est.record_truth(t, zero, zero, level);
    est.update(t);
    e.push_back(est.state().v_N.x());
  }
  return e;
}

TEST(StateEstimator, VelocityErrorIsGaussMarkovWithTheEkfOutputTimeConstant) {
  EstimatorParams p;
  p.velocity_noise_tau_s = 0.25;  // EKF2_TAU_VEL
  const std::vector<double> e = velocity_errors(p, 200000, 3);  // 2000 s at 100 Hz
  double m = 0, s2 = 0, c1 = 0;
  for (double x : e) m += x;
  m /= e.size();
  for (std::size_t i = 0; i < e.size(); ++i) {
    s2 += (e[i] - m) * (e[i] - m);
    if (i > 0) c1 += (e[i] - m) * (e[i - 1] - m);
  }
  const double sd = std::sqrt(s2 / e.size()), rho = c1 / s2;
  EXPECT_NEAR(sd, p.velocity_noise_m_s, 0.05 * p.velocity_noise_m_s);
  // Lag-one correlation exp(-dt / tau) = 0.961 (white: 0).
  EXPECT_NEAR(rho, std::exp(-1.0 / (p.mocap_rate_hz * p.velocity_noise_tau_s)), 0.005);
  EXPECT_NEAR(m, 0.0, 0.003);
}

TEST(StateEstimator, WhiteByDefaultAndTheSameForTheSameSeed) {
  EstimatorParams p;
  const std::vector<double> e = velocity_errors(p, 20000, 5);
  double s2 = 0, c1 = 0;
  for (std::size_t i = 1; i < e.size(); ++i) {
    s2 += e[i] * e[i];
    c1 += e[i] * e[i - 1];
  }
  EXPECT_NEAR(c1 / s2, 0.0, 0.03);
  EXPECT_EQ(velocity_errors(EstimatorParams{}, 1000, 9), velocity_errors(EstimatorParams{}, 1000, 9));
}

}  // namespace
}  // namespace hongsim
