#pragma once
// Where and when a residual is significant (issue 12 §3.2): the time windows whose mean square
// exceeds the floor (chi-square in effective samples), and the regime - the regressor whose
// quintile bins separate large from small residuals best (correlation ratio eta^2 of the
// squared residual on the bins).
#include <Eigen/Core>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gap/channels.h"

namespace hongsim::gap {

struct RegimeBin { double lo, hi, ms; };

struct LocalisedChannel {
  std::string channel;
  std::vector<std::pair<double, double>> windows;  // [from, to] s where significant
  std::string regressor, unit;                     // the regime that localises it best
  double eta2 = 0;                                 // share of the squared residual's variance the bins explain
  std::vector<RegimeBin> bins;
  std::vector<double> regressor_values, residual;  // for the plot
  nlohmann::json json() const;
};

// `r`: normalised residual (floor = 1) on `t`; `neff_per_row`: effective samples per row.
LocalisedChannel localise(const std::string& channel, const Eigen::VectorXd& r, const std::vector<double>& t,
                          const std::vector<Regressor>& regressors, double neff_per_row, double window_s, double alpha);

}  // namespace hongsim::gap
