#include "gap/localise.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gap/statistics.h"

namespace hongsim::gap {

nlohmann::json LocalisedChannel::json() const {
  nlohmann::json w = nlohmann::json::array();
  for (const auto& [a, b] : windows) w.push_back({a, b});
  nlohmann::json bj = nlohmann::json::array();
  for (const auto& b : bins) bj.push_back({{"from", b.lo}, {"to", b.hi}, {"ms_over_floor", b.ms}});
  return {{"channel", channel}, {"windows_s", w}, {"regime", regressor}, {"unit", unit}, {"eta2", eta2}, {"bins", bj}};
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
  // Regimes: quintile bins of each regressor.
  std::vector<double> r2(n);
  for (std::size_t i = 0; i < n; ++i) r2[i] = r[i] * r[i];
  const double mean_r2 = std::accumulate(r2.begin(), r2.end(), 0.0) / n;
  double total_var = 0;
  for (double v : r2) total_var += (v - mean_r2) * (v - mean_r2);
  for (const auto& reg : regressors) {
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return reg.values[a] < reg.values[b]; });
    const int n_bins = 5;
    std::vector<RegimeBin> bins;
    double between = 0;
    for (int k = 0; k < n_bins; ++k) {
      const std::size_t a = k * n / n_bins, b = (k + 1) * n / n_bins;
      if (b <= a) continue;
      double s = 0;
      for (std::size_t i = a; i < b; ++i) s += r2[idx[i]];
      const double ms = s / (b - a);
      between += (b - a) * (ms - mean_r2) * (ms - mean_r2);
      bins.push_back({reg.values[idx[a]], reg.values[idx[b - 1]], ms});
    }
    const double eta2 = total_var > 0 ? between / total_var : 0;
    if (eta2 > out.eta2 || out.regressor.empty()) {
      out.eta2 = eta2;
      out.regressor = reg.name;
      out.unit = reg.unit;
      out.bins = bins;
      out.regressor_values = reg.values;
    }
  }
  return out;
}

}  // namespace hongsim::gap
