#pragma once
// Where and when a residual is significant (issue 12 §3.2): the time windows whose mean square
// exceeds the floor (chi-square in effective samples), and the regime - the regressor whose
// quintile bins separate large from small residuals best (correlation ratio eta^2 on the bins).
// In output error a residual, once made, is carried on by the closed loop (a pitch error made at
// lift-off is still there a second later, high in the air), so the regime is judged on where the
// residual grows - its smoothed time derivative, squared - and, as a second opinion, on its level.
#include <Eigen/Core>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gap/channels.h"

namespace hongsim::gap {

struct RegimeBin { double lo, hi, ms; };

struct Regime {
  std::string name, unit;
  double eta2 = -1;             // share of the variance of x^2 its quintile bins explain
  std::vector<RegimeBin> bins;  // mean square of x per bin, over the overall mean square
  std::vector<double> values;
};

struct LocalisedChannel {
  std::string channel;
  std::vector<std::pair<double, double>> windows;  // [from, to] s where significant
  std::string regressor, unit;                     // the regime where the residual grows
  double eta2 = 0;                                 // share of the squared growth's variance the bins explain
  std::vector<RegimeBin> bins;                     // mean squared growth per bin, over its mean
  std::string level_regressor;                     // the regime of the residual's level
  double level_eta2 = 0;
  std::vector<Regime> growth_regimes;              // every regressor, best first
  std::vector<double> regressor_values, residual;  // for the plot
  nlohmann::json json() const;
};

// `r`: normalised residual (floor = 1) on `t`; `neff_per_row`: effective samples per row.
LocalisedChannel localise(const std::string& channel, const Eigen::VectorXd& r, const std::vector<double>& t,
                          const std::vector<Regressor>& regressors, double neff_per_row, double window_s, double alpha);

}  // namespace hongsim::gap
