#include "gap/experiment.h"

#include <cmath>

namespace hongsim::gap {

Eigen::MatrixXd Experiment::run_and_read(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work,
                                         const io::FlightLog& record, const std::vector<double>& grid, int /*threads*/,
                                         ModelRun& run) const {
  run = run_model(extra, seed, work);
  return model_channels(run, record, grid);
}

Eigen::MatrixXd experiment_residual(const std::vector<ChannelInfo>& channels, const Eigen::MatrixXd& data,
                                    const Eigen::MatrixXd& model) {
  Eigen::MatrixXd r(data.rows(), data.cols());
  for (Eigen::Index c = 0; c < data.cols(); ++c)
    for (Eigen::Index i = 0; i < data.rows(); ++i) {
      const double d = data(i, c) - model(i, c);
      r(i, c) = !std::isfinite(d) ? 0.0 : channels[c].angle ? std::remainder(d, 2 * M_PI) : d;
    }
  return r;
}

}  // namespace hongsim::gap
