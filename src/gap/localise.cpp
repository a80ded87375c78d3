#include "gap/localise.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gap/statistics.h"

namespace hongsim::gap {
namespace {

// Every regressor with a spread, by how much of the variance of x^2 its quintile bins explain
// (correlation ratio), best first. A regressor without spread (the cyclic under CEA) has no bins.
std::vector<Regime> regimes(const std::vector<double>& x, const std::vector<Regressor>& regressors) {
  const std::size_t n = x.size();
  std::vector<double> x2(n);
  for (std::size_t i = 0; i < n; ++i) x2[i] = x[i] * x[i];
  const double mean = std::accumulate(x2.begin(), x2.end(), 0.0) / std::max<std::size_t>(n, 1);
  double total = 0;
  for (double v : x2) total += (v - mean) * (v - mean);
  std::vector<Regime> out;
  for (const auto& reg : regressors) {
    const auto [lo, hi] = std::minmax_element(reg.values.begin(), reg.values.end());
    if (n == 0 || !(*hi > *lo)) continue;
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return reg.values[a] < reg.values[b]; });
    constexpr int kBins = 5;
    std::vector<RegimeBin> bins;
    double between = 0;
    for (int k = 0; k < kBins; ++k) {
      const std::size_t a = k * n / kBins, b = (k + 1) * n / kBins;
      if (b <= a) continue;
      double s = 0;
      for (std::size_t i = a; i < b; ++i) s += x2[idx[i]];
      const double ms = s / (b - a);
      between += (b - a) * (ms - mean) * (ms - mean);
      bins.push_back({reg.values[idx[a]], reg.values[idx[b - 1]], mean > 0 ? ms / mean : 0});
    }
    out.push_back({reg.name, reg.unit, total > 0 ? between / total : 0, bins, reg.values});
  }
  std::stable_sort(out.begin(), out.end(), [](const Regime& a, const Regime& b) { return a.eta2 > b.eta2; });
  return out;
}

}  // namespace

nlohmann::json LocalisedChannel::json() const {
  nlohmann::json w = nlohmann::json::array();
  for (const auto& [a, b] : windows) w.push_back({a, b});
  nlohmann::json bj = nlohmann::json::array();
  for (const auto& b : bins) bj.push_back({{"from", b.lo}, {"to", b.hi}, {"growth_ms_over_mean", b.ms}});
  nlohmann::json all = nlohmann::json::array();
  for (const auto& g : growth_regimes) {
    nlohmann::json b = nlohmann::json::array();
    for (const auto& x : g.bins) b.push_back({{"from", x.lo}, {"to", x.hi}, {"growth_ms_over_mean", x.ms}});
    all.push_back({{"regime", g.name}, {"unit", g.unit}, {"eta2", g.eta2}, {"bins", b}});
  }
  return {{"channel", channel}, {"windows_s", w}, {"regime", regressor}, {"unit", unit}, {"eta2", eta2}, {"bins", bj},
          {"level_regime", level_regressor}, {"level_eta2", level_eta2}, {"growth_regimes", all}};
}

LocalisedChannel localise(const std::string& channel, const Eigen::VectorXd& r, const std::vector<double>& t,
                          const std::vector<Regressor>& regressors, double neff_per_row, double window_s, double alpha) {
  LocalisedChannel out;
  out.channel = channel;
  out.residual.assign(r.data(), r.data() + r.size());
  const std::size_t n = t.size();
  // Windows.
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;
    double ss = 0;
    while (b < n && t[b] < t[a] + window_s) { ss += r[b] * r[b]; ++b; }
    const double k = std::max(1.0, (b - a) * neff_per_row);
    const double ms = ss / (b - a);
    if (chi2_p(ms * k, k) < alpha) {
      const double from = t[a], to = t[b - 1];
      if (!out.windows.empty() && from - out.windows.back().second <= window_s * 0.51) out.windows.back().second = to;
      else out.windows.push_back({from, to});
    }
    a = b;
  }
  // Growth: the residual's derivative over a 0.1 s centred difference.
  std::vector<double> growth(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t a = i, b = i;
    while (a > 0 && t[i] - t[a] < 0.05) --a;
    while (b + 1 < n && t[b] - t[i] < 0.05) ++b;
    if (b > a) growth[i] = (r[b] - r[a]) / (t[b] - t[a]);
  }
  out.growth_regimes = regimes(growth, regressors);
  const auto level = regimes(out.residual, regressors);
  if (out.growth_regimes.empty() || level.empty()) return out;
  const Regime& growth_regime = out.growth_regimes.front();
  const Regime& level_regime = level.front();
  out.regressor = growth_regime.name;
  out.unit = growth_regime.unit;
  out.eta2 = growth_regime.eta2;
  out.bins = growth_regime.bins;
  out.regressor_values = growth_regime.values;
  out.level_regressor = level_regime.name;
  out.level_eta2 = level_regime.eta2;
  return out;
}

}  // namespace hongsim::gap
