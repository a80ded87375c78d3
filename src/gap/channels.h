#pragma once
// The residual channels of a comparison: the signals of a measured-format flight log that a
// missing effect can move, on a common time grid, plus derived vibration levels (a once-per-rev
// imbalance has a random phase, so its trace cannot be compared sample by sample, but its
// level can). Setpoints are inputs of the experiment, not channels.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "io/flight_log.h"

namespace hongsim::gap {

struct ChannelInfo {
  std::string name, unit;
  bool angle = false;   // residuals wrap to (-pi, pi]
  bool coarse = false;  // smooth in the parameters far from the truth: a fit starts on these alone
};
const std::vector<ChannelInfo>& residual_channels();
int channel_index(const std::string& name);  // throws if unknown

// y(r, c): channel c at grid time r, linearly interpolated from the log after a 50 ms running
// mean (the rotors' once-per-rev ripple is the vibration channels' business).
Eigen::MatrixXd channel_matrix(const io::FlightLog& log, const std::vector<double>& grid);

// measured - model, angles wrapped.
Eigen::MatrixXd channel_residual(const Eigen::MatrixXd& measured, const Eigen::MatrixXd& model);

// The grid: the measured log's times from `from_s` on, decimated to at most `rate_hz`.
std::vector<double> comparison_grid(const io::FlightLog& measured, double from_s, double rate_hz);

// Regimes a residual can be localised in (issue 12 §3.2), on the grid, from the measured log.
struct Regressor {
  std::string name, unit;
  std::vector<double> values;
};
std::vector<Regressor> regime_regressors(const io::FlightLog& measured, const std::vector<double>& grid);

}  // namespace hongsim::gap
