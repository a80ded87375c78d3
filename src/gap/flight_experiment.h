#pragma once
// The flight as a gap experiment (gap/experiment.h): a measured-format flight log
// (gap/measurement.h) against the scenario that flew it, compared two ways:
//   output error   - the scenario re-flown closed loop with the model (gap/replay.h), the logs
//                    compared channel by channel (gap/channels.h). Sees what the closed loop
//                    makes of an effect, including what the controller hides.
//   equation error - the model driven along the measured trajectory on the logged commands
//                    (gap/equation_error.h): the accelerations and the gyro the model predicts
//                    for what the aircraft did. Sees an effect where it acts, even where the
//                    closed loop would hide or amplify it (a limit cycle cannot be re-flown).
// "both" puts their channels side by side.
//
// The re-flown model has no noise by default (model_noise false): its sensors, estimator and
// log are exact, so it flies the one flight the commands make, and the records' own noise is
// all the comparison sees (output error as flight-test engineers fit it). A noisy model (its
// sensors and estimator drawing from the replays' seed, as the aircraft's did) was the default
// until session 16. Its cost is bias^2 + var(record) + var(model, theta), and where the
// noise's effect on the flight grows with a parameter, the fit is pulled towards the
// parameter whose own model is quietest. A cruise with a hidden canard incidence of -0.45:
// the model-vs-model floor at the truth is 1.2-1.8x the nominal model's on most channels; the
// noisy model's fit ended at -0.29 with a false payload beside it, the noise-free one at
// -0.43 +- 0.015 alone.
#include "gap/experiment.h"
#include "sim/scenario.h"

namespace hongsim::gap {

enum class FlightComparison { output, equation, both };
FlightComparison flight_comparison(const std::string& name);  // output | equation | both; throws otherwise

class FlightExperiment : public Experiment {
 public:
  // `scenario.effects` already carries the nominal model's overlays (--model).
  explicit FlightExperiment(Scenario scenario, FlightComparison comparison = FlightComparison::both, bool model_noise = false);

  std::string kind() const override { return "flight"; }
  const std::vector<ChannelInfo>& channels() const override;
  ModelPtr nominal_model() const override;
  double duration_s() const override { return scenario_.duration_s; }
  io::FlightLog read_record(const std::filesystem::path& path) const override;
  std::vector<double> grid(const io::FlightLog& record, double rate_hz) const override;
  Eigen::MatrixXd data_channels(const io::FlightLog& record, const std::vector<double>& grid) const override;
  ModelRun run_model(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  Eigen::MatrixXd model_channels(const ModelRun& run, const io::FlightLog& record, const std::vector<double>& grid) const override;
  // The re-flight and the equation error on two threads (given two).
  Eigen::MatrixXd run_and_read(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work,
                               const io::FlightLog& record, const std::vector<double>& grid, int threads,
                               ModelRun& run) const override;
  io::FlightLog simulate(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const override;
  std::vector<Regressor> regressors(const io::FlightLog& record, const std::vector<double>& grid) const override;
  nlohmann::json metrics(const io::FlightLog& log) const override;

  const Scenario& scenario() const { return scenario_; }

 private:
  bool output() const { return comparison_ != FlightComparison::equation; }
  bool equation() const { return comparison_ != FlightComparison::output; }
  Scenario scenario_;
  FlightComparison comparison_;
  bool model_noise_;
  std::vector<ChannelInfo> channels_;
};

}  // namespace hongsim::gap
