#pragma once
// The test stand as a gap experiment (gap/experiment.h): a measured stand log
// (gap/stand_log.h) against the protocol that produced it. The stand runs open loop, so the
// model's side is the protocol replayed on the model, noise-free, its rotor put at the
// record's logged angle at every command change, and compared in windowed load-cell channels
// (gap/stand_channels.h); the floor's records are the model's own runs with the load cell's and
// the encoder's noise.
#include "gap/experiment.h"
#include "gap/stand_log.h"
#include "gap/stand_protocol.h"

namespace hongsim::gap {

class StandExperiment : public Experiment {
 public:
  // `protocol.effects` already carries the nominal model's overlays (--model).
  explicit StandExperiment(StandProtocol protocol, StandNoise noise = {});

  std::string kind() const override { return "stand"; }
  const std::vector<ChannelInfo>& channels() const override;
  ModelPtr nominal_model() const override;
  double duration_s() const override { return protocol_.duration_s(); }
  io::FlightLog read_record(const std::filesystem::path& path) const override;
  std::vector<double> grid(const io::FlightLog& record, double rate_hz) const override;
  Eigen::MatrixXd data_channels(const io::FlightLog& record, const std::vector<double>& grid) const override;
  ModelRun run_model(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  Eigen::MatrixXd model_channels(const ModelRun& run, const io::FlightLog& record, const std::vector<double>& grid) const override;
  io::FlightLog simulate(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  std::vector<Regressor> regressors(const io::FlightLog& record, const std::vector<double>& grid) const override;
  nlohmann::json metrics(const io::FlightLog& log) const override;

 private:
  StandProtocol protocol_;
  StandNoise noise_;
};

}  // namespace hongsim::gap
