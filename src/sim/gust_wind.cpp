#include "sim/gust_wind.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hongsim {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a tiny, fully specified generator, so a seed gives
// the same turbulence on every platform and standard library.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform_open() {  // (0, 1)
    return (static_cast<double>(next() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  double normal() {  // Box-Muller, one value per call (the second is dropped: simple, exact)
    const double u1 = uniform_open(), u2 = uniform_open();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t s_;
};

}  // namespace

double gust_envelope(const Gust& g, double t) {
  const double t1 = g.t_start_s + g.rise_s;  // end of rise
  if (t < g.t_start_s) return 0.0;
  if (t < t1) return (t - g.t_start_s) / g.rise_s;
  if (!std::isfinite(g.hold_s)) return 1.0;
  const double t2 = t1 + g.hold_s;  // start of fall
  if (t < t2) return 1.0;
  if (t < t2 + g.fall_s) return 1.0 - (t - t2) / g.fall_s;
  return 0.0;
}

GustWind::GustWind(std::vector<Gust> gusts) {
  for (const auto& g : gusts) add(g);
}

void GustWind::add(const Gust& g) {
  if (!(g.rise_s >= 0) || !(g.fall_s >= 0) || !(g.hold_s >= 0) || !std::isfinite(g.t_start_s)) {
    std::ostringstream os;
    os << "gust " << gusts_.size() << ": t_start_s must be finite and rise_s, hold_s, fall_s >= 0";
    throw std::runtime_error(os.str());
  }
  gusts_.push_back(g);
}

void GustWind::velocity_W(const double*, double t, double v_W[3]) const {
  v_W[0] = v_W[1] = v_W[2] = 0.0;
  for (const Gust& g : gusts_) {
    const double e = gust_envelope(g, t);
    for (int i = 0; i < 3; ++i) v_W[i] += e * g.velocity_W[i];
  }
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& p) : p_(p) {
  auto fail = [](const std::string& what) { throw std::runtime_error("Dryden turbulence: " + what); };
  if (!(p.convection_speed_m_s > 0)) fail("convection_speed_m_s must be > 0");
  if (!(p.sample_dt_s > 0) || !(p.duration_s > 0)) fail("sample_dt_s and duration_s must be > 0");
  if (p.duration_s / p.sample_dt_s > 5e7) fail("duration_s / sample_dt_s exceeds 5e7 samples");
  for (int i = 0; i < 3; ++i)
    if (!(p.sigma_m_s[i] >= 0) || !(p.scale_length_m[i] > 0))
      fail("sigma_m_s must be >= 0 and scale_length_m > 0");
  const std::size_t n = static_cast<std::size_t>(std::ceil(p.duration_s / p.sample_dt_s)) + 2;
  SplitMix64 rng(p.seed);
  for (int i = 0; i < 3; ++i) {
    std::vector<double>& s = series_[i];
    s.resize(n);
    const double a = std::exp(-p.convection_speed_m_s * p.sample_dt_s / p.scale_length_m[i]);
    const double b = 1.0 - a;
    if (i == 0) {
      // Longitudinal: H(s) = sigma sqrt(2L/(pi V)) / (1 + (L/V) s); exact discrete AR(1)
      // with autocorrelation exp(-V tau / L) and variance sigma^2.
      double x = p.sigma_m_s[i] * rng.normal();
      for (std::size_t k = 0; k < n; ++k) {
        s[k] = x;
        x = a * x + p.sigma_m_s[i] * std::sqrt(1.0 - a * a) * rng.normal();
      }
    } else {
      // Lateral/vertical: H(s) ∝ (1 + sqrt3 T s) / (1 + T s)^2, T = L/V, as two cascaded
      // ZOH first-order lags z1, z2 and output sqrt3 z1 + (1 - sqrt3) z2; the gain makes
      // the stationary variance of the discrete process sigma^2 (closed-form Lyapunov).
      const double r3 = std::sqrt(3.0);
      const double p11 = b * b / (1 - a * a);
      const double p12 = a * b * p11 / (1 - a * a);
      const double p22 = (b * b * p11 + 2 * a * b * p12) / (1 - a * a);
      const double var = 3 * p11 + 2 * r3 * (1 - r3) * p12 + (1 - r3) * (1 - r3) * p22;
      const double gain = p.sigma_m_s[i] / std::sqrt(var);
      // Start from the stationary distribution of (z1, z2) (Cholesky of P).
      const double l11 = std::sqrt(p11), l21 = p12 / l11, l22 = std::sqrt(std::max(p22 - l21 * l21, 0.0));
      const double n1 = rng.normal(), n2 = rng.normal();
      double z1 = l11 * n1, z2 = l21 * n1 + l22 * n2;
      for (std::size_t k = 0; k < n; ++k) {
        s[k] = gain * (r3 * z1 + (1 - r3) * z2);
        const double w = rng.normal();
        z2 = a * z2 + b * z1;
        z1 = a * z1 + b * w;
      }
    }
  }
}

void DrydenTurbulence::velocity_W(const double*, double t, double v_W[3]) const {
  const std::size_t n = series_[0].size();
  double x = std::max(t, 0.0) / p_.sample_dt_s;
  std::size_t k = static_cast<std::size_t>(x);
  if (k >= n - 1) {
    for (int i = 0; i < 3; ++i) v_W[i] = series_[i][n - 1];
    return;
  }
  const double f = x - static_cast<double>(k);
  for (int i = 0; i < 3; ++i) v_W[i] = series_[i][k] + f * (series_[i][k + 1] - series_[i][k]);
}

}  // namespace hongsim
