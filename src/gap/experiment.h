#pragma once
// What the gap workflow compares (gap/gap_workflow.h): a record of an experiment (a measured
// flight log, a stand log) and a model of the experiment that made it. The workflow only sees
// channels; how the model reproduces a record is the experiment's business:
//   - output error: the flight re-flown closed loop; the model's channels do not depend on the
//     record except through its time grid;
//   - equation error: the model driven along the record's trajectory on its logged commands;
//   - the stand: the protocol replayed open loop on the model.
// A model evaluation has a record-independent part (run_model: a re-flight) and a part per
// record (model_channels: read the run on the record's grid, drive the model along the record,
// or replay the stand's protocol in phase with the record), so one re-flight serves the
// measured log, the held-out one and the noise floor's records.
// Residual = data_channels(record) - model_channels(record), angles wrapped; a NaN on the model
// side marks a row the model cannot judge (a window in ground contact), and counts as zero.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gap/channels.h"
#include "io/flight_log.h"
#include "sim/model.h"
#include "sim/model_overlay.h"

namespace hongsim::gap {

class Experiment {
 public:
  virtual ~Experiment() = default;

  virtual std::string kind() const = 0;  // "flight" | "stand"
  virtual const std::vector<ChannelInfo>& channels() const = 0;
  // The nominal model as the experiment builds it: where the library's baselines come from.
  virtual ModelPtr nominal_model() const = 0;
  // The experiment's length (s): a record shorter than this is refused.
  virtual double duration_s() const = 0;
  virtual io::FlightLog read_record(const std::filesystem::path& path) const = 0;

  virtual std::vector<double> grid(const io::FlightLog& record, double rate_hz) const = 0;
  virtual Eigen::MatrixXd data_channels(const io::FlightLog& record, const std::vector<double>& grid) const = 0;

  // The record-independent part of a model evaluation with `extra` over the nominal model.
  // Its log (the re-flight; empty for the stand) is what metrics show. Throws on divergence, as
  // model_channels may.
  struct ModelRun {
    EffectOverlay extra;
    std::uint64_t seed = 0;
    io::FlightLog log;
  };
  virtual ModelRun run_model(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const = 0;
  virtual Eigen::MatrixXd model_channels(const ModelRun& run, const io::FlightLog& record,
                                         const std::vector<double>& grid) const = 0;
  // run_model, then model_channels on `record`, the run left in `run`. With `threads` > 1 an
  // experiment may do the two at once where they are independent (a flight's equation error
  // needs no re-flight): a pass of replays leaves a core idle at its end, and a fit's trial
  // point is one replay. The channels are the same either way.
  virtual Eigen::MatrixXd run_and_read(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work,
                                       const io::FlightLog& record, const std::vector<double>& grid, int threads,
                                       ModelRun& run) const;

  // A record the nominal model with `extra` would have produced, with the measurement's noise
  // drawn from `seed`: the noise floor's records.
  virtual io::FlightLog simulate(const EffectOverlay& extra, std::uint64_t seed, const std::filesystem::path& work) const = 0;

  // Regimes a residual can be localised in (issue 12 §3.2), from the record.
  virtual std::vector<Regressor> regressors(const io::FlightLog& record, const std::vector<double>& grid) const = 0;
  // The experiment's own metrics of a record or a model log ({} where it has none).
  virtual nlohmann::json metrics(const io::FlightLog& log) const = 0;
};

// data - model per channel, angles wrapped to (-pi, pi], NaN on either side -> 0.
Eigen::MatrixXd experiment_residual(const std::vector<ChannelInfo>& channels, const Eigen::MatrixXd& data,
                                    const Eigen::MatrixXd& model);

}  // namespace hongsim::gap
