#include "gap/stand_experiment.h"

#include "gap/stand_channels.h"

#include <cmath>

namespace hongsim::gap {

StandExperiment::StandExperiment(StandProtocol protocol, StandNoise noise)
    : protocol_(std::move(protocol)), noise_(noise) {}

const std::vector<ChannelInfo>& StandExperiment::channels() const { return stand_channels(); }

ModelPtr StandExperiment::nominal_model() const {
  ModelPtr m = load_model(protocol_.model);
  for (const auto& ov : protocol_.overlays) apply_overlay_file(m.get(), ov);
  apply_overlay(m.get(), protocol_.effects, "nominal stand model");
  return m;
}

io::FlightLog StandExperiment::read_record(const std::filesystem::path& path) const {
  return read_stand_log(path, protocol_.duration_s());
}

std::vector<double> StandExperiment::grid(const io::FlightLog& record, double rate_hz) const {
  return stand_grid(record, rate_hz);
}

Eigen::MatrixXd StandExperiment::data_channels(const io::FlightLog& record, const std::vector<double>& grid) const {
  return stand_channel_matrix(record, grid);
}

Experiment::ModelRun StandExperiment::run_model(const EffectOverlay& extra, std::uint64_t seed,
                                                const std::filesystem::path&) const {
  // The replay belongs to a record (model_channels puts it in phase with that record), so a run
  // only carries the model; its log stays empty (a protocol has no metrics to show).
  return {extra, seed, {}};
}

Eigen::MatrixXd StandExperiment::model_channels(const ModelRun& run, const io::FlightLog& record,
                                                const std::vector<double>& grid) const {
  // The stand's physics has no noise of its own: the model's prediction is the ideal record,
  // its rotor turned to the record's angle at every command change (gap/stand_log.h, InPhase).
  const double lsb = 2 * M_PI / std::ldexp(1.0, noise_.encoder_bits);
  return stand_channel_matrix(run_stand_protocol(protocol_, run.extra, run.seed, nullptr, InPhase{&record, lsb}), grid);
}

io::FlightLog StandExperiment::simulate(const EffectOverlay& extra, std::uint64_t seed,
                                        const std::filesystem::path&) const {
  return run_stand_protocol(protocol_, extra, seed, &noise_);
}

std::vector<Regressor> StandExperiment::regressors(const io::FlightLog& record, const std::vector<double>& grid) const {
  return stand_regressors(record, grid);
}

nlohmann::json StandExperiment::metrics(const io::FlightLog&) const {
  // A protocol names no metrics (its K_a and gamma0 are `hongsim stand`'s business).
  return nlohmann::json::object();
}

}  // namespace hongsim::gap
