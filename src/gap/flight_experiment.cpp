#include "gap/flight_experiment.h"

#include <cmath>

#include "gap/measured_log.h"
#include "gap/replay.h"
#include "sim/metrics.h"

namespace hongsim::gap {

FlightExperiment::FlightExperiment(Scenario scenario) : scenario_(std::move(scenario)) {}

const std::vector<ChannelInfo>& FlightExperiment::channels() const { return residual_channels(); }

ModelPtr FlightExperiment::nominal_model() const {
  // As the flight rig builds it: MJCF, the scenario's overlay files, then its effects.
  ModelPtr m = load_model(scenario_.model);
  for (const auto& ov : scenario_.overlays) apply_overlay_file(m.get(), ov);
  apply_overlay(m.get(), scenario_.effects, "nominal model");
  return m;
}

io::FlightLog FlightExperiment::read_record(const std::filesystem::path& path) const {
  return read_measured_log(path, scenario_.duration_s);
}

std::vector<double> FlightExperiment::grid(const io::FlightLog& record, double rate_hz) const {
  return comparison_grid(record, 0.0, rate_hz);
}

Eigen::MatrixXd FlightExperiment::data_channels(const io::FlightLog& record, const std::vector<double>& grid) const {
  return channel_matrix(record, grid);
}

Experiment::ModelRun FlightExperiment::run_model(const EffectOverlay& extra, std::uint64_t seed,
                                                 const std::filesystem::path& work) const {
  return {extra, seed, replay(scenario_, extra, seed, work)};
}

Eigen::MatrixXd FlightExperiment::model_channels(const ModelRun& run, const io::FlightLog&,
                                                 const std::vector<double>& grid) const {
  return channel_matrix(run.log, grid);
}

io::FlightLog FlightExperiment::simulate(const EffectOverlay& extra, std::uint64_t seed,
                                         const std::filesystem::path& work) const {
  // A re-flight is logged as the aircraft logs it, noise included: it is a record already.
  return replay(scenario_, extra, seed, work);
}

std::vector<Regressor> FlightExperiment::regressors(const io::FlightLog& record, const std::vector<double>& grid) const {
  return regime_regressors(record, grid);
}

nlohmann::json FlightExperiment::metrics(const io::FlightLog& log) const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& m : compute_metrics(log, scenario_.metrics))
    j[m.id] = std::isnan(m.value) ? nlohmann::json() : nlohmann::json(m.value);
  return j;
}

}  // namespace hongsim::gap
