#pragma once
// The flight as a gap experiment (gap/experiment.h): a measured-format flight log
// (gap/measurement.h) against the scenario that flew it. Output error re-flies the scenario
// closed loop with the model (gap/replay.h) and compares the logs channel by channel
// (gap/channels.h).
#include "gap/experiment.h"
#include "sim/scenario.h"

namespace hongsim::gap {

class FlightExperiment : public Experiment {
 public:
  // `scenario.effects` already carries the nominal model's overlays (--model).
  explicit FlightExperiment(Scenario scenario);

  std::string kind() const override { return "flight"; }
  const std::vector<ChannelInfo>& channels() const override;
  ModelPtr nominal_model() const override;
  double duration_s() const override { return scenario_.duration_s; }
  io::FlightLog read_record(const std::filesystem::path& path) const override;
  std::vector<double> grid(const io::FlightLog& record, double rate_hz) const override;
  Eigen::MatrixXd data_channels(const io::FlightLog& record, const std::vector<double>& grid) const override;
  ModelRun run_model(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  Eigen::MatrixXd model_channels(const ModelRun& run, const io::FlightLog& record, const std::vector<double>& grid) const override;
  io::FlightLog simulate(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  std::vector<Regressor> regressors(const io::FlightLog& record, const std::vector<double>& grid) const override;
  nlohmann::json metrics(const io::FlightLog& log) const override;

  const Scenario& scenario() const { return scenario_; }

 private:
  Scenario scenario_;
};

}  // namespace hongsim::gap
