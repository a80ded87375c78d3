// Wind fields: gust schedules (steps, ramps), seeded Dryden turbulence, and their sum.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "sim/composite_wind.h"
#include "sim/fan_wind.h"
#include "sim/gust_wind.h"

namespace hongsim {
namespace {

TEST(SimWind, GustStepsAndRamps) {
  Gust step;
  step.t_start_s = 1.0;
  step.velocity_W = {2, 0, 0};
  Gust ramp;
  ramp.t_start_s = 2.0;
  ramp.rise_s = 1.0;
  ramp.hold_s = 2.0;
  ramp.fall_s = 0.5;
  ramp.velocity_W = {0, -1, 0.5};
  GustWind wind({step, ramp});
  const double p[3] = {0, 0, 0};
  double v[3];
  wind.velocity_W(p, 0.99, v);
  EXPECT_EQ(v[0], 0.0);
  wind.velocity_W(p, 1.0, v);
  EXPECT_EQ(v[0], 2.0);  // a step holds for ever by default
  wind.velocity_W(p, 2.5, v);
  EXPECT_NEAR(v[1], -0.5, 1e-12);
  EXPECT_NEAR(v[2], 0.25, 1e-12);
  wind.velocity_W(p, 4.0, v);
  EXPECT_NEAR(v[1], -1.0, 1e-12);
  wind.velocity_W(p, 5.25, v);
  EXPECT_NEAR(v[1], -0.5, 1e-12);
  wind.velocity_W(p, 6.0, v);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_EQ(v[0], 2.0);
  Gust bad;
  bad.rise_s = -1;
  EXPECT_THROW(GustWind({bad}), std::runtime_error);
}

TEST(SimWind, DrydenTurbulenceIsSeededAndHasItsVarianceAndCorrelation) {
  DrydenParams p;
  p.sigma_m_s = {0.8, 0.5, 0.3};
  p.scale_length_m = {4, 4, 2};
  p.convection_speed_m_s = 2.0;
  p.duration_s = 2000;
  p.sample_dt_s = 0.01;
  p.seed = 42;
  const DrydenTurbulence a(p), b(p);
  DrydenParams q = p;
  q.seed = 43;
  const DrydenTurbulence c(q);
  EXPECT_EQ(a.samples(0), b.samples(0));  // bit-identical for a seed
  EXPECT_NE(a.samples(0), c.samples(0));
  for (int i = 0; i < 3; ++i) {
    const auto& s = a.samples(i);
    const double mean = std::accumulate(s.begin(), s.end(), 0.0) / s.size();
    double var = 0;
    for (double x : s) var += (x - mean) * (x - mean);
    var /= s.size();
    // 2000 s at correlation times of 1-2 s: ~1000 independent samples, a few % scatter.
    EXPECT_NEAR(std::sqrt(var), p.sigma_m_s[i], 0.1 * p.sigma_m_s[i]) << "component " << i;
    EXPECT_NEAR(mean, 0.0, 0.15 * p.sigma_m_s[i]);
  }
  // Longitudinal: autocorrelation exp(-V tau / L), at tau = L/V = 2 s: 1/e.
  const auto& u = a.samples(0);
  const int lag = static_cast<int>(std::lround(p.scale_length_m[0] / p.convection_speed_m_s / p.sample_dt_s));
  double r0 = 0, r1 = 0;
  for (std::size_t k = 0; k + lag < u.size(); ++k) {
    r0 += u[k] * u[k];
    r1 += u[k] * u[k + lag];
  }
  EXPECT_NEAR(r1 / r0, std::exp(-1.0), 0.08);
  // Linear interpolation between samples; the last sample holds.
  const double pt[3] = {0, 0, 0};
  double v[3];
  a.velocity_W(pt, 0.005, v);
  EXPECT_NEAR(v[0], 0.5 * (u[0] + u[1]), 1e-12);
  a.velocity_W(pt, 1e6, v);
  EXPECT_EQ(v[0], u.back());
}

TEST(SimWind, CompositeWindSumsItsFields) {
  auto uniform = std::make_shared<UniformWind>(std::array<double, 3>{1, 2, 3});
  Gust g;
  g.velocity_W = {0.5, 0, 0};
  auto gust = std::make_shared<GustWind>(std::vector<Gust>{g});
  auto fan = std::make_shared<FanWind>(std::vector<FanJet>{calibrated_fan_jet({0, 0, 0}, {0, 0, 1})});
  CompositeWind wind({uniform, gust, fan});
  EXPECT_EQ(wind.size(), 3u);
  const double p[3] = {0, 0, 1.0};
  double v[3];
  wind.velocity_W(p, 1.0, v);
  EXPECT_NEAR(v[0], 1.5, 1e-12);
  EXPECT_NEAR(v[1], 2.0, 1e-12);
  EXPECT_NEAR(v[2], 3.0 + 4.5, 1e-9);
  EXPECT_THROW(wind.add(nullptr), std::runtime_error);
}

}  // namespace
}  // namespace hongsim
